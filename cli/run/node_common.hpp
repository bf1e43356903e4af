#pragma once
// What the node commands share (docs/ros2.md "Nodes"): the flags every node and launch takes (namespace, domain id,
// time scale), the participant they open, the topics of one robot's namespace, the check that no other process
// already plays the same role on the domain, and the wall-clock pacing of a loop in scaled time. Only built with
// HUYGENS_WITH_DDS (huygens/config.hpp: HUYGENS_HAS_DDS).
#include <chrono>
#include <optional>
#include <string>

#include "huygens/model/status.hpp"
#include "huygens/nodes/participant.hpp"

namespace CLI {
class App;
}

namespace huygens {

/// One robot's topics, ROS 2 names relative to its namespace ("/robot1" -> "/robot1/cmd_vel"). /clock is global.
inline constexpr const char* kCmdVelTopic = "cmd_vel";
inline constexpr const char* kOdomTopic = "odom";
inline constexpr const char* kJointStatesTopic = "joint_states";
inline constexpr const char* kPlannedPathTopic = "plan";
inline constexpr const char* kClockTopic = "/clock";

/// How long a node listens for writers already on the domain before it opens its own [s] (loopback discovery takes
/// milliseconds; docs/ros2.md).
inline constexpr double kDiscoveryWait_s = 1.0;

struct NodeFlags {
  std::string ns = "/robot1";    ///< the robot's namespace
  std::optional<int> domain_id;  ///< unset: ROS_DOMAIN_ID, else nodes::kDefaultDomainId
  std::optional<double>
      time_scale;  ///< K > 0: simulated time runs K times the wall clock, on /clock; unset: wall clock

  /// K (1 without --time-scale).
  double scale() const { return time_scale.value_or(1.0); }
};

/// Declares --namespace, --domain-id and --time-scale on `sub`.
void add_node_flags(CLI::App* sub, NodeFlags* flags);
/// The flags alone ("node robot: --time-scale 0 must be positive"). kBadInput.
Status check_node_flags(const std::string& command, const NodeFlags& flags);
/// `name` in the flags' namespace.
std::string node_topic(const NodeFlags& flags, const std::string& name);
/// The domain id the flags and ROS_DOMAIN_ID give. kBadInput naming the value.
Status node_domain_id(const std::string& command, const NodeFlags& flags, int* domain_id);
/// Joins the domain (the shipped loopback configuration unless CYCLONEDDS_URI is set). kBadInput, kNoSolution.
Status open_node_participant(const std::string& command, const NodeFlags& flags, nodes::Participant* participant);

/// Listens `wait_s` for writers of `ros_topic` of other participants; kBadInput naming the topic and the domain when
/// one exists (another node, or another launch, in the same role on this namespace and domain).
Status refuse_second_writer(const std::string& command, const nodes::Participant& participant,
                            const std::string& ros_topic, double wait_s = kDiscoveryWait_s);

/// The wall-clock time at which simulated time t_s is reached, K times faster than real time from `start`.
class ScaledClock {
 public:
  using Clock = std::chrono::steady_clock;
  explicit ScaledClock(double scale) : scale_(scale), start_(Clock::now()) {}
  Clock::time_point wall_at(double t_s) const {
    return start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t_s / scale_));
  }
  /// Simulated seconds since the start.
  double now_s() const { return std::chrono::duration<double>(Clock::now() - start_).count() * scale_; }

 private:
  double scale_;
  Clock::time_point start_;
};

/// Seconds since the epoch (the stamps of wall-clock messages, as ROS 2 without use_sim_time).
double epoch_now_s();

}  // namespace huygens
