#pragma once
// Publisher<M>: a DDS writer of the ROS 2 message M (messages.hpp) on a ROS 2 topic, e.g.
//   Publisher<msg::Twist> cmd;
//   Status s = cmd.Open(participant, "/robot1/cmd_vel", Qos::Default());  // DDS topic rt/robot1/cmd_vel
//   s = cmd.Publish(twist);
// One thread at a time per publisher. The writer keeps its participant's domain alive until it is closed.
#include <memory>
#include <string>

#include "huygens/model/deadline.hpp"
#include "huygens/model/status.hpp"
#include "huygens/nodes/participant.hpp"
#include "huygens/nodes/qos.hpp"
#include "huygens/nodes/type_support.hpp"

namespace huygens::nodes {
namespace detail {

struct EndpointImpl;

/// What every publisher does whatever its message type.
class PublisherBase {
 public:
  PublisherBase();
  ~PublisherBase();
  PublisherBase(PublisherBase&&) noexcept;
  PublisherBase& operator=(PublisherBase&&) noexcept;

  bool is_open() const { return impl_ != nullptr; }
  void Close();
  /// The ROS 2 topic ("/robot1/cmd_vel"), and the DDS topic and type as Cyclone advertises them ("" when closed).
  const std::string& topic_name() const;
  std::string dds_topic_name() const;
  std::string dds_type_name() const;
  /// Readers matched now (same topic, same type, compatible QoS).
  int matched_subscriptions() const;
  /// Waits until at least `count` readers match; false at the deadline.
  bool WaitForSubscriptions(int count, const Deadline& deadline) const;

 protected:
  Status OpenUntyped(const Participant& participant, const std::string& topic, const Qos& qos, const TypeSupport& type);
  Status PublishUntyped(const void* message);

 private:
  std::unique_ptr<EndpointImpl> impl_;
};

}  // namespace detail

template <class M>
class Publisher : public detail::PublisherBase {
 public:
  /// BadInput on a closed participant, an invalid topic name (names.hpp) or QoS; NoSolution when Cyclone refuses the
  /// topic or writer (e.g. the topic exists in this participant with another type), with Cyclone's reason.
  Status Open(const Participant& participant, const std::string& topic, const Qos& qos = Qos::Default()) {
    return OpenUntyped(participant, topic, qos, detail::type_support_of<M>());
  }
  /// Serialises and sends `message` (CDR, XCDR1). BadInput when closed or a sequence is longer than 2^32 - 1.
  Status Publish(const M& message) { return PublishUntyped(&message); }
};

}  // namespace huygens::nodes
