// shortest_path_bound() and min_rest_to_rest_duration(): exact on cases with a closed form, and a lower bound of
// every route the OMPL search returns on the seeded random maps (tests/support/random_maps.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "huygens/planner/path_length_bound.hpp"
#include "huygens/planner/route_planner.hpp"
#include "support/random_maps.hpp"

namespace huygens {
namespace {

ObstacleMap open_field() {
  ObstacleMap m;
  m.x_min_m = -10.0;
  m.y_min_m = -10.0;
  m.x_max_m = 10.0;
  m.y_max_m = 10.0;
  return m;
}

TEST(ShortestPathBound, WithoutCirclesIsTheStraightLine) {
  const PathLengthBound b = shortest_path_bound(open_field(), 0.3, {-2.0, -1.0}, {3.0, 2.0});
  ASSERT_TRUE(b.reachable);
  EXPECT_NEAR(b.length_m, std::hypot(5.0, 3.0), 1e-12);
}

TEST(ShortestPathBound, AroundOneDiscIsTangentArcTangent) {
  // From (-d, 0) to (d, 0) past a disc of radius R = r + required at the origin: two tangents of length
  // sqrt(d^2 - R^2) and the arc between their tangent points, R (pi - 2 acos(R / d)).
  ObstacleMap m = open_field();
  m.circles.push_back({0.0, 0.0, 0.7});
  const double d = 3.0, R = 0.7 + 0.3;
  const PathLengthBound b = shortest_path_bound(m, 0.3, {-d, 0.0}, {d, 0.0});
  ASSERT_TRUE(b.reachable);
  EXPECT_NEAR(b.length_m, 2.0 * std::sqrt(d * d - R * R) + R * (M_PI - 2.0 * std::acos(R / d)), 1e-9);
}

TEST(ShortestPathBound, OverlappingDiscsAreWalkedAroundNotThrough) {
  // Two discs overlapping across the straight line: the bound goes around their union over the outer bitangent, so
  // it is longer than around either disc alone.
  ObstacleMap one = open_field(), two = open_field();
  one.circles.push_back({0.0, 0.5, 1.0});
  two.circles = {{0.0, 0.5, 1.0}, {0.0, -0.5, 1.0}};
  const PathLengthBound a = shortest_path_bound(one, 0.0, {-4.0, 0.0}, {4.0, 0.0});
  const PathLengthBound b = shortest_path_bound(two, 0.0, {-4.0, 0.0}, {4.0, 0.0});
  ASSERT_TRUE(a.reachable && b.reachable);
  EXPECT_GT(b.length_m, a.length_m + 0.1);
  // Over the upper disc's top (or, symmetrically, under the lower one's bottom): tangents from (-4, 0) and to
  // (4, 0), and the arc between their tangent points, pi + 2 atan(0.5 / 4) - 2 acos(1 / d) at d = |(4, 0.5)|.
  const double d = std::hypot(4.0, 0.5), tangent = std::sqrt(d * d - 1.0);
  const double arc = M_PI + 2.0 * std::atan2(0.5, 4.0) - 2.0 * std::acos(1.0 / d);
  EXPECT_NEAR(b.length_m, 2.0 * tangent + arc, 1e-9);
}

TEST(ShortestPathBound, StartInsideARequiredDistanceIsUnreachable) {
  ObstacleMap m = open_field();
  m.circles.push_back({0.0, 0.0, 0.5});
  EXPECT_FALSE(shortest_path_bound(m, 0.3, {0.7, 0.0}, {3.0, 0.0}).reachable);
  EXPECT_TRUE(shortest_path_bound(m, 0.1, {0.7, 0.0}, {3.0, 0.0}).reachable);
}

TEST(ShortestPathBound, NoSearchedRouteIsShorter) {
  const Limits limits{0.2, 0.2, M_PI / 4, M_PI / 4};
  int routed = 0, detoured = 0;
  for (int seed = 1; seed <= testing::random_case_count(8); ++seed) {
    const testing::RandomMapCase c = testing::random_map(static_cast<std::uint64_t>(seed));
    RoutePlannerOptions o;
    o.iterations = 1500;
    o.time_budget_s = 60.0;
    o.seed = static_cast<std::uint32_t>(seed);
    const RouteResult r = plan_route({c.map, c.start, c.goal, c.footprint_radius_m}, limits, o);
    if (!r.status.ok()) continue;
    ++routed;
    const double required = required_distance(c.map, c.footprint_radius_m);
    const PathLengthBound b =
        shortest_path_bound(c.map, required, {c.start.x_m, c.start.y_m}, {c.goal.x_m, c.goal.y_m});
    ASSERT_TRUE(b.reachable) << "seed " << seed;
    EXPECT_LE(b.length_m, r.path.length() + 1e-9) << "seed " << seed;
    const double straight = std::hypot(c.goal.x_m - c.start.x_m, c.goal.y_m - c.start.y_m);
    EXPECT_GE(b.length_m, straight - 1e-12) << "seed " << seed;
    if (b.length_m > straight + 1e-3) ++detoured;
  }
  EXPECT_GT(routed, 0);
  EXPECT_GT(detoured, 0);  // the circles are in the way on some maps: the bound is more than the straight line
}

TEST(MinRestToRestDuration, CoastsAtVmaxOrStaysTriangular) {
  const Limits limits{0.2, 0.2, M_PI / 4, M_PI / 4};  // v^2 / a = 0.2 m
  EXPECT_NEAR(min_rest_to_rest_duration(10.0, limits), 10.0 / 0.2 + 1.0, 1e-12);
  EXPECT_NEAR(min_rest_to_rest_duration(0.05, limits), 2.0 * std::sqrt(0.05 / 0.2), 1e-12);
  EXPECT_NEAR(min_rest_to_rest_duration(0.2 - 1e-12, limits), min_rest_to_rest_duration(0.2, limits), 1e-9);
}

}  // namespace
}  // namespace huygens
