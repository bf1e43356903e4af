// `huygens node KIND ...`: one huygens process on the DDS domain, wire-compatible with ROS 2 (docs/ros2.md "Nodes").
// This file is the table of kinds; each is declared and run beside its code (run/node_commands.hpp).
#include <CLI/CLI.hpp>
#include <iostream>
#include <vector>

#include "run/node_commands.hpp"
#include "run/node_fleet.hpp"

namespace huygens {

Command add_node_command(CLI::App& app) {
  CLI::App* node = add_dds_parent_command(
      app, "node", "Run one node over DDS (ROS 2 compatible): the simulated robot base or the tracking controller");
#if HUYGENS_HAS_DDS
  const std::vector<Command> kinds = {
      add_node_robot_command(*node),  // huygens node robot ROBOT_SCENARIO
      add_node_track_command(*node),  // huygens node track SCENARIO -o OUTDIR
      add_node_fleet_member_command(*node),
  };
  return {node, [kinds] { return run_parsed_subcommand(kinds); }};
#else
  return {node, [] { return report_dds_not_built("node", std::cerr); }};
#endif
}

}  // namespace huygens
