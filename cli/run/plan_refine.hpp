#pragma once
// `huygens plan --refine` (docs/cli.md): the planned (composite-path) trajectory is the warm start of the
// minimum-time refinement (planner/min_time_refine.hpp), run by plan_trajectory (planner/plan_trajectory.hpp). The
// refined trajectory, re-sampled at --dt, replaces it only when Ipopt converged and the result passes the trajectory
// checker, the certified clearance check (with a map), reaches the goal and is faster; when it converges to the warm
// start's duration (nothing to gain, e.g. a straight line) the warm start is written and the command succeeds;
// otherwise the warm start is written, the reason given in one line and in summary.json, and the command exits 4.
#include <string>

#include "huygens/cli/commands.hpp"
#include "huygens/planner/plan_trajectory.hpp"
#include "report/summary_json.hpp"

namespace huygens {

/// --refine-intervals >= 2, --refine-hessian exact|lbfgs, --refine-time-budget > 0, --v-start = --v-end = 0 (the
/// refinement goes from rest to rest); names the flag and value.
Status validate_refine_flags(const PlanCommandOptions& options);

/// The refinement options the flags ask for (plan_trajectory sets the row spacing from --dt).
RefineOptions refine_options(const RefineFlags& flags);

/// summary.json's "refine" block (docs/cli.md).
summary::Json refine_summary_json(const PlanRefinement& refinement);

/// One line for stdout: refined duration against the warm start, or why the warm start was kept.
std::string refine_summary_line(const PlanRefinement& refinement);

}  // namespace huygens
