// `huygens node SUBCOMMAND`: huygens' ROS 2 nodes (docs/ros2.md). A table of subcommands.
#include <CLI/CLI.hpp>
#include <vector>

#include "huygens/cli/commands.hpp"
#include "run/node_fleet.hpp"

namespace huygens {

Command add_node_command(CLI::App& app) {
  CLI::App* node = app.add_subcommand("node", "Run one huygens ROS 2 node over DDS (docs/ros2.md)");
  node->require_subcommand(1);
  const std::vector<Command> subs = {
      add_node_fleet_member_command(*node),
  };
  return {node, [subs] {
            for (const Command& c : subs) {
              if (c.app->parsed()) return c.run();
            }
            return 2;
          }};
}

}  // namespace huygens
