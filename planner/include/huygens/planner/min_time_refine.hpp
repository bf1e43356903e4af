#pragma once
// Minimum-time refinement of a trajectory by direct transcription with free final time, solved by Ipopt through
// solvers/nlp.hpp (no Ipopt header here or in planner/).
//
// Transcription (N intervals of equal duration h = T / N, T free):
//   variables  T; at nodes k = 0..N the state (x, y, theta, v, omega); on intervals k = 0..N-1 the inputs (a, alpha),
//              constant on the interval, so v and omega are linear in time there;
//   bounds     0 <= v <= v_max, |omega| <= omega_max at the nodes, |a| <= a_max, |alpha| <= alpha_max on the
//              intervals: hard variable bounds (Ipopt's bound_relax_factor 0), and because v, omega are linear on
//              each interval and a, alpha constant, the four limits then hold at every instant, not only at nodes;
//              start and goal poses fixed, at rest (v = omega = 0); the walls of the map as obstacles (below);
//   dynamics   v_{k+1} = v_k + a_k h, omega_{k+1} = omega_k + alpha_k h, theta_{k+1} = theta_k + omega_k h + alpha_k
//   h^2/2
//              (exact), (x, y)_{k+1} = (x, y)_k + int_0^h v e^{i theta} (unicycle_interval.hpp: composite
//              Gauss-Legendre, panels chosen so that the proven error bound is <= kPoseQuadratureTol);
//   clearance  for each interval k and each obstacle (or wall) within `obstacle_reach_m` of the reference
//              trajectory there, the interval is cut into m_k sub-intervals of equal duration tau = h / m (m_k =
//              `clearance_subpoints` where the warm start comes within 2 v_max h of an obstacle, else 1); at each of
//              its m + 1 sub-points P_j (positions from the same quadrature as the dynamics, with exact
//              derivatives; the interval's nodes for j = 0 and j = m):
//                d(P_j) - M_j >= required + kClearanceSlack,
//              M_j what d can lose over the half sub-intervals next to P_j, so the whole continuous interval keeps
//              d >= required. Convex obstacles (circles, convex polygons, walls: d convex, above its tangent
//              plane): M_j = sqrt(z^2 + eps^2) + A tau^2 / 8, z = (tau / 2) v_j grad d(P_j) . e^{i theta_j},
//              A = sqrt(a_max^2 + (v_max omega_max)^2); about eps + A tau^2 / 8 when passing an obstacle
//              tangentially. Other polygons (d 1-Lipschitz): M_j = (tau / 2) ((1 - c_{j-1}) v_k + c_j v_{k+1}),
//              c_i = (i + 1/2) / m, at least half the arc length of either sub-interval next to P_j
//              (min_time_nlp.cpp, row_terms, states both arguments);
//   objective  minimise T.
// First derivatives are exact and sparse (hand-derived, checked against finite differences in tests), and so is the
// Hessian of the Lagrangian (RefineOptions::exact_hessian; otherwise Ipopt's L-BFGS).
//
// The solution is then rebuilt as a continuous motion: node speeds are kept, (a, alpha) recomputed from them, and a
// time scale c = sqrt(max(1, |a|/a_max, |alpha|/alpha_max)) >= 1 applied (t -> c t, v -> v / c, a -> a / c^2: same
// geometry) so that the equality residuals Ipopt leaves (<= constr_viol_tol) cannot push a or alpha over a limit;
// the pose is re-integrated from the start, the end-pose error reported and bounded, and the clearance of the whole
// curve certified by check_curve_clearance (Lipschitz constant v_max). The refinement is accepted only when Ipopt
// converged, the rebuilt motion is clear, reaches the goal and is not slower than the warm start
// (RefineResult::termination says whether it is faster, and if not accepted, why).
//
// Budget: RefineOptions::time_budget_s and the caller's Deadline, the earlier of the two, in wall time: each Ipopt
// solve gets the deadline (solvers/nlp.hpp: an intermediate callback stops it, max_cpu_time is a backstop).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "huygens/model/deadline.hpp"
#include "huygens/model/limits.hpp"
#include "huygens/model/status.hpp"
#include "huygens/model/trajectory.hpp"
#include "huygens/model/unicycle_interval.hpp"
#include "huygens/planner/obstacle_map.hpp"
#include "huygens/solvers/nlp.hpp"

