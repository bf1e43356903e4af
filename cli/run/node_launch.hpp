#pragma once
// `huygens launch track SCENARIO -o OUTDIR`: the robot node and the track node (node_robot.hpp, node_track.hpp) as two
// processes of this executable on one domain (--domain-id, else ROS_DOMAIN_ID, else 0) and namespace, under a
// ProcessGroup (process_group.hpp). Each runs in a scratch directory of the system's temporary folder with its
// stdout and stderr in a log; when the track node ends (its reference and settle time done, or a failure) the robot
// is stopped (SIGTERM: it writes robot.csv and exits 0). SIGINT/SIGTERM to the launcher stop both. Then OUTDIR gets,
// staged and committed together (huygens/cli/output.hpp): tracking.csv, summary.json (the track node's), robot.csv
// (the robot's) and logs/robot.log, logs/track.log, whichever exist; the scratch directory is removed. Exit: the
// first non-zero child's code (2 a second launch on this domain and namespace, 3 no robot, 4 diverged, 128 + signal),
// 130/143 when interrupted, 124 past the deadline (the scenario's time / K + the waits + kLaunchMargin_s), else 0.
#include <iosfwd>
#include <string>

#include "run/node_common.hpp"

namespace huygens {

/// Wall time the launcher allows beyond the run's own before it stops the nodes [s].
inline constexpr double kLaunchMargin_s = 30.0;

struct LaunchTrackOptions {
  std::string scenario;
  std::string out_dir;
  NodeFlags node;
  double wait_for_robot_s = 10.0;  ///< passed to the track node's --wait-for-robot [s], > 0
  double grace_s = 3.0;            ///< between SIGTERM and SIGKILL when the launcher stops a node [s], > 0
};

int run_launch_track(const LaunchTrackOptions& options, std::ostream& out, std::ostream& err);

}  // namespace huygens
