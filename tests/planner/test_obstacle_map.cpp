// ObstacleMap: validation, signed distances and their gradients, and the certified clearance check of a curve.
#include "huygens/planner/obstacle_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace huygens {
namespace {

ObstacleMap square_room() {
  ObstacleMap map;
  map.x_min_m = 0;
  map.y_min_m = 0;
  map.x_max_m = 10;
  map.y_max_m = 10;
  map.circles.push_back({3, 3, 1});
  // An L-shaped (non-convex) polygon.
  map.polygons.push_back({{{6, 6}, {9, 6}, {9, 7}, {7, 7}, {7, 9}, {6, 9}}});
  return map;
}

TEST(ObstacleMap, CircleAndWallDistances) {
  const ObstacleMap map = square_room();
  const MapDistance c = obstacle_distance(map, 0, {5, 3});
  EXPECT_DOUBLE_EQ(c.distance_m, 1.0);
  EXPECT_DOUBLE_EQ(c.gradient.x_m, 1.0);
  EXPECT_DOUBLE_EQ(obstacle_distance(map, 0, {3, 3.5}).distance_m, -0.5);
  const MapDistance w = walls_distance(map, {0.4, 5});
  EXPECT_DOUBLE_EQ(w.distance_m, 0.4);
  EXPECT_EQ(w.index, kWallsIndex);
  EXPECT_DOUBLE_EQ(walls_distance(map, {-1, 5}).distance_m, -1.0);
}

TEST(ObstacleMap, ConvexPolygonsAreTold) {
  // Either orientation, collinear vertices allowed; one reflex vertex (an L, an arrow head) makes it non-convex.
  const PolygonObstacle box{{{0, 0}, {2, 0}, {2, 1}, {0, 1}}};
  const PolygonObstacle box_cw{{{0, 0}, {0, 1}, {2, 1}, {2, 0}}};
  const PolygonObstacle collinear{{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 1}}};
  const PolygonObstacle ell{{{0, 0}, {2, 0}, {2, 0.5}, {0.5, 0.5}, {0.5, 2}, {0, 2}}};
  const PolygonObstacle arrow{{{0, 0}, {2, 1}, {0, 2}, {0.5, 1}}};
  EXPECT_TRUE(is_convex(box));
  EXPECT_TRUE(is_convex(box_cw));
  EXPECT_TRUE(is_convex(collinear));
  EXPECT_FALSE(is_convex(ell));
  EXPECT_FALSE(is_convex(arrow));
  EXPECT_FALSE(is_convex(square_room().polygons[0]));  // the room's L
}

TEST(ObstacleMap, PolygonDistanceInsideOutsideAndConcaveCorner) {
  const ObstacleMap map = square_room();
  // Outside, facing the bottom edge.
  EXPECT_NEAR(obstacle_distance(map, 1, {8, 5}).distance_m, 1.0, 1e-15);
  // In the notch of the L: nearest points are the inner edges at distance 0.5 (x = 7 and y = 7).
  EXPECT_NEAR(obstacle_distance(map, 1, {7.5, 7.5}).distance_m, 0.5, 1e-15);
  // Inside the foot of the L.
  EXPECT_NEAR(obstacle_distance(map, 1, {8, 6.25}).distance_m, -0.25, 1e-15);
  EXPECT_TRUE(point_in_polygon(map.polygons[0], {6.5, 8.5}));
  EXPECT_FALSE(point_in_polygon(map.polygons[0], {8, 8}));
  EXPECT_TRUE(point_in_polygon(map.polygons[0], {6, 7}));  // on the boundary
  // Outside a convex corner the distance is to the vertex.
  EXPECT_NEAR(obstacle_distance(map, 1, {10, 5}).distance_m, std::hypot(1, 1), 1e-15);
}