namespace huygens {

/// Proven bound on the pose quadrature error of one interval [m] (unicycle_interval.hpp).
inline constexpr double kPoseQuadratureTol = 1e-12;
/// Clearance kept beyond the required distance at the constrained nodes [m], so the certified check has room.
inline constexpr double kClearanceSlack = 1e-6;
/// A refined duration within this fraction of the warm start's gains nothing (the warm start is kept, status ok);
/// one longer by more is "slower" (kNotConverged). Ipopt's interior point keeps an active bound (a = a_max on a
/// bang-bang arc) O(mu) inside it, which lengthens T: measured 2e-8 (N = 10) to 1e-7 (N = 50) relative on a
/// time-optimal straight line whose switch falls on a node; this is 10x the latter.
inline constexpr double kNoGainRel = 1e-6;
/// Largest distance of the refined end pose from the goal that is accepted [m] (and [rad] for the heading):
/// the sum of the equality residuals Ipopt leaves, N * constr_viol_tol, with a wide margin.
inline constexpr double kGoalTolerance = 1e-6;

struct RefineOptions {
  int intervals = 100;                  ///< N, >= 2
  bool exact_hessian = true;            ///< exact Hessian of the Lagrangian; false: Ipopt's limited-memory BFGS
  int max_iterations = 1000;            ///< per Ipopt solve, >= 1
  double time_budget_s = 10.0;          ///< wall-clock budget over all solves [s], > 0
  double tolerance = 1e-8;              ///< Ipopt tol, > 0
  double constraint_tolerance = 1e-10;  ///< Ipopt constr_viol_tol [m, rad, m/s], > 0
  /// An obstacle is constrained on an interval when it is nearer than required + this to the reference trajectory
  /// (the warm start, then each solution) at one of the interval's nodes [m], > 0. A solution that comes near an
  /// obstacle it had no rows for is solved again with them (max_rounds). Measured on the 60 seeded random maps
  /// (N = 60): 0.5 m gives the same 54 of 54 accepted refinements and the same mean gain as 1 m, in 24 % less time,
  /// with half the rows (docs/trajectory_optimisation.md).
  double obstacle_reach_m = 0.5;
  /// m: clearance sub-intervals per interval (>= 1) on the intervals where the warm start comes within 2 v_max h of
  /// an obstacle, one elsewhere; the margins shrink with tau = h / m (above). With a map and m > 1, a solve that
  /// does not give an accepted result within half the time budget is followed by one with m = 1 from the warm
  /// start, with the other half (RefineResult::clearance_subpoints, fallback_reason).
  int clearance_subpoints = 4;
  /// Solves at most this many times, adding the obstacles a solution came near (>= 1).
  int max_rounds = 3;
  double sample_dt_s = 0.01;  ///< row spacing of the sampled trajectory [s], > 0 (rows also at every node)
  int print_level = 0;        ///< Ipopt print_level
  /// Ipopt's first barrier parameter, > 0. The warm start is near an optimum, so the barrier starts at 1e-2
  /// instead of Ipopt's 0.1: measured on the 60 seeded random maps, the same results in half the time, and 16-31
  /// instead of 21-83 iterations at N = 100 on the shipped maps (docs/trajectory_optimisation.md).
  double mu_init = 1e-2;

  bool IsValid(std::string* error) const;
};

/// The map to keep clear of, and the robot's footprint (required distance = footprint + map.clearance).
struct RefineClearance {
  ObstacleMap map;
  double footprint_radius_m = 0.0;
};

/// The refined motion, continuous: node k at time k h, inputs constant per interval.
struct RefinedMotion {
  double h_s = 0.0;                                                  ///< interval duration
  std::vector<double> x_m, y_m, theta_rad, v_mps, omega_radps, s_m;  ///< at nodes 0..N
  std::vector<double> a_mps2, alpha_radps2;                          ///< on intervals 0..N-1
  int panels = 1;                                                    ///< Gauss-Legendre panels per interval

