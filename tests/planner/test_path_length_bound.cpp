// shortest_path_bound() and min_rest_to_rest_duration(): exact on cases with a closed form, and a lower bound of
// every route the OMPL search returns on the seeded random maps (tests/support/random_maps.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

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

TEST(ShortestPathBound, AStartOnTheBoundaryLeavesAlongTheCircle) {
  // Start and goal on the inflated circle itself, at opposite ends of a diameter: the shortest path is the half
  // circle, pi R (no tangent to leave along but the circle's own).
  ObstacleMap m = open_field();
  m.circles.push_back({1.0, 0.0, 0.5});
  const PathLengthBound b = shortest_path_bound(m, 0.5, {0.0, 0.0}, {2.0, 0.0});
  ASSERT_TRUE(b.reachable);
  EXPECT_NEAR(b.length_m, M_PI, 1e-9);
  // And with a second circle far away, which must not route the path around itself.
  m.circles.push_back({1.0, -6.0, 0.5});
  EXPECT_NEAR(shortest_path_bound(m, 0.5, {0.0, 0.0}, {2.0, 0.0}).length_m, M_PI, 1e-9);
}

TEST(ShortestPathBound, TouchingDiscsLeaveNoGapAndADiscInsideAnotherChangesNothing) {
  // Touching at the origin, across the straight line: the contact point keeps the required distance (>=) from both,
  // so the straight line through it is a path. Overlapping by 1 mm closes it: around the pair.
  ObstacleMap m = open_field();
  m.circles = {{0.0, 1.0, 1.0}, {0.0, -1.0, 1.0}};
  const PathLengthBound touching = shortest_path_bound(m, 0.0, {-3.0, 0.0}, {3.0, 0.0});
  ASSERT_TRUE(touching.reachable);
  EXPECT_NEAR(touching.length_m, 6.0, 1e-9);
  m.circles = {{0.0, 1.0, 1.001}, {0.0, -1.0, 1.001}};
  EXPECT_GT(shortest_path_bound(m, 0.0, {-3.0, 0.0}, {3.0, 0.0}).length_m, 6.0 + 0.5);
  ObstacleMap nested = open_field();
  nested.circles = {{0.0, 0.0, 1.0}, {0.2, 0.1, 0.3}};
  ObstacleMap single = open_field();
  single.circles = {{0.0, 0.0, 1.0}};
  EXPECT_NEAR(shortest_path_bound(nested, 0.0, {-3.0, 0.2}, {3.0, -0.1}).length_m,
              shortest_path_bound(single, 0.0, {-3.0, 0.2}, {3.0, -0.1}).length_m, 1e-12);
}

/// Reference: the shortest path among the discs' circumscribed K-gons (each disc inside its polygon), by Dijkstra on
/// the visibility graph of the polygons' vertices, every segment tested exactly against every disc. The polygons
/// hold the discs, so this is at least the discs' shortest path, and at most 1 / cos(pi / K) times it.
double polygon_reference(const std::vector<CircleObstacle>& discs, const Point2& a, const Point2& b, int K) {
  std::vector<Point2> p = {a, b};
  auto inside = [&discs](const Point2& q) {
    return std::any_of(discs.begin(), discs.end(),
                       [&q](const CircleObstacle& d) { return std::hypot(q.x_m - d.x_m, q.y_m - d.y_m) < d.radius_m; });
  };
  for (const CircleObstacle& d : discs) {
    const double R = d.radius_m / std::cos(M_PI / K) * (1.0 + 1e-9);
    for (int k = 0; k < K; ++k) {
      const Point2 q{d.x_m + R * std::cos(2.0 * M_PI * (k + 0.5) / K),
                     d.y_m + R * std::sin(2.0 * M_PI * (k + 0.5) / K)};
      if (!inside(q)) p.push_back(q);
    }
  }
  auto visible = [&discs](const Point2& u, const Point2& v) {
    return std::none_of(discs.begin(), discs.end(), [&](const CircleObstacle& d) {
      return testing::distance_to_segment({d.x_m, d.y_m}, u, v) < d.radius_m;
    });
  };
  const std::size_t n = p.size();
  std::vector<double> dist(n, INFINITY);
  std::vector<char> done(n, 0);
  dist[0] = 0.0;
  for (std::size_t it = 0; it < n; ++it) {
    std::size_t u = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (!done[i] && dist[i] < INFINITY && (u == n || dist[i] < dist[u])) u = i;
    }
    if (u == n || u == 1) break;
    done[u] = 1;
    for (std::size_t v = 0; v < n; ++v) {
      const double w = std::hypot(p[v].x_m - p[u].x_m, p[v].y_m - p[u].y_m);
      if (!done[v] && dist[u] + w < dist[v] && visible(p[u], p[v])) dist[v] = dist[u] + w;
    }
  }
  return dist[1];
}

struct DiscField {
  ObstacleMap map;
  Point2 a, b;  ///< outside every disc
};

