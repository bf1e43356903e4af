#pragma once
// What `huygens plan` computed, in one struct that its writers read: the summary (plan_summary.cpp)
// and the figure (plot_plan.cpp). The pipeline itself is in cmd_plan.cpp.
#include <map>
#include <optional>
#include <string>

#include "huygens/model/limits.hpp"
#include "huygens/model/trajectory.hpp"
#include "huygens/model/trajectory_check.hpp"
#include "huygens/planner/path_builder.hpp"
#include "huygens/planner/path_spec.hpp"
#include "huygens/planner/route_planner.hpp"
#include "huygens/planner/speed_profile.hpp"
#include "huygens/plot/plot.hpp"

namespace huygens {

/// The values actually used: the scenario's, each overridden by the flag of the same meaning.
struct PlanInputs {
  std::string scenario_file;
  Limits limits;
  double dt_s = 0.01;
  TransitionMode transitions = TransitionMode::kClothoid;
  ProfileOptions speeds;  ///< v_start, v_end
};

/// A route search (`goal` and `map` in the scenario): what was asked and what the search returned.
struct PlanRoute {
  RouteRequest request;
  RoutePlannerOptions options;
  RouteResult result;
};

struct PlanRun {
  PlanInputs used;
  std::optional<PlanRoute> route;  ///< set for a scenario with `goal` and `map`
  BuildPathResult built;           ///< the path, its transitions, requested vs realised end pose
  ProfileResult profile;
  Trajectory trajectory;  ///< the rows of trajectory.csv
  bool refined = false;   ///< plan --refine accepted: `trajectory` is the refined one, drawn over the warm start
  CheckReport report;     ///< check_trajectory of `trajectory` (row_base 0: rows are sample indices)
};

/// Total time of the profile's arcs per constraint that shapes them [s], ordered by the enum.
std::map<ProfileConstraint, double> time_by_constraint(const ProfileResult& profile);

/// "clothoid" or "stop", as in scenario files.
const char* transition_mode_name(TransitionMode mode);

/// summary.json: status, duration, length, peaks with limits and where they occur, transitions, end
/// pose shift, profile arcs and time per constraint, the values used, rows. Non-finite numbers are null.
std::string plan_summary_json(const PlanRun& run);

/// plan.png / plan.svg: the path to scale and v, omega, a, alpha against time with their limits.
plot::Figure plan_figure(const PlanRun& run);
/// Its path panel (plot_plan_path.cpp), in `cell`.
plot::Panel plan_path_panel(const PlanRun& run, const plot::Cell& cell);

}  // namespace huygens
