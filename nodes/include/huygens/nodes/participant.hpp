#pragma once
// A DDS domain participant: what a huygens process opens once to publish and subscribe (one per process is the rule,
// as one per rclcpp context). Cyclone's headers stay in nodes/src: this header and its users never compile them.
//
// Domain id (docs/ros2.md): ParticipantOptions::domain_id when set, else ROS_DOMAIN_ID when set (as in ROS 2),
// else kDefaultDomainId (0, ROS 2's default).
// Configuration: when CYCLONEDDS_URI is set, Cyclone reads it (the user's configuration wins); else huygens applies
// its shipped nodes/config/cyclonedds.xml (loopback only, unicast peers 127.0.0.1, no multicast) through
// dds_create_domain; ParticipantOptions::cyclone_config replaces both.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "huygens/model/status.hpp"

namespace huygens::nodes {

/// ROS 2's domain id when ROS_DOMAIN_ID is unset.
inline constexpr int kDefaultDomainId = 0;
/// The highest domain id: with DDS's port mapping (7400 + 250 id + offsets) 232 is the last one whose ports fit in
/// 16 bits, which is also ROS 2's documented upper bound on Linux.
inline constexpr int kMaxDomainId = 232;

/// The domain id: `override_id` when set, else `ros_domain_id` (the value of ROS_DOMAIN_ID, null or empty when
/// unset), else kDefaultDomainId. BadInput when the chosen value is not a decimal integer (digits only) in
/// [0, kMaxDomainId].
Status resolve_domain_id(const std::optional<int>& override_id, const char* ros_domain_id, int* domain_id);

/// Where a participant's Cyclone configuration came from.
enum class ConfigSource {
  kShipped,      ///< nodes/config/cyclonedds.xml (loopback), embedded in the library at build time
  kEnvironment,  ///< CYCLONEDDS_URI, read by Cyclone itself
  kExplicit,     ///< ParticipantOptions::cyclone_config
};

/// The shipped configuration, nodes/config/cyclonedds.xml, as the library embeds it.
const std::string& shipped_cyclone_config();

struct ParticipantOptions {
  std::optional<int> domain_id;  ///< unset: ROS_DOMAIN_ID, else kDefaultDomainId
  /// Empty (default): CYCLONEDDS_URI when it is set and not empty, else the shipped configuration. Otherwise a
  /// Cyclone configuration string, as CYCLONEDDS_URI takes it: XML, or file://PATH, several separated by commas.
  std::string cyclone_config;
  /// The ROS 2 security enclave that the participant's user data names ("enclave=/;"), as rmw_cyclonedds does.
  std::string enclave = "/";

  bool IsValid(std::string* error) const;
};

/// A writer's endpoint that a participant has discovered (DDS's DCPSPublication builtin topic, which
/// `ros2 topic list -t` reads too).
struct DiscoveredPublication {
  std::string dds_topic;  ///< e.g. "rt/robot1/cmd_vel"
  std::string dds_type;   ///< e.g. "geometry_msgs::msg::dds_::Twist_"
  bool local = false;     ///< written by this participant
};

namespace detail {
struct ParticipantImpl;
}

class Participant {
 public:
  Participant();
  ~Participant();
  Participant(Participant&&) noexcept;
  Participant& operator=(Participant&&) noexcept;
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// Joins the domain. BadInput on invalid options, a domain id out of range, or a domain this process already joined
  /// with another configuration; NoSolution when Cyclone cannot start (its message is appended).
  Status Open(const ParticipantOptions& options = {});
  /// Leaves the domain. Publishers and subscriptions opened on it keep it alive until they are closed.
  void Close();

  bool is_open() const { return impl_ != nullptr; }
  int domain_id() const;
  ConfigSource config_source() const;
  /// Every writer this participant knows of, its own included (empty when closed).
  std::vector<DiscoveredPublication> discovered_publications() const;

  /// For Publisher and Subscription.
  const std::shared_ptr<detail::ParticipantImpl>& impl() const { return impl_; }

 private:
  std::shared_ptr<detail::ParticipantImpl> impl_;
};

}  // namespace huygens::nodes
