#pragma once
// Route search around obstacles (OMPL): from a start pose and a goal pose on an ObstacleMap to a CompositePath of
// the toolkit's segment types that a differential drive can follow forward, ending exactly at the goal pose.
//
// Method (docs/route_planning.md says why):
//  1. Geometric search in R^2 for the robot's centre (OMPL RealVectorStateSpace(2), bounds = map.bounds), valid where
//     the centre keeps required_distance() + planning_margin_m from every obstacle and wall; a straight motion is
//     checked exactly (segment-to-circle and segment-to-polygon distances, no sampling). Planner: OMPL's RRT*
//     (Karaman & Frazzoli 2011, asymptotically optimal in path length), or RRT-Connect (fast, not optimal).
//  2. Simplification: a deterministic greedy shortcut of the polyline (from each vertex, jump to the farthest later
//     vertex it sees), then the straight runs are the route.
//  3. Conversion: a differential drive turns in place, so every polyline is drivable forward. Each corner becomes a
//     symmetric clothoid-arc-clothoid fillet sized by path_builder's transition rule (|sigma| = alpha_max / v*^2,
//     v* = min(v_max, omega_max / |kappa|)) where it fits the straight runs and keeps the clearance, tighter fillets
//     where the first does not, and a stop with a turn in place where none does. The start and the goal headings are
//     met by turns in place (the robot is at rest there).
//  4. The whole composite path is re-checked with check_curve_clearance (footprint included, continuous in s).
// Reproducible: the OMPL sampler is the toolkit's own, seeded with `seed` (OMPL's global RNG is never seeded, so many
// seeds work in one process); the planner stops after `iterations`; `time_budget_s` (and the caller's Deadline, the
// earlier of the two) is a safety cap in wall time only, and the result says whether it was hit (then the output may
// depend on the machine's speed). How the search ended is RouteResult::termination, after OMPL's PlannerStatus.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "huygens/model/deadline.hpp"
#include "huygens/model/limits.hpp"
#include "huygens/model/pose.hpp"
#include "huygens/model/status.hpp"
#include "huygens/planner/composite_path.hpp"
#include "huygens/planner/obstacle_map.hpp"

namespace huygens {

/// The planners `planner.name` accepts.
inline constexpr const char* kRoutePlannerNames[] = {"rrt_star", "rrt_connect"};

/// The scenario's `planner:` block plus what the conversion needs (docs/scenario.md).
struct RoutePlannerOptions {
  std::string name = "rrt_star";  ///< rrt_star (asymptotically optimal) | rrt_connect
  int iterations = 3000;          ///< planner iterations (evaluations of its termination condition; RRT*: samples); > 0
  double time_budget_s = 5.0;     ///< safety cap on the search's wall time [s]; > 0
  std::uint32_t seed = 1;         ///< seed of the sampler
  double goal_bias = 0.05;        ///< probability that a sample is the goal; in [0, 1)
  /// Extra distance the search keeps beyond the required one [m], >= 0: a route that grazes an obstacle at exactly
  /// the required distance cannot be certified by a Lipschitz check, this margin makes it certifiable.
  double planning_margin_m = 0.005;
  bool fillets = true;  ///< false: every corner is a stop with a turn in place (`transitions: stop`)
  /// Step 2b: where the exact shortest path among the map's circles (path_length_bound.hpp), as a polyline outside
  /// them, keeps the search's distance from every obstacle and wall and is shorter than the simplified route, it is
  /// the route (`planner.tangent_route`).
  bool tangent_route = true;

