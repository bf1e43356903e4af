#pragma once
// The subcommands of `huygens node` and `huygens launch` (cmd_node.cpp, cmd_launch.cpp: one line each in their
// tables). Each add_*_command declares its flags on the parent and is defined beside what it runs (node_robot.cpp,
// node_track.cpp, node_launch.cpp). They exist only with HUYGENS_WITH_DDS; without it `node` and `launch` print one
// line and exit 2.
#include <iosfwd>
#include <string>
#include <vector>

#include "huygens/cli/commands.hpp"

namespace huygens {

#if HUYGENS_HAS_DDS
Command add_node_robot_command(CLI::App& node);
Command add_node_track_command(CLI::App& node);
Command add_launch_track_command(CLI::App& launch);
#endif

/// Runs the parsed one of `subcommands` (the parent requires one).
int run_parsed_subcommand(const std::vector<Command>& subcommands);
/// Declares parent command `name` with `description`; with DDS it requires one of its subcommands, without DDS it
/// takes any arguments and says in one line that it is not built.
CLI::App* add_dds_parent_command(CLI::App& app, const std::string& name, const std::string& description);
/// `name`'s run without DDS: "huygens NAME: not built (...)" on `err`, exit 2.
int report_dds_not_built(const std::string& name, std::ostream& err);

}  // namespace huygens
