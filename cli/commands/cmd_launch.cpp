// `huygens launch SYSTEM ...`: a whole system of nodes as processes on this machine (docs/ros2.md), under the
// supervision of run/process_group.hpp. A table of systems.
#include <CLI/CLI.hpp>
#include <vector>

#include "huygens/cli/commands.hpp"
#include "run/node_fleet.hpp"

namespace huygens {

Command add_launch_command(CLI::App& app) {
  CLI::App* launch = app.add_subcommand("launch", "Start a system of nodes over DDS on this machine (docs/ros2.md)");
  launch->require_subcommand(1);
  const std::vector<Command> systems = {
      add_launch_fleet_command(*launch),
  };
  return {launch, [systems] {
            for (const Command& c : systems) {
              if (c.app->parsed()) return c.run();
            }
            return 2;
          }};
}

}  // namespace huygens