  bool IsValid(std::string* error) const;
};

/// What the search is asked: the map, the two poses and the robot's footprint.
struct RouteRequest {
  ObstacleMap map;
  Pose2 start;
  Pose2 goal;
  double footprint_radius_m = 0.0;  ///< radius of the disc that holds the robot, about its centre [m], >= 0
};

/// How one corner of the route was converted.
struct RouteCorner {
  Point2 vertex;                   ///< the polyline's vertex
  double deflection_rad = 0.0;     ///< heading change at the vertex, in (-pi, pi]
  bool fillet = false;             ///< true: clothoid-arc-clothoid; false: stop and turn in place
  double kappa_per_m = 0.0;        ///< fillet: the arc's |curvature| (peak curvature when there is no arc)
  double clothoid_length_m = 0.0;  ///< fillet: length of each of its two clothoids
  double arc_length_m = 0.0;       ///< fillet: length of its arc (0: two clothoids only)
  double tangent_length_m = 0.0;   ///< fillet: distance from the vertex to where it leaves each straight run
  bool rule_sized = false;         ///< fillet: sized exactly by the transition rule at the first curvature tried
};

struct RouteStats {
  int iterations = 0;                 ///< planner iterations run
  bool time_budget_hit = false;       ///< the search stopped on its deadline (time_budget_s or the caller's), not on
                                      ///< iterations
  int first_solution_iteration = -1;  ///< iteration at which a first exact solution was known (-1: none)
  double first_solution_s = -1.0;     ///< wall time to it [s] (not written to output files: not reproducible)
  double search_s = 0.0;              ///< wall time of the whole search [s] (idem)
  int tree_vertices = 0;              ///< states in the planner's data
  double raw_length_m = 0.0;          ///< length of OMPL's polyline
  double simplified_length_m = 0.0;   ///< length of the simplified polyline
  bool tangent_route = false;         ///< the route is the shortest path among the circles (step 2b), not the search's
  double route_length_m = 0.0;        ///< length of the route
};

/// How a route search ended (after OMPL's PlannerStatus). Whether it stopped on its deadline is
/// RouteStats::time_budget_hit, whatever the termination.
enum class RouteTermination {
  kExact,         ///< a route to the goal (status ok)
  kApproximate,   ///< no route to the goal: `path` ends goal_distance_m short of it (kNoSolution; APPROXIMATE_SOLUTION)
  kTimeout,       ///< no route at all when the search stopped, on its iterations or its deadline (kNoSolution; TIMEOUT)
  kInvalidStart,  ///< the start is outside map.bounds or too near an obstacle (kNoSolution; INVALID_START)
  kInvalidGoal,   ///< the goal likewise (kNoSolution; INVALID_GOAL)
  kNotCertified,  ///< the converted path failed its clearance re-check (kNotConverged)
  kBadInput,      ///< invalid map, limits, options or poses (kBadInput)
};
/// "exact", "approximate", "timeout", "invalid_start", "invalid_goal", "not_certified", "bad_input".
const char* route_termination_name(RouteTermination termination);

struct RouteResult {
  /// kOk: exact route; kNoSolution: start or goal invalid, or no exact route within the budget (then `approximate`
  /// may hold a route towards the goal); kBadInput: invalid map, limits, options or poses (non-finite).
  Status status;
  RouteTermination termination = RouteTermination::kBadInput;
  bool approximate = false;       ///< `path` is a route that ends `goal_distance_m` short of the goal
  double goal_distance_m = 0.0;   ///< distance from the route's end to the goal position [m]
  std::vector<Point2> raw_route;  ///< OMPL's solution path (before simplification)
  std::vector<Point2> route;      ///< the simplified polyline, start to end
  std::vector<RouteCorner> corners;
  CompositePath path;        ///< start pose to goal pose (to the route's end when approximate)
  ClearanceCheck clearance;  ///< check_curve_clearance of `path` against required_distance()
  double required_distance_m = 0.0;
  /// No collision-free path from start to goal is shorter than this (path_length_bound.hpp: the map's circles
  /// only); NaN when the inflated circles hold the start or the goal, or separate them, or when the map has more
  /// than kMaxBoundCircles circles.
  double length_lower_bound_m = std::numeric_limits<double>::quiet_NaN();
  RouteStats stats;
};

/// Plans the route and converts it; `limits` size the fillets (path_builder's rule). The search stops at the earlier
/// of `deadline` and options.time_budget_s from its start.
RouteResult plan_route(const RouteRequest& request, const Limits& limits, const RoutePlannerOptions& options,
                       const Deadline& deadline = {});

}  // namespace huygens