  double duration() const { return h_s * static_cast<double>(a_mps2.size()); }
  /// Exact state at time t (clamped to [0, duration]).
  TrajectorySample at(double t) const;
  /// Rows every dt and at every node.
  Trajectory sample(double dt_s) const;
};

/// How a refinement ended. Only kImproved replaces the warm start; every other one keeps it.
enum class RefineTermination {
  kImproved,  ///< accepted and faster than the warm start by more than kNoGainRel: `trajectory` replaces it
  kNoGain,    ///< accepted, as fast as the warm start: its optimum (e.g. a straight line, already time-optimal)
  kRejected,  ///< Ipopt converged, but the rebuilt motion misses the goal, is slower than the warm start or comes too
              ///< near an obstacle (plan_trajectory: or fails the trajectory checker)
  kFailed,    ///< Ipopt stopped without converging: iteration limit, local infeasibility, numerical failure
  kDeadline,  ///< the budget (time_budget_s or the caller's deadline) expired during the solve that gave the result
  kBadInput,  ///< bad options, limits, map or warm start
};
/// "improved", "no_gain", "rejected", "failed", "deadline", "bad_input".
const char* refine_termination_name(RefineTermination termination);

struct RefineResult {
  Status status;  ///< ok: refined and accepted; otherwise why not (kNotConverged for solver failure,
                  ///< budget, a slower or an infeasible result; kBadInput for bad options or inputs)
  RefineTermination termination = RefineTermination::kBadInput;
  /// A solve stopped on the budget (its share of it, or the caller's deadline), or a further round was not started
  /// for want of time; the result may still be accepted (the m = 1 fallback after a cut m > 1 solve).
  bool hit_deadline = false;
  /// kImproved: ok and faster than the warm start by more than kNoGainRel, `trajectory` replaces it. kNoGain: ok and
  /// not faster: the optimum is the warm start's duration; keep the warm start.
  bool gained() const { return termination == RefineTermination::kImproved; }
  /// The m > 1 solve was not kept and the m = 1 solve gave this result (fallback_reason says why).
  bool fell_back() const { return !fallback_reason.empty(); }
  RefinedMotion motion;   ///< the rebuilt solution (when Ipopt returned one, accepted or not)
  Trajectory trajectory;  ///< motion.sample(sample_dt); empty unless gained
  double warm_start_duration_s = 0.0;
  double duration_s = 0.0;  ///< of the refined motion (when one was rebuilt)
  double time_scale = 1.0;  ///< the c of the rebuild (>= 1)
  double end_position_error_m = 0.0, end_heading_error_rad = 0.0;
  int iterations = 0;           ///< Ipopt iterations over all rounds
  int rounds = 0;               ///< over all solves
  int clearance_subpoints = 1;  ///< the m of the solve that gave this result
  std::string fallback_reason;  ///< why the m > 1 solve was not kept (then m = 1 gave this result); empty if it was
  double solve_seconds = 0.0;   ///< wall-clock time in Ipopt (all solves)
  std::string solver_status;    ///< Ipopt's last return status
  int variables = 0, constraints = 0, clearance_constraints = 0;  ///< of the last round's NLP
  std::optional<ClearanceCheck> clearance;  ///< the certified check of the rebuilt motion (with a map)
};

/// Refines `warm_start` (a trajectory from rest to rest within `limits`, e.g. the composite-path trajectory) into
/// a minimum-time one between the same end poses, within the earlier of `deadline` and options.time_budget_s from
/// now. Deterministic: same inputs, same result, bit for bit (unless the budget cuts a solve).
RefineResult refine_min_time(const Trajectory& warm_start, const Limits& limits, const RefineOptions& options,
                             const std::optional<RefineClearance>& clearance = std::nullopt,
                             const Deadline& deadline = {});

/// The NLP of refine_min_time's first round (its start() is the warm start), for derivative checks and benchmarks;
/// null with *status set on bad input.
std::unique_ptr<solvers::NlpProblem> min_time_problem(const Trajectory& warm_start, const Limits& limits,
                                                      const RefineOptions& options,
                                                      const std::optional<RefineClearance>& clearance, Status* status);

}  // namespace huygens
