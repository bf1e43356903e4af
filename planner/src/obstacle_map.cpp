#include "huygens/planner/obstacle_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace huygens {
namespace {

std::string fmt(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

double cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x_m - o.x_m) * (b.y_m - o.y_m) - (a.y_m - o.y_m) * (b.x_m - o.x_m);
}

double signed_area(const PolygonObstacle& polygon) {
  double twice = 0.0;
  const std::size_t n = polygon.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = polygon.vertices[i];
    const Point2& b = polygon.vertices[(i + 1) % n];
    twice += a.x_m * b.y_m - b.x_m * a.y_m;
  }
  return 0.5 * twice;
}

// Proper or touching intersection of closed segments ab and cd.
bool segments_intersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  auto on_segment = [](const Point2& p, const Point2& q, const Point2& r) {  // r on pq, given collinear
    return std::min(p.x_m, q.x_m) <= r.x_m && r.x_m <= std::max(p.x_m, q.x_m) && std::min(p.y_m, q.y_m) <= r.y_m &&
           r.y_m <= std::max(p.y_m, q.y_m);
  };
  return (d1 == 0 && on_segment(c, d, a)) || (d2 == 0 && on_segment(c, d, b)) || (d3 == 0 && on_segment(a, b, c)) ||
         (d4 == 0 && on_segment(a, b, d));
}

MapDistance polygon_distance(const PolygonObstacle& polygon, int index, const Point2& p) {
  double best = std::numeric_limits<double>::infinity();
  Point2 closest;
  const std::size_t n = polygon.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = polygon.vertices[i];
    const Point2& b = polygon.vertices[(i + 1) % n];
    const double ex = b.x_m - a.x_m, ey = b.y_m - a.y_m;
    const double len2 = ex * ex + ey * ey;
    double t = len2 > 0 ? ((p.x_m - a.x_m) * ex + (p.y_m - a.y_m) * ey) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const Point2 q{a.x_m + t * ex, a.y_m + t * ey};
    const double d = std::hypot(p.x_m - q.x_m, p.y_m - q.y_m);
    if (d < best) {
      best = d;
      closest = q;
    }
  }
  const bool inside = point_in_polygon(polygon, p);
  MapDistance out;
  out.index = index;
  out.distance_m = inside ? -best : best;
  if (best > 0) {
    const double sign = inside ? -1.0 : 1.0;
    out.gradient = {sign * (p.x_m - closest.x_m) / best, sign * (p.y_m - closest.y_m) / best};
  }
  return out;
}

}  // namespace

std::string ObstacleMap::obstacle_name(int index) const {
  const std::size_t i = static_cast<std::size_t>(index);
  const int k = i < source_index.size() ? source_index[i] : index;
  return "map.obstacles[" + std::to_string(k) + "] (" +
         (index < static_cast<int>(circles.size()) ? "circle" : "polygon") + ")";
}

bool point_in_polygon(const PolygonObstacle& polygon, const Point2& p) {
  const std::size_t n = polygon.vertices.size();
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point2& a = polygon.vertices[i];
    const Point2& b = polygon.vertices[j];
    // On the boundary: collinear and within the segment's box.
    if (cross(a, b, p) == 0 && std::min(a.x_m, b.x_m) <= p.x_m && p.x_m <= std::max(a.x_m, b.x_m) &&
        std::min(a.y_m, b.y_m) <= p.y_m && p.y_m <= std::max(a.y_m, b.y_m))
      return true;
    if ((a.y_m > p.y_m) != (b.y_m > p.y_m)) {
      const double x_cross = a.x_m + (p.y_m - a.y_m) * (b.x_m - a.x_m) / (b.y_m - a.y_m);
      if (p.x_m < x_cross) inside = !inside;
    }
  }
  return inside;
}

Status validate_obstacle_map(const ObstacleMap& map) {
  const double b[4] = {map.x_min_m, map.y_min_m, map.x_max_m, map.y_max_m};
  for (double v : b)
    if (!std::isfinite(v)) return Status::BadInput("map.bounds: value " + fmt(v) + " must be finite");
  if (!(map.x_min_m < map.x_max_m))
    return Status::BadInput("map.bounds: x_min " + fmt(map.x_min_m) + " must be less than x_max " + fmt(map.x_max_m));
  if (!(map.y_min_m < map.y_max_m))
    return Status::BadInput("map.bounds: y_min " + fmt(map.y_min_m) + " must be less than y_max " + fmt(map.y_max_m));
  if (!std::isfinite(map.clearance_m) || map.clearance_m < 0)
    return Status::BadInput("map.clearance: " + fmt(map.clearance_m) + " m must be finite and >= 0");
  int index = 0;
  for (const CircleObstacle& c : map.circles) {
    if (!std::isfinite(c.x_m) || !std::isfinite(c.y_m))
      return Status::BadInput(map.obstacle_name(index) + ": centre (" + fmt(c.x_m) + ", " + fmt(c.y_m) +
                              ") must be finite");
    if (!std::isfinite(c.radius_m) || c.radius_m <= 0)
      return Status::BadInput(map.obstacle_name(index) + ": radius " + fmt(c.radius_m) + " m must be positive");
    ++index;
  }
  for (const PolygonObstacle& poly : map.polygons) {
    const std::string name = map.obstacle_name(index);
    const std::size_t n = poly.vertices.size();
    if (n < 3) return Status::BadInput(name + ": " + std::to_string(n) + " vertices, at least 3 needed");
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(poly.vertices[i].x_m) || !std::isfinite(poly.vertices[i].y_m))
        return Status::BadInput(name + ": vertex " + std::to_string(i) + " must be finite");
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
        if (adjacent) continue;
        if (segments_intersect(poly.vertices[i], poly.vertices[(i + 1) % n], poly.vertices[j],
                               poly.vertices[(j + 1) % n]))
          return Status::BadInput(name + ": edges " + std::to_string(i) + " and " + std::to_string(j) +
                                  " intersect (the polygon must be simple)");
      }
    }
    if (std::abs(signed_area(poly)) <= 0.0) return Status::BadInput(name + ": zero area");
    ++index;
  }
  return Status::Ok();
}

