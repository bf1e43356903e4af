#include "run/plan_refine.hpp"

#include <cmath>
#include <sstream>

#include "huygens/config.hpp"

namespace huygens {
namespace {

using summary::Json;
using summary::number;

std::string str(double x) {
  std::ostringstream os;
  os.precision(17);
  os << x;
  return os.str();
}

double gained_share(const PlanRefinement& r) {
  const double ws = r.result.warm_start_duration_s;
  return ws > 0.0 ? (ws - r.result.duration_s) / ws : NAN;
}

}  // namespace

Json refine_summary_json(const PlanRefinement& r) {
  const RefineResult& res = r.result;
  Json j = {{"status", r.refined()   ? "ok"
                       : r.no_gain() ? "no_gain"
                                     : "not_converged"},
            {"termination", refine_termination_name(r.termination)},
            {"reason", r.reason},
            {"intervals", r.options.intervals},
            {"hessian", r.options.exact_hessian ? "exact" : "lbfgs"},
            {"time_budget_s", number(r.options.time_budget_s)},
            {"hit_deadline", res.hit_deadline},
            {"warm_start_duration_s", number(res.warm_start_duration_s)},
            {"duration_s", number(r.refined() ? res.duration_s : res.warm_start_duration_s)},
            {"refined_duration_s", res.motion.a_mps2.empty() ? Json(nullptr) : number(res.duration_s)},
            {"time_gained_s", number(r.refined() ? res.warm_start_duration_s - res.duration_s : 0.0)},
            {"time_gained_share", number(r.refined() ? gained_share(r) : 0.0)},
            {"duration_lower_bound_s", number(r.duration_lower_bound_s)},
            {"iterations", res.iterations},
            {"rounds", res.rounds},
            {"solve_time_s", number(res.solve_seconds)},
            {"solver_status", res.solver_status},
            {"variables", res.variables},
            {"constraints", res.constraints},
            {"clearance_constraints", res.clearance_constraints},
            {"clearance_subpoints", res.clearance_subpoints},
            {"fallback_reason", res.fallback_reason},
            {"time_scale", number(res.time_scale)},
            {"end_position_error_m", number(res.end_position_error_m)},
            {"end_heading_error_rad", number(res.end_heading_error_rad)}};
  if (res.clearance) {
    j["clearance"] = {{"ok", res.clearance->ok},
                      {"certified_lower_m", number(res.clearance->certified_lower_m)},
                      {"min_distance_m", number(res.clearance->min_distance_m)},
                      {"min_at_s", number(res.clearance->min_at)}};
  } else {
    j["clearance"] = nullptr;  // no map: nothing to keep clear of
  }
  return j;
}

Status validate_refine_flags(const PlanCommandOptions& o) {
#if !HUYGENS_HAS_IPOPT  // docs/architecture.md, "Optional components"
  return Status::BadInput("`huygens plan`: refinement not built (HUYGENS_WITH_IPOPT=OFF)");
#endif
  const RefineFlags& f = o.refine;
  if (o.v_start_mps != 0.0 || o.v_end_mps != 0.0) {
    return Status::BadInput("plan: --refine plans from rest to rest: --v-start " + str(o.v_start_mps) +
                            " and --v-end " + str(o.v_end_mps) + " must be 0");
  }
  if (f.intervals < 2) {
    return Status::BadInput("plan: --refine-intervals " + std::to_string(f.intervals) + " must be >= 2");
  }
  if (f.hessian != "exact" && f.hessian != "lbfgs") {
    return Status::BadInput("plan: --refine-hessian '" + f.hessian + "' must be 'exact' or 'lbfgs'");
  }
  if (!std::isfinite(f.time_budget_s) || f.time_budget_s <= 0.0) {
    return Status::BadInput("plan: --refine-time-budget " + str(f.time_budget_s) + " s must be positive");
  }
  return Status::Ok();
}

RefineOptions refine_options(const RefineFlags& flags) {
  RefineOptions options;
  options.intervals = flags.intervals;
  options.exact_hessian = flags.hessian == "exact";
  options.time_budget_s = flags.time_budget_s;
  return options;
}

std::string refine_summary_line(const PlanRefinement& r) {
  std::ostringstream os;
  if (r.refined()) {
    os << "plan: refined: " << r.result.duration_s << " s against " << r.result.warm_start_duration_s
       << " s for the warm start (" << 100.0 * gained_share(r) << " % shorter), " << r.options.intervals
       << " intervals, " << r.result.iterations << " Ipopt iterations in " << r.result.solve_seconds << " s";
    if (std::isfinite(r.duration_lower_bound_s)) {
      os << "; no rest-to-rest trajectory from start to goal is faster than " << r.duration_lower_bound_s << " s";
    }
  } else if (r.no_gain()) {
    os << "plan: refinement gained nothing (" << r.result.duration_s << " s against " << r.result.warm_start_duration_s
       << " s): the warm start is written";
  } else {
    os << "plan: refinement failed, the warm start is written: " << r.reason;
  }
  return os.str();
}

}  // namespace huygens