TEST(ObstacleMap, GradientsMatchFiniteDifferencesAndDistanceIsOneLipschitz) {
  const ObstacleMap map = square_room();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.2, 9.8);
  int compared = 0;
  for (int k = 0; k < 2000; ++k) {
    const Point2 p{u(rng), u(rng)};
    const Point2 q{u(rng), u(rng)};
    const double dpq = std::hypot(p.x_m - q.x_m, p.y_m - q.y_m);
    EXPECT_LE(std::abs(nearest_distance(map, p).distance_m - nearest_distance(map, q).distance_m), dpq + 1e-12);
    for (int i = 0; i < map.obstacle_count(); ++i) {
      const MapDistance d = obstacle_distance(map, i, p);
      const double h = 1e-7;
      const double gx = (obstacle_distance(map, i, {p.x_m + h, p.y_m}).distance_m -
                         obstacle_distance(map, i, {p.x_m - h, p.y_m}).distance_m) /
                        (2 * h);
      const double gy = (obstacle_distance(map, i, {p.x_m, p.y_m + h}).distance_m -
                         obstacle_distance(map, i, {p.x_m, p.y_m - h}).distance_m) /
                        (2 * h);
      // Skip the measure-zero set where the nearest feature switches (medial axis), detected by a non-unit FD slope.
      if (std::abs(std::hypot(gx, gy) - 1.0) > 1e-5) continue;
      EXPECT_NEAR(d.gradient.x_m, gx, 1e-5);
      EXPECT_NEAR(d.gradient.y_m, gy, 1e-5);
      ++compared;
    }
  }
  EXPECT_GT(compared, 3500);
}

TEST(ObstacleMap, ValidationNamesTheBadItem) {
  ObstacleMap map = square_room();
  EXPECT_TRUE(validate_obstacle_map(map).ok());
  ObstacleMap bad = map;
  bad.circles[0].radius_m = -1;
  Status s = validate_obstacle_map(bad);
  EXPECT_EQ(s.code, StatusCode::kBadInput);
  EXPECT_NE(s.message.find("map.obstacles[0] (circle): radius -1"), std::string::npos) << s.message;
  bad = map;
  bad.x_max_m = -1;
  EXPECT_NE(validate_obstacle_map(bad).message.find("x_min 0 must be less than x_max -1"), std::string::npos);
  bad = map;
  bad.polygons[0].vertices = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};  // a bow tie
  s = validate_obstacle_map(bad);
  EXPECT_NE(s.message.find("map.obstacles[1] (polygon): edges 0 and 2 intersect"), std::string::npos) << s.message;
  bad.polygons[0].vertices = {{0, 0}, {1, 1}, {2, 2}};
  EXPECT_NE(validate_obstacle_map(bad).message.find("zero area"), std::string::npos);
  bad.polygons[0].vertices = {{0, 0}, {1, 1}};
  EXPECT_NE(validate_obstacle_map(bad).message.find("2 vertices"), std::string::npos);
  bad = map;
  bad.clearance_m = -0.1;
  EXPECT_NE(validate_obstacle_map(bad).message.find("map.clearance"), std::string::npos);
}

// A line y = 3 + 1.5 passes the unit circle at (3, 3) with distance 0.5 exactly at x = 3.
TEST(ObstacleMap, CurveClearanceIsCertifiedBetweenSamples) {
  ObstacleMap map = square_room();
  auto line = [](double s) { return Point2{1.0 + s, 4.5}; };
  // Seed step 1 m: samples at x = 1, 2, 3, 4 hit the closest point; use an offset seed so they miss it.
  const double true_min = 0.5;
  const ClearanceCheck pass = check_curve_clearance(
      map, [&](double s) { return line(s + 0.37); }, 0, 4, 1.0, true_min - 1e-3, 1.0, 1e-6);
  EXPECT_TRUE(pass.ok);
  EXPECT_LE(pass.certified_lower_m, true_min + 1e-12);
  EXPECT_GE(pass.certified_lower_m, true_min - 1e-3);
  const ClearanceCheck fail = check_curve_clearance(
      map, [&](double s) { return line(s + 0.37); }, 0, 4, 1.0, true_min + 1e-3, 1.0, 1e-6);
  EXPECT_FALSE(fail.ok);
  EXPECT_LT(fail.min_distance_m, true_min + 1e-3);  // it found a point that is too close
  EXPECT_GE(fail.min_distance_m, true_min - 1e-12);
  EXPECT_EQ(fail.min_index, 0);
  // A plain sampled check with the same 1 m step would have seen only distances >= hypot(0.37,1.5)-1 > 0.54.
  EXPECT_GT(std::hypot(0.37, 1.5) - 1.0, true_min + 1e-3);
}

}  // namespace
}  // namespace huygens
