// The OMPL route search (route_planner.hpp) on seeded random maps: every route it returns is collision-free by a
// dense, independent check (footprint included), within the limits after the exact profile (the project's checker,
// as `huygens check` runs it), and ends at the goal pose; blocked maps and bad endpoints give kNoSolution; the same
// seed gives the same route, many seeds in one process.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "huygens/model/trajectory_check.hpp"
#include "huygens/planner/path_length_bound.hpp"
#include "huygens/planner/plan_trajectory.hpp"
#include "huygens/planner/route_planner.hpp"
#include "support/random_maps.hpp"
#include "support/trajectory_properties.hpp"

namespace huygens {
namespace {

constexpr double kGoalPositionTolM = 1e-9;   ///< the path ends at the goal position within this [m]
constexpr double kGoalHeadingTolRad = 1e-9;  ///< ... and at its heading (modulo 2 pi) within this [rad]
constexpr double kDenseStepM = 1e-3;         ///< independent collision check: one point per millimetre of path
constexpr double kDistanceTolM = 1e-9;       ///< rounding allowed on the required distance [m]
constexpr int kRandomMaps = 60;

const Limits kLimits{0.2, 0.2, M_PI / 4, M_PI / 4};  // the planned-trajectories paper's robot

RoutePlannerOptions fast_options(std::uint32_t seed) {
  RoutePlannerOptions o;
  o.iterations = 1500;
  o.time_budget_s = 60.0;  // a cap only: these runs stop on the iteration count
  o.seed = seed;
  return o;
}

RouteResult plan(const testing::RandomMapCase& c, const RoutePlannerOptions& o) {
  return plan_route({c.map, c.start, c.goal, c.footprint_radius_m}, kLimits, o);
}

/// Smallest independent clearance over the path, one point per kDenseStepM (turns in place sit at points).
double dense_min_clearance(const ObstacleMap& map, const CompositePath& path) {
  const int n = std::max(1, static_cast<int>(std::ceil(path.length() / kDenseStepM)));
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) {
    const Pose2 p = path.eval(path.length() * i / n).pose;
    best = std::min(best, testing::independent_clearance(map, {p.x_m, p.y_m}));
  }
  return best;
}

TEST(RoutePlanner, RandomMapsGiveCollisionFreeTrajectoriesWithinLimitsToTheGoal) {
  const int cases = testing::random_case_count(kRandomMaps);
  int found = 0, fillets = 0, turns = 0;
  for (int seed = 1; seed <= cases; ++seed) {
    SCOPED_TRACE("map seed " + std::to_string(seed));
    const testing::RandomMapCase c = testing::random_map(static_cast<std::uint64_t>(seed));
    // The whole pipeline, as `huygens plan` runs it: the route, its exact profile, the rows.
    const PlanResult planned = plan_trajectory(
        {RouteSearch{{c.map, c.start, c.goal, c.footprint_radius_m}, fast_options(static_cast<std::uint32_t>(seed))},
         kLimits});
    ASSERT_TRUE(planned.route);
    const RouteResult& r = planned.route->result;
    if (!r.status.ok()) {  // a random map may enclose its start or goal: then it must say so, not fail otherwise
      EXPECT_EQ(r.status.code, StatusCode::kNoSolution) << r.status.message;
      EXPECT_EQ(planned.outcome, r.approximate ? PlanOutcome::kPlannedApproximateRoute : PlanOutcome::kNoSolution);
      continue;
    }
    ASSERT_EQ(planned.outcome, PlanOutcome::kPlanned) << planned.status.message;
    EXPECT_EQ(r.termination, RouteTermination::kExact);
    ++found;
    const double required = c.footprint_radius_m + c.map.clearance_m;
    EXPECT_EQ(r.required_distance_m, required);
    EXPECT_FALSE(r.approximate);
    // Exact start and goal poses.
    const Pose2& s = r.path.start_pose();
    EXPECT_EQ(s.x_m, c.start.x_m);
    EXPECT_EQ(s.y_m, c.start.y_m);
    EXPECT_EQ(s.theta_rad, c.start.theta_rad);
    const Pose2& e = r.path.end_pose();
    EXPECT_NEAR(e.x_m, c.goal.x_m, kGoalPositionTolM);
    EXPECT_NEAR(e.y_m, c.goal.y_m, kGoalPositionTolM);
    EXPECT_NEAR(std::remainder(e.theta_rad - c.goal.theta_rad, 2 * M_PI), 0.0, kGoalHeadingTolRad);
    // Dense independent collision check, footprint included.
    EXPECT_GE(dense_min_clearance(c.map, r.path), required - kDistanceTolM);
    EXPECT_TRUE(r.clearance.ok);
    // The exact profile, sampled as `huygens plan` writes it, passes the checker.
    const Trajectory& t = planned.trajectory;
    EXPECT_TRUE(testing::TrajectoryWithinLimits(t, kLimits));
    EXPECT_TRUE(testing::KinematicallyConsistent(t, kLimits));
    for (const TrajectorySample& row : t.samples) {
      ASSERT_GE(testing::independent_clearance(c.map, {row.x_m, row.y_m}), required - kDistanceTolM) << "t " << row.t_s;
    }
    const TrajectorySample& last = t.samples.back();
    EXPECT_NEAR(last.x_m, c.goal.x_m, kGoalPositionTolM);
    EXPECT_NEAR(last.y_m, c.goal.y_m, kGoalPositionTolM);
    EXPECT_EQ(last.v_mps, 0.0);
    for (const RouteCorner& corner : r.corners) (corner.fillet ? fillets : turns) += 1;
  }
  // The generator leaves most maps open; a search that finds few routes is broken.
  EXPECT_GE(found, cases * 8 / 10) << found << " routes on " << cases << " maps";
  EXPECT_GT(fillets, 0);
  RecordProperty("routes", found);
  RecordProperty("fillets", fillets);
  RecordProperty("turn_corners", turns);
}

TEST(RoutePlanner, BlockedMapsHaveNoRoute) {
  int approximate = 0;
  for (int k = 0; k < 20; ++k) {
    const int seed = k % 10 + 1;
    SCOPED_TRACE("map seed " + std::to_string(seed));
    const testing::RandomMapCase c = testing::blocked_map(static_cast<std::uint64_t>(seed));
    RoutePlannerOptions o = fast_options(static_cast<std::uint32_t>(seed));
    o.iterations = 300;
    if (k >= 10) o.name = "rrt_connect";  // which may return a branch of its goal tree
    const RouteResult r = plan(c, o);
    ASSERT_EQ(r.status.code, StatusCode::kNoSolution) << r.status.message;
    EXPECT_NE(r.status.message.find("no route"), std::string::npos) << r.status.message;
    EXPECT_EQ(r.stats.iterations, 300);
    EXPECT_EQ(r.termination, r.approximate ? RouteTermination::kApproximate : RouteTermination::kTimeout);
    if (r.approximate) {  // the approximate route ends short of the wall, and says how far from the goal
      ++approximate;
      ASSERT_FALSE(r.route.empty());
      EXPECT_EQ(r.route.front().x_m, c.start.x_m);  // it starts at the start, and ends closer to the goal
      EXPECT_EQ(r.route.front().y_m, c.start.y_m);
      EXPECT_LT(r.goal_distance_m, std::hypot(c.goal.x_m - c.start.x_m, c.goal.y_m - c.start.y_m));
      EXPECT_GT(r.goal_distance_m, 0.2);
      EXPECT_NE(r.status.message.find("m from it"), std::string::npos);
      EXPECT_GE(dense_min_clearance(c.map, r.path), r.required_distance_m - kDistanceTolM);
      EXPECT_LE(r.path.end_pose().x_m, 0.5 * c.map.x_max_m);
    }
  }
  RecordProperty("approximate_routes", approximate);
}

TEST(RoutePlanner, EndpointsOutsideOrInCollisionSayWhy) {
  testing::RandomMapCase c;
  c.map.x_max_m = 5;
  c.map.y_max_m = 5;
  c.map.circles.push_back({2.5, 2.5, 0.5});
  c.footprint_radius_m = 0.2;
  c.start = {1, 1, 0};
  c.goal = {6, 1, 0};
  RouteResult r = plan(c, fast_options(1));
  EXPECT_EQ(r.status.code, StatusCode::kNoSolution);
  EXPECT_NE(r.status.message.find("goal (6, 1) is outside map.bounds"), std::string::npos) << r.status.message;
  EXPECT_EQ(r.termination, RouteTermination::kInvalidGoal);
  c.goal = {2.5, 3.1, 0};  // 0.1 m from the circle, 0.2 needed
  r = plan(c, fast_options(1));
  EXPECT_EQ(r.status.code, StatusCode::kNoSolution);
  EXPECT_EQ(r.termination, RouteTermination::kInvalidGoal);
  EXPECT_NE(r.status.message.find("goal (2.5, 3.1) is in collision: 0.1 m from map.obstacles[0] (circle)"),
            std::string::npos)
      << r.status.message;
  c.goal = {4, 4, 0};
  c.start = {0.1, 1, 0};  // 0.1 m from the wall
  r = plan(c, fast_options(1));
  EXPECT_NE(r.status.message.find("start (0.1, 1) is in collision: 0.1 m from the walls"), std::string::npos)
      << r.status.message;
  EXPECT_EQ(r.termination, RouteTermination::kInvalidStart);
}

TEST(RoutePlanner, AGoalAtTheStartPoseIsRefusedAndAHeadingOnlyGoalIsATurnInPlace) {
  testing::RandomMapCase c;
  c.map.x_max_m = 5;
  c.map.y_max_m = 5;
  c.footprint_radius_m = 0.2;
  c.start = {1, 1, 0};
  c.goal = {1, 1, 2.0 * M_PI};  // the same pose: no motion, so no trajectory to write
  RouteResult r = plan(c, fast_options(1));
  EXPECT_EQ(r.status.code, StatusCode::kBadInput);
  EXPECT_EQ(r.status.message, "goal (x 1, y 1, theta 6.28319 rad) is the start pose: nothing to plan");
  c.goal = {1, 1, 1.0};
  r = plan(c, fast_options(1));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_EQ(r.path.pieces().size(), 1u);
  EXPECT_EQ(r.path.pieces()[0].kind, PieceKind::kTurn);
  EXPECT_NEAR(r.path.end_pose().theta_rad, 1.0, 1e-15);
}

TEST(RoutePlanner, SameSeedSameRouteManySeedsInOneProcess) {
  const testing::RandomMapCase c = testing::random_map(7);
  for (const char* name : {"rrt_star", "rrt_connect"}) {
    RoutePlannerOptions o = fast_options(11);
    o.name = name;
    const RouteResult a = plan(c, o);
    o.seed = 12;
    const RouteResult other = plan(c, o);
    o.seed = 11;
    const RouteResult b = plan(c, o);
    ASSERT_TRUE(a.status.ok()) << a.status.message;
    ASSERT_TRUE(other.status.ok()) << other.status.message;
    ASSERT_EQ(a.raw_route.size(), b.raw_route.size()) << name;
    for (std::size_t i = 0; i < a.raw_route.size(); ++i) {
      EXPECT_EQ(a.raw_route[i].x_m, b.raw_route[i].x_m);
      EXPECT_EQ(a.raw_route[i].y_m, b.raw_route[i].y_m);
    }
    EXPECT_EQ(a.stats.iterations, b.stats.iterations);
    EXPECT_EQ(a.stats.tree_vertices, b.stats.tree_vertices);
    EXPECT_EQ(a.path.length(), b.path.length());
    // Another seed draws other samples: its tree differs.
    EXPECT_NE(a.stats.raw_length_m, other.stats.raw_length_m) << name;
  }
}

TEST(RoutePlanner, RrtStarShortensTheRouteWithMoreIterations) {
  const testing::RandomMapCase c = testing::random_map(3);
  RoutePlannerOptions o = fast_options(5);
  o.iterations = 200;
  const RouteResult few = plan(c, o);
  o.iterations = 4000;
  const RouteResult many = plan(c, o);
  ASSERT_TRUE(few.status.ok()) << few.status.message;
  ASSERT_TRUE(many.status.ok()) << many.status.message;
  EXPECT_LE(many.stats.raw_length_m, few.stats.raw_length_m);
  EXPECT_LE(many.stats.simplified_length_m, many.stats.raw_length_m + 1e-12);  // the shortcut never lengthens
  EXPECT_LE(many.stats.route_length_m, many.stats.simplified_length_m);        // nor does step 2b
}

/// Smallest distance from the polyline's segments to the map's circles, minus their radii, exact.
double circle_clearance(const ObstacleMap& map, const std::vector<Point2>& polyline) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < polyline.size(); ++k) {
    for (const CircleObstacle& c : map.circles) {
      best = std::min(best, testing::distance_to_segment({c.x_m, c.y_m}, polyline[k - 1], polyline[k]) - c.radius_m);
    }
  }
  return best;
}

