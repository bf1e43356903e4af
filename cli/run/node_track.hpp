#pragma once
// `huygens node track SCENARIO -o OUTDIR`: the tracking controller of `huygens track` as a process (docs/ros2.md
// "node track"). It plans the reference as track does (prepare_tracking), publishes it once on NS/plan
// (nav_msgs/Path, transient local: a late subscriber such as RViz still gets it), waits for the robot (NS/odom, or
// NS/joint_states with --odom-source joint_states, and /clock with --time-scale), then at every sample t_k = k T_s
// (simulated time from /clock with --time-scale, as ROS 2's use_sim_time; else the wall clock):
//   takes the latest odometry (its own wheel odometry from joint_states when asked), runs the controller on it,
//   publishes NS/cmd_vel (geometry_msgs/Twist), and records the sample;
// and finally publishes a zero twist and writes tracking.csv and summary.json with track's writers. A node knows
// only what the robot publishes: tracking.csv's x, y, theta, v, omega are the odometry (and its twist) at t_k, the
// errors are against it; phi_left/phi_right are the latest joint_states (0 when none came). The latency it measured
// goes to tracking.csv (odom_age, odom_latency) and summary.json ("dds"). With --time-scale, at t_k it waits up to
// half a sample of wall time for the odometry stamped t_k, which the robot publishes just before /clock t_k.
#include <iosfwd>
#include <string>

#include "huygens/cli/commands.hpp"
#include "run/node_common.hpp"

namespace huygens {

enum class OdomSource { kOdom, kJointStates };

struct TrackNodeOptions {
  std::string scenario;
  std::string out_dir;
  NodeFlags node;
  TrackingFlags flags;     ///< --sample-time, --counts-per-rev, --gains, as track
  std::string controller;  ///< empty: tracking.controller (synchronization is refused: it is torque level)
  OdomSource odom_source = OdomSource::kOdom;
  /// Wall time to wait for the robot's first message, and the longest silence of the robot during the run [s], > 0.
  double wait_for_robot_s = 10.0;
};

/// 0, 2 bad input (a second track node on the namespace), 3 no robot (nothing within wait_for_robot_s, or it went
/// silent: the files of the samples so far are written), 4 diverged (files written).
int run_track_node(const TrackNodeOptions& options, std::ostream& out, std::ostream& err);

}  // namespace huygens
