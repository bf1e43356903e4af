#pragma once
// plan_trajectory(): the whole planning pipeline as one library call — what `huygens plan`, a Python binding, a DDS
// node or a user program calls. No file I/O, no printing: every stage's result comes back in one PlanResult.
//
//   request: a PathSpec, or a route to search (map, start, goal, footprint, planner options)
//   1. path        build_path (path_builder.hpp), or plan_route and its conversion (route_planner.hpp)
//   2. profile     the exact time-optimal speed profile under the limits (speed_profile.hpp)
//   3. sample      rows every dt and at every switch (trajectory_sampler.hpp)
//   4. check       the library's checker (model/trajectory_check.hpp): a planned trajectory must pass it
//   5. refine      optionally, the minimum-time refinement (min_time_refine.hpp) with the planned trajectory as its
//                  warm start, accepted only when it is faster and its rows pass the same checker
//
// The outcome says what came of it (PlanOutcome); a stage that fails leaves the later ones empty. Each algorithm's
// own termination is in its result (RouteResult::termination, RefineResult::termination). One Deadline bounds the
// route search and the refinement (each also within its own time_budget_s), in wall time; the result says whether
// it was hit.
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <variant>

#include "huygens/model/deadline.hpp"
#include "huygens/model/limits.hpp"
#include "huygens/model/status.hpp"
#include "huygens/model/trajectory.hpp"
#include "huygens/model/trajectory_check.hpp"
#include "huygens/planner/min_time_refine.hpp"
#include "huygens/planner/path_builder.hpp"
#include "huygens/planner/path_spec.hpp"
#include "huygens/planner/route_planner.hpp"
#include "huygens/planner/speed_profile.hpp"

namespace huygens {

/// A route to search (a scenario's `goal`, `map` and `planner`).
struct RouteSearch {
  RouteRequest request;         ///< map, start, goal, footprint
  RoutePlannerOptions options;  ///< `fillets` is replaced by PlanOptions::transitions when that is set
};

/// What to plan: `plan_trajectory({spec, limits})`, `plan_trajectory({route_search, limits, {0.0, 0.2}})`.
struct PlanRequest {
  std::variant<PathSpec, RouteSearch> geometry;  ///< the path's segments, or a route to search
  Limits limits;                                 ///< the hard limits (they also size the clothoid transitions)
  ProfileOptions speeds;                         ///< v_start, v_end; both 0 with refinement (rest to rest)

  PlanRequest() = default;
  PlanRequest(PathSpec path, const Limits& l, const ProfileOptions& s = {})
      : geometry(std::move(path)), limits(l), speeds(s) {}
  PlanRequest(RouteSearch route, const Limits& l, const ProfileOptions& s = {})
      : geometry(std::move(route)), limits(l), speeds(s) {}
};

/// How to plan it.
struct PlanOptions {
  /// Set: replaces PathSpec::transitions, or RoutePlannerOptions::fillets (kClothoid: fillets at the corners; kStop:
  /// stops with turns in place). Unset: the request's own.
  std::optional<TransitionMode> transitions;
  double dt_s = 0.01;     ///< row spacing of the trajectory [s], > 0 (rows also at every switch of the profile)
  double max_rows = 5e6;  ///< most rows (duration / dt_s), > 0; beyond it dt_s is too small for the path (kBadInput)
  /// Minimum-time refinement of the planned trajectory (its sample_dt_s is replaced by dt_s). Not run for an
  /// approximate route, which does not reach the goal.
  std::optional<RefineOptions> refine;
  /// Wall-clock budget of the whole call: the route search and the refinement stop at it, each also within its own
  /// time_budget_s. Default: never expires (unless its cancellation flag is set).
  Deadline deadline;