/// Smallest independent clearance (every obstacle and wall) over the polyline, one point per kDenseStepM.
double dense_polyline_clearance(const ObstacleMap& map, const std::vector<Point2>& polyline) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < polyline.size(); ++k) {
    const Point2 &a = polyline[k - 1], &b = polyline[k];
    const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) / kDenseStepM)));
    for (int i = 0; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      best = std::min(best,
                      testing::independent_clearance(map, {a.x_m + t * (b.x_m - a.x_m), a.y_m + t * (b.y_m - a.y_m)}));
    }
  }
  return best;
}

/// The threshold the search keeps: required + planning margin, as far as the start and the goal allow it.
double search_threshold(const ObstacleMap& map, const Pose2& start, const Pose2& goal, double footprint,
                        const RoutePlannerOptions& o) {
  const double required = footprint + map.clearance_m;
  const double slack = std::min(testing::independent_clearance(map, {start.x_m, start.y_m}),
                                testing::independent_clearance(map, {goal.x_m, goal.y_m})) -
                       required;
  return required + std::clamp(slack, 0.0, o.planning_margin_m);
}

/// Step 2b's route, where taken: from the exact start to the exact goal, shorter than the search's, no shorter than
/// the shortest path among the circles inflated to the threshold and at most the 45-degree circumscription's
/// 5.5 % longer, keeping the threshold from the circles (exactly) and from everything (densely sampled).
void expect_tangent_route(const RouteResult& r, const ObstacleMap& map, const Pose2& start, const Pose2& goal,
                          double threshold) {
  ASSERT_TRUE(r.stats.tangent_route);
  EXPECT_LT(r.stats.route_length_m, r.stats.simplified_length_m);
  const CirclePath shortest = shortest_path_among_circles(map, threshold, {start.x_m, start.y_m}, {goal.x_m, goal.y_m});
  ASSERT_TRUE(shortest.bound.reachable);
  EXPECT_GE(r.stats.route_length_m, shortest.bound.length_m - 1e-9);
  EXPECT_LE(r.stats.route_length_m, shortest.bound.length_m * 2.0 * std::tan(M_PI / 8.0) / (M_PI / 4.0) + 1e-9);
  EXPECT_GE(circle_clearance(map, r.route), threshold - kDistanceTolM);
  EXPECT_GE(dense_polyline_clearance(map, r.route), threshold - kDistanceTolM);
  EXPECT_TRUE(r.clearance.ok);
  EXPECT_EQ(r.route.front().x_m, start.x_m);
  EXPECT_EQ(r.route.front().y_m, start.y_m);
  EXPECT_EQ(r.route.back().x_m, goal.x_m);
  EXPECT_EQ(r.route.back().y_m, goal.y_m);
}

