#pragma once
// What `huygens plan` computed, in one struct that its writers read: the summary (plan_summary.cpp) and the figure
// (plot_plan.cpp). The pipeline is the library's plan_trajectory (planner/plan_trajectory.hpp); cmd_plan.cpp
// parses, calls it and writes.
#include <map>
#include <string>

#include "huygens/model/limits.hpp"
#include "huygens/planner/path_spec.hpp"
#include "huygens/planner/plan_trajectory.hpp"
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

struct PlanRun {
  PlanInputs used;
  /// The route (with `goal` and `map`), the path, the profile, the rows of trajectory.csv (the refined ones when
  /// plan --refine was accepted: they are drawn over the warm start), the checker's report and the refinement.
  PlanResult plan;
};

/// Total time of the profile's arcs per constraint that shapes them [s], ordered by the enum.
std::map<ProfileConstraint, double> time_by_constraint(const ProfileResult& profile);

/// "clothoid" or "stop", as in scenario files.
const char* transition_mode_name(TransitionMode mode);

/// summary.json: status, outcome, duration, length, peaks with limits and where they occur, transitions, end pose
/// shift, profile arcs and time per constraint, the values used, rows; the route block (plan_route.hpp) and the
/// refine block (plan_refine.hpp) when there are. Non-finite numbers are null.
std::string plan_summary_json(const PlanRun& run);

/// plan.png / plan.svg: the path to scale and v, omega, a, alpha against time with their limits.
plot::Figure plan_figure(const PlanRun& run);
/// Its path panel (plot_plan_path.cpp), in `cell`.
plot::Panel plan_path_panel(const PlanRun& run, const plot::Cell& cell);

}  // namespace huygens