  /// dt_s and max_rows positive and finite, refine's options valid; otherwise names the first bad one in *error.
  bool IsValid(std::string* error) const;
};

/// The limit a profile spends most of its time at, for messages on a trajectory that is too long to sample:
/// e.g. "a_max 1e-12 m/s^2 binds 100 % of its 2e+06 s". Turns in place count for alpha_max while omega changes
/// and for omega_max at their cruise.
std::string dominant_limit(const ProfileResult& profile, const Limits& limits);

/// What came of a plan_trajectory call. The first three give a trajectory (`trajectory`, `report`), the others none
/// (or, kInternalCheckFailed, one that must not be used).
enum class PlanOutcome {
  kPlanned,                  ///< within the limits from start to end (goal); refined when asked, when it gains (ok)
  kPlannedApproximateRoute,  ///< no route reaches the goal: the trajectory follows the closest one (kNoSolution)
  kPlannedRefineFellBack,    ///< the refinement was not accepted: the trajectory is the planned one (kNotConverged)
  kNoSolution,               ///< no route, start or goal invalid, or end speeds out of reach (kNoSolution)
  kBadInput,                 ///< a bad request or options: the status names the item and the value (kBadInput)
  kRouteNotCertified,        ///< the converted route failed its clearance re-check (kNotConverged)
  kInternalCheckFailed,      ///< the planned trajectory fails the checker, a bug: `report` says where (kInternal)
};
/// "planned", "planned_approximate_route", "planned_refine_fell_back", "no_solution", "bad_input",
/// "route_not_certified", "internal_check_failed".
const char* plan_outcome_name(PlanOutcome outcome);

/// The last stage run: the one that decided the outcome when it is not kPlanned.
enum class PlanStage { kOptions, kRoute, kPath, kProfile, kSample, kCheck, kRefine };

/// A route search as run: the request, the options used (fillets from the transitions) and what it returned.
struct PlanRoute : RouteSearch {
  RouteResult result;
};

/// The refinement of the planned trajectory, as plan_trajectory ran and judged it.
struct PlanRefinement {
  /// refine_min_time's termination, except kRejected when its refined rows fail the checker.
  RefineTermination termination = RefineTermination::kBadInput;
  std::string reason;     ///< why the planned trajectory was kept, one line; empty when improved or no gain
  RefineOptions options;  ///< the options used
  RefineResult result;
  Trajectory warm_start;  ///< the planned trajectory (the refinement's warm start)
  /// No trajectory between the route's start and goal is faster than this (the route's length bound at v_max, a_max:
  /// path_length_bound.hpp); NaN without a route, or when the bound is not available.
  double duration_lower_bound_s = std::numeric_limits<double>::quiet_NaN();

  /// The refined trajectory replaced the planned one.
  bool refined() const { return termination == RefineTermination::kImproved; }
  /// Ipopt converged to the planned trajectory's own duration: it is kept, and that is a success.
  bool no_gain() const { return termination == RefineTermination::kNoGain; }
};

struct PlanResult {
  PlanOutcome outcome = PlanOutcome::kBadInput;
  Status status;                                           ///< ok for kPlanned; otherwise names the item and the value
  PlanStage stage = PlanStage::kOptions;                   ///< the last stage run
  TransitionMode transitions = TransitionMode::kClothoid;  ///< the mode used
  std::optional<PlanRoute> route;                          ///< the route search, when the request is one
  /// The path, its clothoid transitions, and the requested vs the realised end pose (the goal, for a route).
  BuildPathResult built;
  ProfileResult profile;  ///< of built.path
  Trajectory trajectory;  ///< the rows: the refined ones when refinement improved, else the profile's
  CheckReport report;     ///< check_trajectory(trajectory, limits) (row_base 0: rows are sample indices)
  std::optional<PlanRefinement> refinement;  ///< when asked for, and the route (if any) reached the goal
  bool hit_deadline = false;  ///< the route search or the refinement stopped on a deadline (theirs or the call's)

  /// `trajectory` holds the refined motion.
  bool refined() const { return refinement && refinement->refined(); }
  /// The outcome is one of the three with a trajectory within the limits.
  bool has_trajectory() const;
};

/// Stage 1 alone: the path of the request (built from its PathSpec, or the route searched and converted), with the
/// route's result; `profile`, `trajectory` and `report` stay empty. Outcome kPlanned (or kPlannedApproximateRoute):
/// the path is ready. For callers that profile the path their own way (a tracking reference under its own limits).
PlanResult plan_path(const PlanRequest& request, const PlanOptions& options = {});

/// Every stage (header): a trajectory within request.limits, or the outcome that says why there is none.
PlanResult plan_trajectory(const PlanRequest& request, const PlanOptions& options = {});

}  // namespace huygens
