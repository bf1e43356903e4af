// plan_trajectory(): path -> profile -> rows -> checker -> refinement (plan_trajectory.hpp).
#include "huygens/planner/plan_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iterator>
#include <sstream>
#include <utility>

#include "huygens/model/csv.hpp"
#include "huygens/planner/path_length_bound.hpp"
#include "huygens/planner/trajectory_sampler.hpp"

namespace huygens {
namespace {

std::string str(double x) { return format_csv_number(x); }

void set_outcome(PlanResult* r, PlanOutcome outcome, Status status) {
  r->outcome = outcome;
  r->status = std::move(status);
}

/// The outcome of a route search that did not give an exact route.
PlanOutcome route_outcome(RouteTermination t) {
  switch (t) {
    case RouteTermination::kExact:
      return PlanOutcome::kPlanned;
    case RouteTermination::kApproximate:
      return PlanOutcome::kPlannedApproximateRoute;
    case RouteTermination::kTimeout:
    case RouteTermination::kInvalidStart:
    case RouteTermination::kInvalidGoal:
      return PlanOutcome::kNoSolution;
    case RouteTermination::kNotCertified:
      return PlanOutcome::kRouteNotCertified;
    case RouteTermination::kBadInput:
      return PlanOutcome::kBadInput;
  }
  return PlanOutcome::kBadInput;
}

/// The route's part of stage 1: the search, then its path as a BuildPathResult (requested end = the goal).
void search_route(const RouteSearch& search, const Limits& limits, const PlanOptions& options, PlanResult* r) {
  r->stage = PlanStage::kRoute;
  PlanRoute route{search, {}};
  if (options.transitions) route.options.fillets = *options.transitions == TransitionMode::kClothoid;
  r->transitions = route.options.fillets ? TransitionMode::kClothoid : TransitionMode::kStop;
  route.result = plan_route(route.request, limits, route.options, options.deadline);
  BuildPathResult& built = r->built;
  built.path = route.result.path;
  built.requested_end = route.request.goal;
  built.realised_end = route.result.path.end_pose();
  built.end_position_shift_m =
      std::hypot(built.realised_end.x_m - route.request.goal.x_m, built.realised_end.y_m - route.request.goal.y_m);
  built.end_heading_shift_rad = std::remainder(built.realised_end.theta_rad - route.request.goal.theta_rad, 2.0 * M_PI);
  r->hit_deadline = route.result.stats.time_budget_hit;
  set_outcome(r, route_outcome(route.result.termination), route.result.status);
  r->route = std::move(route);
}

/// Stage 5: refines r->trajectory (checked, planned under `limits`) and, when accepted, replaces it and its report.
void refine(const PlanRequest& request, const PlanOptions& options, PlanResult* r) {
  r->stage = PlanStage::kRefine;
  PlanRefinement& out = r->refinement.emplace();
  out.warm_start = r->trajectory;
  out.options = *options.refine;
  out.options.sample_dt_s = options.dt_s;
  std::optional<RefineClearance> clearance;  // a route's map: the warm start is the route's trajectory, clear of it
  if (r->route) {
    clearance = RefineClearance{r->route->request.map, r->route->request.footprint_radius_m};
    const double bound = r->route->result.length_lower_bound_m;
    if (std::isfinite(bound)) out.duration_lower_bound_s = min_rest_to_rest_duration(bound, request.limits);
  }
  out.result = refine_min_time(r->trajectory, request.limits, out.options, clearance, options.deadline);
  out.termination = out.result.termination;
  r->hit_deadline = r->hit_deadline || out.result.hit_deadline;
  if (!out.result.status.ok()) {
    out.reason = out.result.status.message;
  } else if (out.result.gained()) {
    CheckReport report = check_trajectory(out.result.trajectory, request.limits);
    if (report.ok) {
      r->trajectory = out.result.trajectory;
      r->report = std::move(report);
      return;
    }
    out.termination = RefineTermination::kRejected;
    out.reason = "refine: the refined trajectory fails the checker: " +
                 (report.violations.empty() ? std::string("(no detail)") : report.violations.front());
  }
  if (out.termination == RefineTermination::kNoGain) return;  // not an error: the warm start is already as fast
  set_outcome(r, PlanOutcome::kPlannedRefineFellBack, Status::NotConverged(out.reason));
}

}  // namespace

bool PlanOptions::IsValid(std::string* error) const {
  std::string why;
  if (!std::isfinite(dt_s) || dt_s <= 0.0) {
    why = "dt " + str(dt_s) + " s must be positive and finite";
  } else if (!std::isfinite(max_rows) || max_rows <= 0.0) {
    why = "max_rows " + str(max_rows) + " must be positive and finite";
  } else if (refine && !refine->IsValid(&why)) {
    why = "refine: " + why;
  }
  if (error) *error = why;
  return why.empty();
}

std::string dominant_limit(const ProfileResult& profile, const Limits& limits) {
  struct Share {
    const char* name;
    double value;
    const char* unit;
    double time_s;
  };
  Share shares[] = {{"v_max", limits.v_max_mps, "m/s", 0.0},
                    {"a_max", limits.a_max_mps2, "m/s^2", 0.0},
                    {"omega_max", limits.omega_max_radps, "rad/s", 0.0},
                    {"alpha_max", limits.alpha_max_radps2, "rad/s^2", 0.0}};
  for (const ProfileArc& a : profile.arcs) {
    const double dt = a.t1_s - a.t0_s;
    switch (a.constraint) {
      case ProfileConstraint::kVelocity:
        shares[0].time_s += dt;
        break;
      case ProfileConstraint::kAccel:
      case ProfileConstraint::kDecel:
        shares[1].time_s += dt;
        break;
      case ProfileConstraint::kOmega:
        shares[2].time_s += dt;
        break;
      case ProfileConstraint::kAlphaAccel:
      case ProfileConstraint::kAlphaDecel:
      case ProfileConstraint::kAlphaBand:
        shares[3].time_s += dt;
        break;
      case ProfileConstraint::kTurn:
        shares[a.alpha == 0.0 ? 2 : 3].time_s += dt;
        break;
    }
  }
  const Share& top = *std::max_element(std::begin(shares), std::end(shares),
                                       [](const Share& x, const Share& y) { return x.time_s < y.time_s; });
  const double percent = profile.duration_s > 0.0 ? 100.0 * top.time_s / profile.duration_s : 0.0;
  std::ostringstream os;
  os << top.name << " " << str(top.value) << " " << top.unit << " binds " << std::setprecision(3) << percent
     << " % of its " << std::setprecision(6) << profile.duration_s << " s";
  return os.str();
}

const char* plan_outcome_name(PlanOutcome outcome) {
  switch (outcome) {
    case PlanOutcome::kPlanned:
      return "planned";
    case PlanOutcome::kPlannedApproximateRoute:
      return "planned_approximate_route";
    case PlanOutcome::kPlannedRefineFellBack:
      return "planned_refine_fell_back";
    case PlanOutcome::kNoSolution:
      return "no_solution";
    case PlanOutcome::kBadInput:
      return "bad_input";
    case PlanOutcome::kRouteNotCertified:
      return "route_not_certified";
    case PlanOutcome::kInternalCheckFailed:
      return "internal_check_failed";
  }
  return "bad_input";
}

bool PlanResult::has_trajectory() const {
  return outcome == PlanOutcome::kPlanned || outcome == PlanOutcome::kPlannedApproximateRoute ||
         outcome == PlanOutcome::kPlannedRefineFellBack;
}

PlanResult plan_path(const PlanRequest& request, const PlanOptions& options) {
  PlanResult r;
  std::string why;
  if (!options.IsValid(&why)) {
    set_outcome(&r, PlanOutcome::kBadInput, Status::BadInput("plan: " + why));
    return r;
  }
  if (options.refine && (request.speeds.v_start_mps != 0.0 || request.speeds.v_end_mps != 0.0)) {
    set_outcome(
        &r, PlanOutcome::kBadInput,
        Status::BadInput("plan: the refinement plans from rest to rest: v_start " + str(request.speeds.v_start_mps) +
                         " m/s and v_end " + str(request.speeds.v_end_mps) + " m/s must be 0"));
    return r;
  }
  if (const auto* search = std::get_if<RouteSearch>(&request.geometry)) {
    search_route(*search, request.limits, options, &r);
    return r;
  }
  r.stage = PlanStage::kPath;
  PathSpec spec = std::get<PathSpec>(request.geometry);
  if (options.transitions) spec.transitions = *options.transitions;
  r.transitions = spec.transitions;
  r.built = build_path(spec, request.limits);
  // build_path fails on bad input only
  set_outcome(&r, r.built.status.ok() ? PlanOutcome::kPlanned : PlanOutcome::kBadInput, r.built.status);
  return r;
}

PlanResult plan_trajectory(const PlanRequest& request, const PlanOptions& options) {
  PlanResult r = plan_path(request, options);
  if (r.outcome != PlanOutcome::kPlanned && r.outcome != PlanOutcome::kPlannedApproximateRoute) return r;
  r.stage = PlanStage::kProfile;
  r.profile = compute_speed_profile(r.built.path, request.limits, request.speeds);
  if (!r.profile.status.ok()) {
    const bool bad = r.profile.status.code == StatusCode::kBadInput;
    set_outcome(&r, bad ? PlanOutcome::kBadInput : PlanOutcome::kNoSolution, r.profile.status);
    return r;
  }
  r.stage = PlanStage::kSample;
  if (r.profile.duration_s / options.dt_s > options.max_rows) {
    set_outcome(&r, PlanOutcome::kBadInput,
                Status::BadInput("plan: dt " + str(options.dt_s) + " s gives more than " + str(options.max_rows) +
                                 " rows: the trajectory is too long to sample at that spacing (" +
                                 dominant_limit(r.profile, request.limits) + ")"));
    return r;
  }
  r.trajectory = sample_trajectory(r.built.path, r.profile, {options.dt_s});
  r.stage = PlanStage::kCheck;
  r.report = check_trajectory(r.trajectory, request.limits);
  if (!r.report.ok) {
    set_outcome(
        &r, PlanOutcome::kInternalCheckFailed,
        Status::Internal("plan: the planned trajectory fails the checker (" + std::to_string(r.report.violation_count) +
                         " violations)" + (r.report.violations.empty() ? "" : ": " + r.report.violations.front())));
    return r;
  }
  if (options.refine && r.outcome == PlanOutcome::kPlanned) refine(request, options, &r);
  return r;
}

}  // namespace huygens
