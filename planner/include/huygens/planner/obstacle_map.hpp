#pragma once
// ObstacleMap: the `map:` block of a scenario — a rectangular workspace with circle and polygon obstacles — and the
// distance queries the route search (OMPL), the minimum-time refinement (Ipopt) and the clearance checks share.
//
// Distances are signed (negative inside an obstacle) Euclidean distances from a point to an obstacle's boundary.
// Each signed distance, and the minimum over obstacles and walls, is 1-Lipschitz in the point: a curve traversed at
// speed <= L moves it by at most L per unit of its parameter. check_curve_clearance() uses exactly that to certify a
// whole curve (not only its samples): on [u0, u1] with end distances d0, d1 the distance is at least
// (d0 + d1 - L (u1 - u0)) / 2, and intervals are bisected until that bound clears the requirement.
#include <functional>
#include <string>
#include <vector>

#include "huygens/model/status.hpp"

namespace huygens {

struct Point2 {
  double x_m = 0.0;
  double y_m = 0.0;
};

struct CircleObstacle {
  double x_m = 0.0;
  double y_m = 0.0;
  double radius_m = 0.0;  ///< > 0
};

/// A simple polygon (no self-intersections), vertices in either orientation, not closed (last != first).
struct PolygonObstacle {
  std::vector<Point2> vertices;  ///< at least 3, non-zero area
};

struct ObstacleMap {
  double x_min_m = 0.0, y_min_m = 0.0, x_max_m = 0.0, y_max_m = 0.0;  ///< `map.bounds`: the walls of the workspace
  std::vector<CircleObstacle> circles;
  std::vector<PolygonObstacle> polygons;
  double clearance_m = 0.0;  ///< `map.clearance`: margin kept beyond the robot's footprint radius (>= 0)
  /// Per obstacle (circles first, then polygons): its position in the scenario's `map.obstacles` list, for messages
  /// ("map.obstacles[7] (circle)"); empty: the obstacle index itself.
  std::vector<int> source_index;

  /// Obstacles are indexed circles first, then polygons.
  int obstacle_count() const { return static_cast<int>(circles.size() + polygons.size()); }
  /// "map.obstacles[K] (circle)" or "(polygon)", K = source_index[index] when given.
  std::string obstacle_name(int index) const;
};

/// Checks bounds (finite, x_min < x_max, y_min < y_max), circles (finite centre, radius > 0), polygons (>= 3 finite
/// vertices, non-zero area, no self-intersection) and clearance (finite, >= 0); names the first bad item:
/// "map.obstacles[2] (circle): radius -1 m must be positive".
Status validate_obstacle_map(const ObstacleMap& map);

/// Which thing a distance was measured to.
inline constexpr int kWallsIndex = -1;

struct MapDistance {
  double distance_m = 0.0;  ///< signed: negative inside the obstacle (or outside the bounds, for the walls)
  Point2 gradient;          ///< d distance / d point: unit vector away from the obstacle (zero where undefined)
  int index = kWallsIndex;  ///< obstacle index (circles first, then polygons) or kWallsIndex
};

/// Every turn of the boundary has the same sense (collinear vertices allowed): for a simple polygon (as
/// validate_obstacle_map requires), convex, so the (signed) distance to it is a convex function of the point.
bool is_convex(const PolygonObstacle& polygon);

/// Signed distance from `p` to obstacle `index` (0 <= index < obstacle_count()).
MapDistance obstacle_distance(const ObstacleMap& map, int index, const Point2& p);
/// Signed distance from `p` to the walls: min(x - x_min, x_max - x, y - y_min, y_max - y).
MapDistance walls_distance(const ObstacleMap& map, const Point2& p);
/// The nearest of every obstacle and the walls.
MapDistance nearest_distance(const ObstacleMap& map, const Point2& p);

/// The distance the robot's centre must keep from every obstacle and wall: footprint radius + map.clearance.
inline double required_distance(const ObstacleMap& map, double footprint_radius_m) {
  return footprint_radius_m + map.clearance_m;
}

struct ClearanceCheck {
  bool ok = true;                  ///< the whole curve keeps at least `required_m` from everything
  double min_distance_m = 0.0;     ///< smallest distance seen at an evaluated point
  double min_at = 0.0;             ///< parameter of that point
  int min_index = kWallsIndex;     ///< what it was measured to
  double certified_lower_m = 0.0;  ///< proven lower bound of the distance over the whole curve
  int evaluations = 0;
};

/// Certifies that `curve(u)`, u in [u0, u1], keeps `required_m` from every obstacle and wall, given that the curve
/// moves by at most `lipschitz` per unit of u (1 for arc length; v_max for time). Intervals are bisected until the
/// Lipschitz bound clears `required_m` or shorter than `resolution` (in u); an interval that cannot be certified
/// at that resolution fails the check. `seed_step` (in u) is the initial sampling step (> 0).
ClearanceCheck check_curve_clearance(const ObstacleMap& map, const std::function<Point2(double)>& curve, double u0,
                                     double u1, double lipschitz, double required_m, double seed_step,
                                     double resolution);

/// Ray-crossing point-in-polygon test (points on the boundary count as inside).
bool point_in_polygon(const PolygonObstacle& polygon, const Point2& p);

}  // namespace huygens
