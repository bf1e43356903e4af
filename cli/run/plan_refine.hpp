#pragma once
// `huygens plan --refine` (docs/cli.md): the planned (composite-path) trajectory is the warm start of the
// minimum-time refinement (planner/min_time_refine.hpp). The refined trajectory, re-sampled at --dt, replaces it
// only when Ipopt converged and the result passes the trajectory checker, the certified clearance check (with a
// map), reaches the goal and is faster; when it converges to the warm start's duration (nothing to gain, e.g. a
// straight line) the warm start is written and the command succeeds; otherwise the warm start is written, the
// reason given in one line and in summary.json, and the command exits 4.
#include <limits>
#include <string>

#include "huygens/cli/commands.hpp"
#include "huygens/planner/min_time_refine.hpp"
#include "run/plan_run.hpp"

namespace huygens {

struct PlanRefinement {
  bool refined = false;   ///< the refined trajectory replaced the warm start in the PlanRun
  bool no_gain = false;   ///< Ipopt converged to the warm start's duration: the warm start is kept, exit 0
  std::string reason;     ///< why not, one line (empty when refined)
  RefineOptions options;  ///< the options used
  RefineResult result;
  Trajectory warm_start;  ///< the composite-path trajectory (written as warm_start.csv)
  /// No trajectory between the route's start and goal is faster than this (route's length bound at v_max, a_max:
  /// path_length_bound.hpp); NaN without a route, or when the bound is not available.
  double duration_lower_bound_s = std::numeric_limits<double>::quiet_NaN();
};

/// --refine-intervals >= 2, --refine-hessian exact|lbfgs, --refine-time-budget > 0, --v-start = --v-end = 0 (the
/// refinement goes from rest to rest); names the flag and value.
Status validate_refine_flags(const PlanCommandOptions& options);

/// Refines run->trajectory (checked, planned under run->used.limits); on acceptance replaces run->trajectory and
/// run->report by the refined trajectory and its checker report.
PlanRefinement refine_plan(const RefineFlags& flags, PlanRun* run);

/// plan_summary_json(run) with the refined duration and length and a "refine" block (docs/cli.md); "status" is
/// "not_converged" when the warm start was kept.
std::string refined_summary_json(const PlanRun& run, const PlanRefinement& refinement);

/// One line for stdout: refined duration against the warm start, or why the warm start was kept.
std::string refine_summary_line(const PlanRefinement& refinement);

}  // namespace huygens
