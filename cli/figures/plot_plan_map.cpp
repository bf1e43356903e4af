// The route-search layers of `huygens plan`'s path panel: the walls of map.bounds, each obstacle filled outline,
// the clearance the footprint needs around each (dashed: where the robot's centre may not go), the footprint disc
// at the start and the goal, OMPL's route (thin grey) and the route (dashed: the simplified one, or the shortest path
// among the circles, route_planner.hpp step 2b) under the composite path.
#include <cmath>
#include <vector>

#include "run/plan_route.hpp"
#include "figures/plot_blocks.hpp"

namespace huygens {
namespace {

constexpr int kCirclePoints = 96;  // points on a drawn circle
constexpr int kCornerPoints = 16;  // points on the rounded corner of an offset polygon

plot::Series circle_series(double x, double y, double r, const plot::Rgb& colour, const std::string& label,
                           plot::LineStyle style, double width) {
  plot::Series s{{}, {}, colour, label, style, width};
  for (int i = 0; i <= kCirclePoints; ++i) {
    const double a = 2.0 * M_PI * i / kCirclePoints;
    s.x.push_back(x + r * std::cos(a));
    s.y.push_back(y + r * std::sin(a));
  }
  return s;
}

/// The outline at distance `d` outside the polygon: each edge moved out by d, joined by arcs at the convex vertices
/// (at a reflex vertex the two moved edges cross; the outline is drawn through the vertex's offset points).
plot::Series offset_polygon(const PolygonObstacle& poly, double d, const plot::Rgb& colour, const std::string& label) {
  const std::size_t n = poly.vertices.size();
  double area2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 &a = poly.vertices[i], &b = poly.vertices[(i + 1) % n];
    area2 += a.x_m * b.y_m - b.x_m * a.y_m;
  }
  const double out = area2 > 0 ? 1.0 : -1.0;  // counter-clockwise: the outward normal is to the right of an edge
  auto normal_angle = [&](std::size_t i) {
    const Point2 &a = poly.vertices[i], &b = poly.vertices[(i + 1) % n];
    return std::atan2(b.y_m - a.y_m, b.x_m - a.x_m) - out * M_PI / 2.0;
  };
  plot::Series s{{}, {}, colour, label, plot::LineStyle::kDashed, 1.2};
  for (std::size_t i = 0; i <= n; ++i) {
    const std::size_t k = i % n;
    const Point2& v = poly.vertices[k];
    const double from = normal_angle((k + n - 1) % n);
    double sweep = std::remainder(normal_angle(k) - from, 2.0 * M_PI);
    if (sweep * out < 0) sweep = 0.0;  // reflex vertex: no arc
    for (int j = 0; j <= kCornerPoints; ++j) {
      const double a = from + sweep * j / kCornerPoints;
      s.x.push_back(v.x_m + d * std::cos(a));
      s.y.push_back(v.y_m + d * std::sin(a));
    }
  }
  return s;
}

plot::Series polyline(const std::vector<Point2>& points, const plot::Rgb& colour, const std::string& label,
                      plot::LineStyle style, double width) {
  plot::Series s{{}, {}, colour, label, style, width};
  for (const Point2& p : points) {
    s.x.push_back(p.x_m);
    s.y.push_back(p.y_m);
  }
  return s;
}

}  // namespace

void add_route_layers(const PlanRoute& route, plot::Panel* panel) {
  const ObstacleMap& map = route.request.map;
  const double d = route.result.required_distance_m;
  const double r = route.request.footprint_radius_m;
  std::vector<plot::Series> layers;
  const std::string clearance = "footprint + clearance";
  layers.push_back(polyline({{map.x_min_m, map.y_min_m},
                             {map.x_max_m, map.y_min_m},
                             {map.x_max_m, map.y_max_m},
                             {map.x_min_m, map.y_max_m},
                             {map.x_min_m, map.y_min_m}},
                            plot::colour::kBlack, "obstacle", plot::LineStyle::kSolid, 2.5));
  layers.push_back(polyline({{map.x_min_m + d, map.y_min_m + d},
                             {map.x_max_m - d, map.y_min_m + d},
                             {map.x_max_m - d, map.y_max_m - d},
                             {map.x_min_m + d, map.y_max_m - d},
                             {map.x_min_m + d, map.y_min_m + d}},
                            plot::colour::kVermillion, clearance, plot::LineStyle::kDashed, 1.2));
  for (const CircleObstacle& c : map.circles) {
    layers.push_back(
        circle_series(c.x_m, c.y_m, c.radius_m, plot::colour::kBlack, "obstacle", plot::LineStyle::kSolid, 2.5));
    layers.push_back(circle_series(c.x_m, c.y_m, c.radius_m + d, plot::colour::kVermillion, clearance,
                                   plot::LineStyle::kDashed, 1.2));
  }
  for (const PolygonObstacle& poly : map.polygons) {
    std::vector<Point2> closed = poly.vertices;
    closed.push_back(poly.vertices.front());
    layers.push_back(polyline(closed, plot::colour::kBlack, "obstacle", plot::LineStyle::kSolid, 2.5));
    if (d > 0) layers.push_back(offset_polygon(poly, d, plot::colour::kVermillion, clearance));
  }
  for (const Pose2& p : {route.request.start, route.request.goal}) {
    if (r > 0)
      layers.push_back(
          circle_series(p.x_m, p.y_m, r, plot::colour::kGreen, "footprint", plot::LineStyle::kDotted, 1.2));
  }
  layers.push_back(polyline(route.result.raw_route, plot::colour::kGrey, "OMPL route", plot::LineStyle::kSolid, 1.0));
  const char* label =
      route.result.stats.tangent_route ? "tangent route (shortest among the circles)" : "simplified route";
  layers.push_back(polyline(route.result.route, plot::colour::kSky, label, plot::LineStyle::kDashed, 1.5));
  panel->series.insert(panel->series.begin(), layers.begin(), layers.end());
}

}  // namespace huygens