bool is_convex(const PolygonObstacle& polygon) {
  const std::vector<Point2>& v = polygon.vertices;
  const std::size_t n = v.size();
  bool left = false, right = false;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 &a = v[i], &b = v[(i + 1) % n], &c = v[(i + 2) % n];
    const double cross = (b.x_m - a.x_m) * (c.y_m - b.y_m) - (b.y_m - a.y_m) * (c.x_m - b.x_m);
    left = left || cross > 0.0;
    right = right || cross < 0.0;
  }
  return !(left && right);
}

MapDistance obstacle_distance(const ObstacleMap& map, int index, const Point2& p) {
  const int n_circles = static_cast<int>(map.circles.size());
  if (index < n_circles) {
    const CircleObstacle& c = map.circles[static_cast<std::size_t>(index)];
    const double dx = p.x_m - c.x_m, dy = p.y_m - c.y_m;
    const double r = std::hypot(dx, dy);
    MapDistance out;
    out.index = index;
    out.distance_m = r - c.radius_m;
    if (r > 0) out.gradient = {dx / r, dy / r};
    return out;
  }
  return polygon_distance(map.polygons[static_cast<std::size_t>(index - n_circles)], index, p);
}

MapDistance walls_distance(const ObstacleMap& map, const Point2& p) {
  const double d[4] = {p.x_m - map.x_min_m, map.x_max_m - p.x_m, p.y_m - map.y_min_m, map.y_max_m - p.y_m};
  const Point2 g[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  const int k = static_cast<int>(std::min_element(d, d + 4) - d);
  MapDistance out;
  out.index = kWallsIndex;
  out.distance_m = d[k];
  out.gradient = g[k];
  return out;
}

MapDistance nearest_distance(const ObstacleMap& map, const Point2& p) {
  MapDistance best = walls_distance(map, p);
  for (int i = 0; i < map.obstacle_count(); ++i) {
    const MapDistance d = obstacle_distance(map, i, p);
    if (d.distance_m < best.distance_m) best = d;
  }
  return best;
}

ClearanceCheck check_curve_clearance(const ObstacleMap& map, const std::function<Point2(double)>& curve, double u0,
                                     double u1, double lipschitz, double required_m, double seed_step,
                                     double resolution) {
  ClearanceCheck out;
  out.min_distance_m = std::numeric_limits<double>::infinity();
  out.certified_lower_m = std::numeric_limits<double>::infinity();
  auto eval = [&](double u) {
    const MapDistance d = nearest_distance(map, curve(u));
    ++out.evaluations;
    if (d.distance_m < out.min_distance_m) {
      out.min_distance_m = d.distance_m;
      out.min_at = u;
      out.min_index = d.index;
    }
    return d.distance_m;
  };
  struct Interval {
    double a, b, da, db;
  };
  std::vector<Interval> stack;
  const int pieces = std::max(1, static_cast<int>(std::ceil((u1 - u0) / std::max(seed_step, 1e-300))));
  double prev_u = u0, prev_d = eval(u0);
  for (int i = 1; i <= pieces; ++i) {
    const double u = i == pieces ? u1 : u0 + (u1 - u0) * i / pieces;
    const double d = eval(u);
    stack.push_back({prev_u, u, prev_d, d});
    prev_u = u;
    prev_d = d;
  }
  while (!stack.empty()) {
    const Interval iv = stack.back();
    stack.pop_back();
    const double lower = 0.5 * (iv.da + iv.db - lipschitz * (iv.b - iv.a));
    if (std::min(iv.da, iv.db) < required_m) {  // a point of the curve is too close: no certificate possible
      out.ok = false;
      out.certified_lower_m = std::min(out.certified_lower_m, std::min({iv.da, iv.db, lower}));
      continue;
    }
    if (lower >= required_m) {
      out.certified_lower_m = std::min(out.certified_lower_m, lower);
      continue;
    }
    if (iv.b - iv.a <= resolution) {  // cannot prove it at this resolution: count it as a violation
      out.ok = false;
      out.certified_lower_m = std::min(out.certified_lower_m, lower);
      continue;
    }
    const double m = 0.5 * (iv.a + iv.b);
    const double dm = eval(m);
    stack.push_back({iv.a, m, iv.da, dm});
    stack.push_back({m, iv.b, dm, iv.db});
  }
  return out;
}

}  // namespace huygens
