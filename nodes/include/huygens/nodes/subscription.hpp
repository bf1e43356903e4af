#pragma once
// Subscription<M>: a DDS reader of the ROS 2 message M (messages.hpp) on a ROS 2 topic, e.g.
//   Subscription<msg::Odometry> odom;
//   Status s = odom.Open(participant, "/robot1/odom", Qos::SensorData());
//   msg::Odometry m;
//   if (odom.Wait(Deadline::after(0.1)) && odom.Take(&m)) ...
// Samples that Cyclone cannot deserialise into M (a writer of another layout under the same type name) are dropped
// by Cyclone before they reach the reader; a writer of another type on the topic does not match (docs/ros2.md).
// One thread at a time per subscription.
#include <cstdint>
#include <memory>
#include <string>

#include "huygens/model/deadline.hpp"
#include "huygens/model/status.hpp"
#include "huygens/nodes/participant.hpp"
#include "huygens/nodes/qos.hpp"
#include "huygens/nodes/type_support.hpp"

namespace huygens::nodes {

/// About one received sample.
struct SampleInfo {
  double source_stamp_s = 0.0;           ///< the writer's clock when it wrote the sample [s since the epoch]
  std::uint64_t publication_handle = 0;  ///< which writer (stable while it lives)
};

class WaitSet;

namespace detail {

struct EndpointImpl;

/// What every subscription does whatever its message type.
class SubscriptionBase {
 public:
  SubscriptionBase();
  ~SubscriptionBase();
  SubscriptionBase(SubscriptionBase&&) noexcept;
  SubscriptionBase& operator=(SubscriptionBase&&) noexcept;

  bool is_open() const { return impl_ != nullptr; }
  void Close();
  const std::string& topic_name() const;
  std::string dds_topic_name() const;
  std::string dds_type_name() const;
  /// Writers matched now (same topic, same type, compatible QoS).
  int matched_publications() const;
  /// Matched writers whose liveliness is asserted (a writer whose lease ran out counts no more).
  int alive_publications() const;
  /// Waits until at least `count` writers match; false at the deadline.
  bool WaitForPublications(int count, const Deadline& deadline) const;
  /// Waits until a sample can be taken; false at the deadline (or when closed). Returns as soon as data arrives; a
  /// cancelled deadline is noticed within kWaitSlice_s.
  bool Wait(const Deadline& deadline) const;

  /// The longest single wait inside Wait and WaitSet::Wait [s].
  static constexpr double kWaitSlice_s = 0.05;

 protected:
  Status OpenUntyped(const Participant& participant, const std::string& topic, const Qos& qos, const TypeSupport& type);
  bool TakeUntyped(void* message, SampleInfo* info);

 private:
  friend class huygens::nodes::WaitSet;
  std::unique_ptr<EndpointImpl> impl_;
};

}  // namespace detail

template <class M>
class Subscription : public detail::SubscriptionBase {
 public:
  /// BadInput on a closed participant, an invalid topic name or QoS; NoSolution when Cyclone refuses the reader.
  Status Open(const Participant& participant, const std::string& topic, const Qos& qos = Qos::Default()) {
    return OpenUntyped(participant, topic, qos, detail::type_support_of<M>());
  }
  /// Moves the oldest sample into `message` (and `info`); false when there is none.
  bool Take(M* message, SampleInfo* info = nullptr) { return TakeUntyped(message, info); }
};

}  // namespace huygens::nodes