TEST(RoutePlanner, TheTangentRouteIsShorterAndKeepsTheSearchsDistance) {
  // Step 2b on the seeded maps (circles and a few boxes); off, the route is the simplified search route.
  int taken = 0;
  for (int seed = 1; seed <= testing::random_case_count(12); ++seed) {
    SCOPED_TRACE("map seed " + std::to_string(seed));
    const testing::RandomMapCase c = testing::random_map(static_cast<std::uint64_t>(seed));
    RoutePlannerOptions o = fast_options(static_cast<std::uint32_t>(seed));
    o.tangent_route = false;
    const RouteResult off = plan(c, o);
    o.tangent_route = true;
    const RouteResult on = plan(c, o);
    if (!off.status.ok()) continue;
    ASSERT_TRUE(on.status.ok()) << on.status.message;
    EXPECT_FALSE(off.stats.tangent_route);
    EXPECT_EQ(off.stats.route_length_m, off.stats.simplified_length_m);
    EXPECT_EQ(on.stats.simplified_length_m, off.stats.simplified_length_m);  // the same search
    if (!on.stats.tangent_route) {
      EXPECT_EQ(on.route.size(), off.route.size());
      continue;
    }
    ++taken;
    expect_tangent_route(on, c.map, c.start, c.goal, search_threshold(c.map, c.start, c.goal, c.footprint_radius_m, o));
  }
  EXPECT_GT(taken, 0);
}

