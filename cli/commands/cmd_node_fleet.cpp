// `huygens node fleet-member SCENARIO --id I -o OUTDIR [...]`: one robot of a fleet scenario as its own process over
// DDS (cli/run/node_fleet.hpp, docs/ros2.md "Fleet members", docs/cli.md).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "huygens/cli/commands.hpp"
#include "run/node_fleet.hpp"

namespace huygens {
namespace {

/// The flags of FleetRunFlags, which `launch fleet` passes on to every member.
void add_fleet_run_flags(CLI::App* sub, FleetRunFlags* f) {
  sub->add_option("--domain-id", f->domain_id, "DDS domain id (default: ROS_DOMAIN_ID, else 0)");
  sub->add_option("--time-scale", f->time_scale, "K: run K times faster than real time (default 1)");
  sub->add_option("--delay", f->delay_s, "injected delay [scenario s] on every received message (default 0)");
  sub->add_option("--loss", f->loss, "injected loss probability in [0, 1) per received message (default 0)");
  sub->add_option("--seed", f->seed, "seed of the injected loss (default 1)");
  sub->add_option("--peer-timeout", f->peer_timeout_s,
                  "wall time to wait for every neighbour at start [s] (default 10)");
  sub->add_option("--lease", f->lease_s, "liveliness lease of the path-parameter writers [wall s] (default 0.5)");
  sub->add_option("--duration", f->duration_s, "scenario time to run [s], overrides fleet.duration");
}

}  // namespace

Command add_node_fleet_member_command(CLI::App& node) {
  auto o = std::make_shared<FleetMemberCommandOptions>();
  o->handle_signals = true;
  CLI::App* sub = node.add_subcommand(
      "fleet-member",
      "One robot of a fleet scenario as its own process: exchanges its path parameter with its neighbours over DDS "
      "(docs/ros2.md); writes robot_<id>.csv and summary.json to OUTDIR");
  sub->add_option("scenario", o->scenario, "scenario YAML with a fleet: block (docs/scenario.md)")->required();
  sub->add_option("--id", o->id, "this robot's id, 1..robots")->required();
  sub->add_option("-o,--out", o->out_dir, "output directory, created when the files are written")->required();
  add_fleet_run_flags(sub, &o->run);
  sub->add_option("--start-at", o->start_at_s,
                  "the common start [s since the epoch] (huygens launch fleet passes it; default: when the neighbours "
                  "are found)");
  return {sub, [o] { return run_node_fleet_member(*o, std::cout, std::cerr); }};
}

Command add_launch_fleet_command(CLI::App& launch) {
  auto o = std::make_shared<LaunchFleetCommandOptions>();
  CLI::App* sub = launch.add_subcommand(
      "fleet",
      "Every robot of a fleet scenario as a fleet-member process over DDS; collect their files into OUTDIR "
      "(robot_<id>.csv, coordination.csv, summary.json, members/); exit non-zero if a member failed");
  sub->add_option("scenario", o->scenario, "scenario YAML with a fleet: block (docs/scenario.md)")->required();
  sub->add_option("-o,--out", o->out_dir, "output directory")->required();
  add_fleet_run_flags(sub, &o->run);
  return {sub, [o] { return run_launch_fleet(*o, std::cout, std::cerr); }};
}

}  // namespace huygens
