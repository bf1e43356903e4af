// `huygens launch SYSTEM ...`: a whole system of nodes as processes on this machine (docs/ros2.md "Launch"), under
// the supervision of run/process_group.hpp. This file is the table of systems (run/node_commands.hpp).
#include <CLI/CLI.hpp>
#include <iostream>
#include <vector>

#include "run/node_commands.hpp"
#include "run/node_fleet.hpp"

namespace huygens {

Command add_launch_command(CLI::App& app) {
  CLI::App* launch = add_dds_parent_command(
      app, "launch", "Start a system of nodes over DDS on this machine, collect their files, stop them cleanly");
#if HUYGENS_HAS_DDS
  const std::vector<Command> systems = {
      add_launch_track_command(*launch),  // huygens launch track SCENARIO -o OUTDIR: robot node + track node
      add_launch_fleet_command(*launch),  // huygens launch fleet SCENARIO -o OUTDIR: one fleet-member per robot
  };
  return {launch, [systems] { return run_parsed_subcommand(systems); }};
#else
  return {launch, [] { return report_dds_not_built("launch", std::cerr); }};
#endif
}

int run_parsed_subcommand(const std::vector<Command>& subcommands) {
  for (const Command& c : subcommands) {
    if (c.app->parsed()) return c.run();
  }
  return 2;  // unreachable: the parent requires a subcommand
}

CLI::App* add_dds_parent_command(CLI::App& app, const std::string& name, const std::string& description) {
  CLI::App* parent = app.add_subcommand(name, description);
  if (HUYGENS_HAS_DDS) {
    parent->require_subcommand(1);
  } else {
    parent->allow_extras();
  }
  return parent;
}

int report_dds_not_built(const std::string& name, std::ostream& err) {
  err << "huygens " << name
      << ": not built (HUYGENS_WITH_DDS is off: install cyclonedds-dev and cyclonedds-tools and reconfigure)\n";
  return 2;
}

}  // namespace huygens
