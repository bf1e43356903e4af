#pragma once
// `huygens plan` on a scenario with `goal` and `map`: the route search's part of the command (plan_route.cpp), its
// block of summary.json and its layers of the path panel (plot_plan_map.cpp). docs/cli.md, "Route search".
#include "huygens/scenario/scenario.hpp"
#include "report/summary_json.hpp"
#include "run/plan_run.hpp"

namespace huygens {

/// What `scenario` asks to plan under `limits`: its route search (goal, map, planner, the robot's footprint) when it
/// has `goal` and `map`, else its path.
PlanRequest plan_request(const Scenario& scenario, const Limits& limits, const ProfileOptions& speeds = {});

/// Ok, or kBadInput "`huygens COMMAND`: route planning not built (HUYGENS_WITH_OMPL=OFF)" when `scenario` asks for
/// a route search (goal and map) and this build has no route planner (huygens/config.hpp: HUYGENS_HAS_OMPL 0).
Status require_route_planner(const Scenario& scenario, const std::string& command);

/// Searches the route of `scenario` under run->used (limits, transitions), and sets run->plan's route and built (the
/// route's path; requested end = the goal): plan_path (plan_trajectory.hpp). kNoSolution: no exact route
/// (run->plan.route->result.approximate tells whether there is an approximate one); kNotConverged: the converted
/// path failed its clearance re-check. The message starts with the scenario file.
Status plan_route_run(const Scenario& scenario, PlanRun* run);

/// "approximate_trajectory.csv" when the run holds an approximate route (it does not reach the goal), else
/// "trajectory.csv".
std::string trajectory_file_name(const PlanRun& run);

/// The line `huygens plan` prints about the search (with its wall-clock times, which no file holds).
std::string route_summary_line(const PlanRoute& route);

/// summary.json's "route" block: planner settings used, iterations, whether the time budget was hit, the OMPL and
/// the simplified route, the corners, the clearance certificate, approximate and the distance to the goal.
/// Wall-clock times are left out: the file is the same byte for byte for the same seed and iterations.
summary::Json route_summary_json(const PlanRoute& route);

/// The map (walls, obstacles), the clearance the footprint needs around them, the footprint at the start and the
/// goal, OMPL's route and the simplified route, drawn into the path panel.
void add_route_layers(const PlanRoute& route, plot::Panel* panel);

}  // namespace huygens
