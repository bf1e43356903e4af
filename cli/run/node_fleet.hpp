#pragma once
// `huygens node fleet-member` (private to cli/): one robot of a fleet scenario as its own process, exchanging its
// path parameter with its neighbours of the communication graph over DDS (docs/ros2.md, "Fleet members").
//
// Topics: robot I publishes huygens_msgs/PathParameter on fleet_member_topic(I) = "/fleet/robotI/path_parameter"
// (QoS: rclcpp's default, reliable keep-last 10, with AUTOMATIC liveliness of lease `lease_s`) every sample, and
// subscribes the topics of its neighbours with the same QoS.
// Time: scenario time t = K (wall clock - start), K = time_scale; sample k runs at start + k T / K (T the scenario's
// sample time) on this host's clock, so members that are given the same start (`start_at_s`, seconds since the
// epoch, which `huygens launch fleet` passes) run the same grid of t_k = k T. A message's header.stamp is its t_k
// (scenario seconds). The clocks of the members are assumed to be one clock (one host) or synchronised (NTP/PTP)
// to well below T / K.
// Receive: every sample (of any neighbour) taken from DDS is checked (sender id, finite stamp and values; else
// counted malformed and dropped), then dropped with probability `loss` (seeded: injected loss), then held until
// stamp + delay_s <= t (injected delay, scenario seconds); of what is due, a message whose stamp is not newer than
// the one in use is stale (dropped, counted: reordering, duplicates). The consensus uses the newest one.
// Liveliness: a neighbour whose writer's liveliness runs out (DDS AUTOMATIC liveliness, lease `lease_s` of wall
// time: a process that died or hangs) is noticed at the first sample after Cyclone reports it, i.e. within
// lease_s + T / K of wall time after its last assertion, reported on stderr and in summary.json, and dropped from
// the consensus for the rest of the run (policy kDropLost): the member follows on with its remaining neighbours, or
// alone at the leader's speed v_L. The loop is driven by this host's clock and never waits on a neighbour, so it
// ends at the scenario's duration whatever the others do.
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

#include "huygens/model/status.hpp"

namespace CLI {
class App;
}

namespace huygens {

struct Command;

/// The topic of robot `id` (1-based).
std::string fleet_member_topic(int id);

/// The flags a member takes and the launcher passes on to every member.
struct FleetRunFlags {
  std::optional<int> domain_id;      ///< unset: ROS_DOMAIN_ID, else 0
  double time_scale = 1.0;           ///< K > 0: scenario seconds per wall second
  double delay_s = 0.0;              ///< injected delay [scenario s] >= 0, on top of the transport's
  double loss = 0.0;                 ///< injected loss probability in [0, 1), per received message
  std::uint64_t seed = 1;            ///< of the injected loss (with the id)
  double peer_timeout_s = 10.0;      ///< wall time to wait for every neighbour at start, > 0
  double lease_s = 0.5;              ///< liveliness lease of the writers [wall s], > 0
  std::optional<double> duration_s;  ///< overrides fleet.duration [scenario s], > 0
};

/// BadInput naming the first flag out of range.
Status check_fleet_run_flags(const FleetRunFlags& flags);

struct FleetMemberCommandOptions {
  std::string scenario;              ///< scenario file with a `fleet:` block
  int id = 0;                        ///< this robot's id, 1..robots
  std::string out_dir;               ///< robot_<id>.csv and summary.json
  FleetRunFlags run;                 ///< time scale, injection, timeouts
  std::optional<double> start_at_s;  ///< the common start [s since the epoch]; unset: when the neighbours are found
  bool handle_signals = false;       ///< SIGINT/SIGTERM/SIGHUP end the run at the next sample, files written (the CLI)
};

/// Runs the member and writes OUTDIR/{robot_<id>.csv, summary.json}. Returns 0 (ran to the end, whatever neighbours
/// it lost), 2 bad input (nothing written), 3 a neighbour never appeared within peer_timeout_s (the line names the
/// missing ids; nothing written), 4 its robot diverged (files written), 130/143 stopped by SIGINT/SIGTERM (files
/// written), 2 also when DDS is not built.
int run_node_fleet_member(const FleetMemberCommandOptions& options, std::ostream& out, std::ostream& err);
/// Declares `fleet-member` under the `node` command (cli/commands/cmd_node_fleet.cpp).
Command add_node_fleet_member_command(CLI::App& node);

/// `huygens launch fleet SCENARIO -o OUTDIR [...]`: one fleet-member process per robot (this executable), supervised
/// by a ProcessGroup (run/process_group.hpp), all given the same --start-at (now + kLaunchStartMargin_s).
struct LaunchFleetCommandOptions {
  std::string scenario;
  std::string out_dir;
  FleetRunFlags run;  ///< passed on to every member
};

/// The members' common start is this long after the launch [wall s]: time to exec and discover each other on
/// loopback (measured: well under 1 s); members that start later catch up on the sample grid.
inline constexpr double kLaunchStartMargin_s = 2.0;

/// Starts the members, waits for them (a member that fails does not stop the others: they follow the liveliness
/// policy; Ctrl-C stops all, each writes its files), and writes OUTDIR/{robot_<id>.csv, coordination.csv,
/// summary.json} from the members' files, which stay under OUTDIR/members/<id>/ with their logs
/// OUTDIR/members/<id>.log. Returns 0 when every member exited 0, else the first failed member's exit code (130 on
/// Ctrl-C), 2 on bad input (nothing started).
int run_launch_fleet(const LaunchFleetCommandOptions& options, std::ostream& out, std::ostream& err);
/// Declares `fleet` under the `launch` command.
Command add_launch_fleet_command(CLI::App& launch);

}  // namespace huygens