TEST(RoutePlanner, TheTangentRouteSurvivesAGrazingCircleAndAStartNearACircle) {
  // A small circle that the tangent onto the big one grazes (the path bends by 4.5e-4 rad there: that arc is a
  // corner of its own, not left out), and a circle 2 mm beyond the required distance from the start (less than
  // the planning margin: the start lies on its circle inflated to the threshold).
  ObstacleMap map;
  map.x_max_m = 10.0;
  map.y_max_m = 4.0;
  map.clearance_m = 0.05;
  map.circles = {{5.0, 2.0, 0.5}, {2.768246600, 1.899645829, 0.2}};
  const Pose2 start{0.5, 2.0, 0.0}, goal{9.5, 2.0, 0.0};
  RoutePlannerOptions o = fast_options(1);
  o.iterations = 3000;
  for (const bool near_start : {false, true}) {
    SCOPED_TRACE(near_start ? "circle near the start" : "grazing circle");
    ObstacleMap m = map;
    if (near_start) m.circles.push_back({0.5, 2.0 + 0.2 + 0.302, 0.2});
    const RouteResult r = plan_route({m, start, goal, 0.25}, kLimits, o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    const double threshold = search_threshold(m, start, goal, 0.25, o);
    if (near_start) {
      EXPECT_NEAR(threshold, 0.302, 1e-9);
    }
    expect_tangent_route(r, m, start, goal, threshold);
  }
}

TEST(RoutePlanner, TheTangentRouteIsNotTakenThroughAPolygon) {
  // A circle just above the start-goal line and a box under it: the shortest path among the circles passes below,
  // through the box, so the route stays the search's, above the circle.
  ObstacleMap map;
  map.x_max_m = map.y_max_m = 10.0;
  map.circles.push_back({5.0, 5.3, 1.0});
  map.polygons.push_back({{{4.0, 0.5}, {6.0, 0.5}, {6.0, 4.2}, {4.0, 4.2}}});
  map.source_index = {0, 1};
  const RouteRequest request{map, {1.0, 5.0, 0.0}, {9.0, 5.0, 0.0}, 0.25};
  const CirclePath below = shortest_path_among_circles(map, 0.25, {1.0, 5.0}, {9.0, 5.0});
  ASSERT_TRUE(below.bound.reachable);
  ASSERT_GE(below.nodes.size(), 3u);
  EXPECT_LT(below.nodes[1].point.y_m, 5.0);  // the circles alone: below
  const RouteResult r = plan_route(request, kLimits, fast_options(1));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_FALSE(r.stats.tangent_route);
  for (const Point2& p : r.route) EXPECT_GE(p.y_m, 5.0 - 1e-9);
}

TEST(RoutePlanner, TheTimeBudgetStopsTheSearchAndSaysSo) {
  const testing::RandomMapCase c = testing::random_map(4);
  RoutePlannerOptions o = fast_options(1);
  o.iterations = 100000000;
  o.time_budget_s = 0.02;
  const RouteResult r = plan(c, o);
  EXPECT_TRUE(r.stats.time_budget_hit);
  EXPECT_LT(r.stats.iterations, o.iterations);
  EXPECT_GT(r.stats.iterations, 0);
  o.time_budget_s = 60.0;
  o.iterations = 50;
  EXPECT_FALSE(plan(c, o).stats.time_budget_hit);
}

TEST(RoutePlanner, TheCallersDeadlineStopsTheSearchAndSaysSo) {
  const testing::RandomMapCase c = testing::random_map(4);
  const RoutePlannerOptions o = fast_options(1);  // 1500 iterations, a 60 s budget: the deadline is the earlier
  const RouteRequest request{c.map, c.start, c.goal, c.footprint_radius_m};
  ASSERT_EQ(plan_route(request, kLimits, o).termination, RouteTermination::kExact);  // the map has a route
  std::atomic<bool> cancel{true};
  for (const Deadline& deadline : {Deadline::after(0.0), Deadline::after(60.0, &cancel)}) {
    SCOPED_TRACE(deadline.has_budget() ? "expired" : "cancelled");
    const RouteResult r = plan_route(request, kLimits, o, deadline);
    EXPECT_TRUE(r.stats.time_budget_hit);
    EXPECT_EQ(r.stats.iterations, 0);
    EXPECT_EQ(r.termination, RouteTermination::kTimeout);
    EXPECT_EQ(r.status.code, StatusCode::kNoSolution);
    EXPECT_NE(r.status.message.find("within 0 iterations (deadline hit)"), std::string::npos) << r.status.message;
  }
}

TEST(RoutePlanner, StopModeTurnsInPlaceAtEveryCorner) {
  const testing::RandomMapCase c = testing::random_map(2);
  RoutePlannerOptions o = fast_options(3);
  o.fillets = false;
  const RouteResult r = plan(c, o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  for (const RouteCorner& corner : r.corners) EXPECT_FALSE(corner.fillet);
  for (const PathPiece& p : r.path.pieces()) {
    if (p.kind == PieceKind::kCurve) {
      EXPECT_EQ(p.kappa0_per_m, 0.0);
    }
  }
  EXPECT_NEAR(r.path.length(), r.stats.route_length_m, 1e-9);
}

TEST(RoutePlanner, RejectsBadOptions) {
  const testing::RandomMapCase c = testing::random_map(1);
  RoutePlannerOptions o;
  o.name = "prm";
  EXPECT_EQ(plan(c, o).status.code, StatusCode::kBadInput);
  o = {};
  o.iterations = 0;
  EXPECT_EQ(plan(c, o).status.code, StatusCode::kBadInput);
  o = {};
  o.goal_bias = 1.0;
  EXPECT_EQ(plan(c, o).status.code, StatusCode::kBadInput);
  testing::RandomMapCase bad = c;
  bad.map.circles.push_back({1, 1, -1});
  const RouteResult r = plan(bad, {});
  EXPECT_EQ(r.status.code, StatusCode::kBadInput);
  EXPECT_EQ(r.termination, RouteTermination::kBadInput);
  EXPECT_NE(r.status.message.find("radius -1 m must be positive"), std::string::npos) << r.status.message;
}

}  // namespace
}  // namespace huygens
