#pragma once
// Seeded random obstacle maps with start and goal poses for the route search's property tests and its benchmark
// (header-only, so bench/ uses it too). A map is a box of random size with random circles and random rectangles
// (rotated: convex polygons); start and goal are drawn in free space (at least the required distance from
// everything), in opposite halves of the box so that routes go around things. `blocked_map` adds a wall across the
// whole box between them: no route exists. Distances for the independent collision check are computed here from
// scratch (not through planner/obstacle_map.cpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "huygens/model/pose.hpp"
#include "huygens/planner/obstacle_map.hpp"
#include "random_paths.hpp"

namespace huygens::testing {

struct RandomMapCase {
  ObstacleMap map;
  Pose2 start, goal;
  double footprint_radius_m = 0.2;
};

/// Distance from p to the segment ab.
inline double distance_to_segment(const Point2& p, const Point2& a, const Point2& b) {
  const double ex = b.x_m - a.x_m, ey = b.y_m - a.y_m, len2 = ex * ex + ey * ey;
  const double t = len2 > 0 ? std::clamp(((p.x_m - a.x_m) * ex + (p.y_m - a.y_m) * ey) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x_m - a.x_m - t * ex, p.y_m - a.y_m - t * ey);
}

/// Winding-number test (independent of obstacle_map.cpp's ray crossing).
inline bool inside_polygon(const PolygonObstacle& poly, const Point2& p) {
  double winding = 0.0;
  const std::size_t n = poly.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = poly.vertices[i];
    const Point2& b = poly.vertices[(i + 1) % n];
    winding += std::atan2((a.x_m - p.x_m) * (b.y_m - p.y_m) - (a.y_m - p.y_m) * (b.x_m - p.x_m),
                          (a.x_m - p.x_m) * (b.x_m - p.x_m) + (a.y_m - p.y_m) * (b.y_m - p.y_m));
  }
  return std::abs(winding) > M_PI;
}

/// Smallest distance from p to any obstacle or wall; negative when p is inside an obstacle or outside the box.
inline double independent_clearance(const ObstacleMap& map, const Point2& p) {
  double d = std::min({p.x_m - map.x_min_m, map.x_max_m - p.x_m, p.y_m - map.y_min_m, map.y_max_m - p.y_m});
  for (const CircleObstacle& c : map.circles) d = std::min(d, std::hypot(p.x_m - c.x_m, p.y_m - c.y_m) - c.radius_m);
  for (const PolygonObstacle& poly : map.polygons) {
    double edge = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < poly.vertices.size(); ++i) {
      edge = std::min(edge, distance_to_segment(p, poly.vertices[i], poly.vertices[(i + 1) % poly.vertices.size()]));
    }
    d = std::min(d, inside_polygon(poly, p) ? -edge : edge);
  }
  return d;
}

/// A rectangle of half sizes (hx, hy) about (cx, cy), rotated by `angle`.
inline PolygonObstacle rotated_box(double cx, double cy, double hx, double hy, double angle) {
  PolygonObstacle box;
  const double c = std::cos(angle), s = std::sin(angle);
  for (const auto& [u, v] : {std::pair{-hx, -hy}, std::pair{hx, -hy}, std::pair{hx, hy}, std::pair{-hx, hy}}) {
    box.vertices.push_back({cx + c * u - s * v, cy + s * u + c * v});
  }
  return box;
}

/// A free pose in the x-range [x_lo, x_hi] of the box (rejection sampling; the box centre when none is found).
inline Pose2 random_free_pose(std::mt19937_64& rng, const ObstacleMap& map, double required_m, double x_lo,
                              double x_hi) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int attempt = 0; attempt < 10000; ++attempt) {
    const Point2 p{x_lo + (x_hi - x_lo) * u01(rng), map.y_min_m + (map.y_max_m - map.y_min_m) * u01(rng)};
    if (independent_clearance(map, p) >= required_m + 0.02) return {p.x_m, p.y_m, (2.0 * u01(rng) - 1.0) * M_PI};
  }
  return {0.5 * (x_lo + x_hi), 0.5 * (map.y_min_m + map.y_max_m), 0.0};
}

/// Map number `seed`: 3-12 circles, 0-4 boxes, clearance 0-0.05 m, footprint 0.15-0.3 m.
inline RandomMapCase random_map(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto uni = [&](double lo, double hi) { return lo + (hi - lo) * u01(rng); };
  RandomMapCase c;
  c.map.x_max_m = uni(6.0, 12.0);
  c.map.y_max_m = uni(4.0, 10.0);
  c.map.clearance_m = uni(0.0, 0.05);
  c.footprint_radius_m = uni(0.15, 0.3);
  const int circles = 3 + static_cast<int>(u01(rng) * 10), boxes = static_cast<int>(u01(rng) * 5);
  for (int i = 0; i < circles; ++i) {
    c.map.circles.push_back({uni(1.0, c.map.x_max_m - 1.0), uni(0.0, c.map.y_max_m), uni(0.2, 0.8)});
  }
  for (int i = 0; i < boxes; ++i) {
    c.map.polygons.push_back(rotated_box(uni(1.5, c.map.x_max_m - 1.5), uni(0.0, c.map.y_max_m), uni(0.1, 0.8),
                                         uni(0.1, 1.2), uni(0.0, M_PI)));
  }
  const double required = c.footprint_radius_m + c.map.clearance_m;
  c.start = random_free_pose(rng, c.map, required, 0.0, 0.3 * c.map.x_max_m);
  c.goal = random_free_pose(rng, c.map, required, 0.7 * c.map.x_max_m, c.map.x_max_m);
  return c;
}

/// random_map(seed) with a wall across the whole box at mid-width: start and goal are on either side.
inline RandomMapCase blocked_map(std::uint64_t seed) {
  RandomMapCase c = random_map(seed);
  const double x = 0.5 * c.map.x_max_m;
  c.map.polygons.push_back({{{x - 0.1, c.map.y_min_m - 1.0},
                             {x + 0.1, c.map.y_min_m - 1.0},
                             {x + 0.1, c.map.y_max_m + 1.0},
                             {x - 0.1, c.map.y_max_m + 1.0}}});
  return c;
}

}  // namespace huygens::testing
