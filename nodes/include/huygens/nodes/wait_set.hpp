#pragma once
// WaitSet: one wait over several subscriptions (a node's loop: wait for any input or the next control period), e.g.
//   WaitSet ws;
//   ws.Attach(odom); ws.Attach(neighbour);
//   while (...) { ws.Wait(Deadline::after(period_s)); while (odom.Take(&m)) ...; }
// Wake() (thread-safe) ends a wait from another thread. The subscriptions must stay open while attached.
#include <memory>

#include "huygens/model/deadline.hpp"
#include "huygens/model/status.hpp"
#include "huygens/nodes/subscription.hpp"

namespace huygens::nodes {

namespace detail {
struct WaitSetImpl;
}

class WaitSet {
 public:
  WaitSet();
  ~WaitSet();
  WaitSet(const WaitSet&) = delete;
  WaitSet& operator=(const WaitSet&) = delete;

  /// BadInput when `subscription` is closed or Cyclone refuses it.
  Status Attach(const detail::SubscriptionBase& subscription);
  /// Waits until an attached subscription has a sample, Wake() is called, or the deadline. Returns how many attached
  /// subscriptions have samples (0 at the deadline or on a wake without data).
  int Wait(const Deadline& deadline);
  /// Ends the current (or the next) Wait early; safe from any thread.
  void Wake();

 private:
  std::unique_ptr<detail::WaitSetImpl> impl_;
};

}  // namespace huygens::nodes