/// Trial `trial` of a seeded sequence: 1-12 discs (on every third trial some nested in the first), start and goal
/// outside them.
DiscField random_disc_field(std::mt19937_64& rng, int trial) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  DiscField f{open_field(), {}, {}};
  ObstacleMap& m = f.map;
  const int n = 1 + static_cast<int>(rng() % 12);
  for (int i = 0; i < n; ++i) {
    CircleObstacle d{-3.0 + 6.0 * u(rng), -3.0 + 6.0 * u(rng), 0.2 + 1.5 * u(rng)};
    if (trial % 3 == 0 && i > 0 && u(rng) < 0.3)
      d = {m.circles[0].x_m + 0.3 * u(rng), m.circles[0].y_m + 0.3 * u(rng), 0.05 + 0.2 * u(rng)};
    m.circles.push_back(d);
  }
  auto pick = [&]() {
    for (;;) {
      const Point2 q{-6.0 + 12.0 * u(rng), -6.0 + 12.0 * u(rng)};
      if (std::none_of(m.circles.begin(), m.circles.end(), [&q](const CircleObstacle& d) {
            return std::hypot(q.x_m - d.x_m, q.y_m - d.y_m) < d.radius_m;
          })) {
        return q;
      }
    }
  };
  f.a = pick();
  f.b = pick();
  return f;
}

TEST(ShortestPathBound, MatchesAPolygonReferenceOnRandomDiscFields) {
  // Random fields of 1-12 discs (some nested in others, some overlapping), random start and goal outside them:
  // never above the reference (a bound), and within its polygon error below it (the exact shortest length).
  constexpr int kGon = 48;
  const double kPolygonError = 1.0 / std::cos(M_PI / kGon) - 1.0;  // 0.21 %
  std::mt19937_64 rng(42);
  int compared = 0;
  for (int trial = 0; trial < testing::random_case_count(200); ++trial) {
    const DiscField f = random_disc_field(rng, trial);
    const PathLengthBound bound = shortest_path_bound(f.map, 0.0, f.a, f.b);
    const double reference = polygon_reference(f.map.circles, f.a, f.b, kGon);
    if (std::isfinite(reference)) {
      ASSERT_TRUE(bound.reachable) << "trial " << trial;
    }
    if (!bound.reachable || !std::isfinite(reference)) continue;
    ++compared;
    EXPECT_LE(bound.length_m, reference + 1e-9) << "trial " << trial;
    EXPECT_GE(bound.length_m, reference / (1.0 + kPolygonError) - 1e-9) << "trial " << trial;
  }
  EXPECT_GT(compared, 150);
}

TEST(ShortestPathAmongCircles, ItsNodesTraceAFreePathOfTheBoundsLength) {
  // The nodes run from the start to the goal; segments and arcs add up to the bound; each arc stays on its inflated
  // circle and ends at the next node; no segment enters an inflated circle.
  constexpr double kRequired = 0.1, kTol = 1e-9;
  std::mt19937_64 rng(7);
  int with_arcs = 0;
  for (int trial = 0; trial < testing::random_case_count(200); ++trial) {
    const DiscField f = random_disc_field(rng, trial);
    const CirclePath path = shortest_path_among_circles(f.map, kRequired, f.a, f.b);
    EXPECT_EQ(path.bound.reachable, shortest_path_bound(f.map, kRequired, f.a, f.b).reachable);
    if (!path.bound.reachable) {
      EXPECT_TRUE(path.nodes.empty());
      continue;
    }
    ASSERT_GE(path.nodes.size(), 2u);
    EXPECT_EQ(path.nodes.front().point.x_m, f.a.x_m);
    EXPECT_EQ(path.nodes.front().point.y_m, f.a.y_m);
    EXPECT_EQ(path.nodes.back().point.x_m, f.b.x_m);
    EXPECT_EQ(path.nodes.back().point.y_m, f.b.y_m);
    EXPECT_EQ(path.nodes.back().turn_rad, 0.0);
    double length = 0.0;
    bool arcs = false;
    for (std::size_t k = 0; k + 1 < path.nodes.size(); ++k) {
      const CirclePathNode &p = path.nodes[k], &q = path.nodes[k + 1];
      if (p.turn_rad != 0.0) {
        arcs = true;
        ASSERT_GE(p.circle, 0);
        ASSERT_EQ(q.circle, p.circle) << "trial " << trial;
        const CircleObstacle& c = f.map.circles[static_cast<std::size_t>(p.circle)];
        const double R = c.radius_m + kRequired;
        EXPECT_NEAR(std::remainder(p.angle_rad + p.turn_rad - q.angle_rad, 2.0 * M_PI), 0.0, kTol);
        EXPECT_NEAR(std::hypot(q.point.x_m - c.x_m, q.point.y_m - c.y_m), R, kTol);
        length += R * std::abs(p.turn_rad);
        continue;
      }
      length += std::hypot(q.point.x_m - p.point.x_m, q.point.y_m - p.point.y_m);
      for (const CircleObstacle& c : f.map.circles) {
        EXPECT_GE(testing::distance_to_segment({c.x_m, c.y_m}, p.point, q.point), c.radius_m + kRequired - kTol)
            << "trial " << trial << " segment " << k;
      }
    }
    EXPECT_NEAR(length, path.bound.length_m, 1e-9 * (1.0 + length)) << "trial " << trial;
    with_arcs += arcs ? 1 : 0;
  }
  EXPECT_GT(with_arcs, 50);  // most fields put a disc in the way
}

TEST(ShortestPathBound, ManyCirclesAreSkipped) {
  ObstacleMap m = open_field();
  for (int i = 0; i <= kMaxBoundCircles; ++i) m.circles.push_back({-9.0 + 0.15 * i, 5.0, 0.05});
  const PathLengthBound b = shortest_path_bound(m, 0.0, {-9.0, -9.0}, {9.0, -9.0});
  EXPECT_TRUE(b.skipped);
  EXPECT_FALSE(b.reachable);
  m.circles.pop_back();
  EXPECT_FALSE(shortest_path_bound(m, 0.0, {-9.0, -9.0}, {9.0, -9.0}).skipped);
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
