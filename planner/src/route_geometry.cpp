#include "route_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "huygens/model/tolerances.hpp"
#include "huygens/planner/path_builder.hpp"

namespace huygens::route {
namespace {

constexpr int kFilletTries = 8;                 ///< fillet curvatures tried per corner: the widest, then doubled
constexpr double kClearanceSeedStepM = 0.02;    ///< check_curve_clearance's first sampling step along s [m]
constexpr double kClearanceResolutionM = 1e-6;  ///< ... and the shortest interval it bisects to [m]

}  // namespace

double point_segment_distance(const Point2& p, const Point2& a, const Point2& b) {
  const double ex = b.x_m - a.x_m, ey = b.y_m - a.y_m;
  const double len2 = ex * ex + ey * ey;
  double t = len2 > 0 ? ((p.x_m - a.x_m) * ex + (p.y_m - a.y_m) * ey) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x_m - (a.x_m + t * ex), p.y_m - (a.y_m + t * ey));
}

namespace {

double cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x_m - o.x_m) * (b.y_m - o.y_m) - (a.y_m - o.y_m) * (b.x_m - o.x_m);
}

/// Closed segments ab and cd share a point (conservative on collinear touching: counted as crossing).
bool segments_meet(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  // Touching or collinear cases: the distance between them is 0 then, which the caller's point-segment
  // distances also find; nothing more to decide here.
  return false;
}

double polygon_segment_clearance(const ObstacleMap& map, int index, const Point2& a, const Point2& b) {
  const PolygonObstacle& poly = map.polygons[static_cast<std::size_t>(index) - map.circles.size()];
  const MapDistance at_a = obstacle_distance(map, index, a);
  if (at_a.distance_m <= 0.0) return at_a.distance_m;
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = poly.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& c = poly.vertices[i];
    const Point2& d = poly.vertices[(i + 1) % n];
    if (segments_meet(a, b, c, d)) return 0.0;
    best = std::min({best, point_segment_distance(a, c, d), point_segment_distance(b, c, d),
                     point_segment_distance(c, a, b), point_segment_distance(d, a, b)});
  }
  return best;  // a outside and no edge crossed: the whole segment is outside
}

Point2 position(const Pose2& p) { return {p.x_m, p.y_m}; }

}  // namespace

double wrap_angle(double a_rad) {
  const double w = std::remainder(a_rad, 2.0 * M_PI);  // [-pi, pi]
  return w <= -M_PI ? w + 2.0 * M_PI : w;
}

double segment_clearance(const ObstacleMap& map, const Point2& a, const Point2& b) {
  double best = std::min(walls_distance(map, a).distance_m, walls_distance(map, b).distance_m);
  for (std::size_t i = 0; i < map.circles.size(); ++i) {
    const CircleObstacle& c = map.circles[i];
    best = std::min(best, point_segment_distance({c.x_m, c.y_m}, a, b) - c.radius_m);
  }
  for (int i = static_cast<int>(map.circles.size()); i < map.obstacle_count(); ++i) {
    best = std::min(best, polygon_segment_clearance(map, i, a, b));
  }
  return best;
}

std::vector<Point2> circumscribed_polyline(const ObstacleMap& map, const CirclePath& path, double inflate_m,
                                           double max_piece_rad) {
  const std::vector<CirclePathNode>& nodes = path.nodes;
  if (nodes.empty()) return {};
  std::vector<Point2> out{nodes.front().point};
  for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
    if (nodes[k].turn_rad == 0.0) continue;  // straight on to the next node
    const CirclePathNode& from = nodes[k];   // where the path reaches the circle
    double turn = from.turn_rad;             // consecutive arcs of one circle are one arc
    while (k + 2 < nodes.size() && nodes[k + 1].turn_rad != 0.0 && nodes[k + 1].circle == from.circle) {
      turn += nodes[++k].turn_rad;
    }
    if (std::abs(turn) < kMinArcTurnRad) continue;
    const CircleObstacle& c = map.circles[static_cast<std::size_t>(from.circle)];
    const int pieces = static_cast<int>(std::ceil(std::abs(turn) / max_piece_rad));
    const double step = turn / pieces, reach = (c.radius_m + inflate_m) / std::cos(0.5 * step);
    for (int p = 0; p < pieces; ++p) {
      const double a = from.angle_rad + (p + 0.5) * step;
      out.push_back({c.x_m + reach * std::cos(a), c.y_m + reach * std::sin(a)});
    }
  }
  out.push_back(nodes.back().point);
  return out;
}

std::vector<Point2> shortcut(const ObstacleMap& map, const std::vector<Point2>& polyline, double threshold_m) {
  if (polyline.size() <= 2) return polyline;
  std::vector<Point2> out{polyline.front()};
  std::size_t i = 0;
  while (i + 1 < polyline.size()) {
    std::size_t j = polyline.size() - 1;
    while (j > i + 1 && segment_clearance(map, polyline[i], polyline[j]) < threshold_m) --j;
    out.push_back(polyline[j]);
    i = j;
  }
  return out;
}

double widest_fillet_curvature(double deflection_rad, const Limits& limits) {
  // Two rule-sized clothoids from 0 to kappa <= omega_max / v_max turn by kappa^2 v_max^2 / alpha_max in all: the
  // deflection itself when it is smaller than omega_max^2 / alpha_max.
  return std::min(limits.omega_max_radps, std::sqrt(limits.alpha_max_radps2 * std::abs(deflection_rad))) /
         limits.v_max_mps;
}

Fillet make_fillet(double deflection_rad, double kappa_per_m, const Limits& limits) {
  const double turn = std::abs(deflection_rad), sign = deflection_rad > 0 ? 1.0 : -1.0;
  // path_builder's transition rule (path_builder.hpp): |sigma| = alpha_max / v*^2, v* = min(v_max, omega_max/kappa).
  const double rule_length = transition_length_m(0.0, kappa_per_m, limits);
  Fillet f;
  f.clothoid_length_m = std::min(rule_length, turn / kappa_per_m);  // the two clothoids turn by kappa L <= turn
  f.rule_sized = f.clothoid_length_m == rule_length;
  f.arc_length_m = std::max(0.0, (turn - kappa_per_m * f.clothoid_length_m) / kappa_per_m);
  const double k = sign * kappa_per_m, sigma = k / f.clothoid_length_m;
  PieceDesc in, arc, out;
  in.role = out.role = PieceRole::kTransition;
  in.length_m = out.length_m = f.clothoid_length_m;
  in.sigma_per_m2 = sigma;
  out.kappa0_per_m = k;
  out.sigma_per_m2 = -sigma;
  arc.length_m = f.arc_length_m;
  arc.kappa0_per_m = k;
  f.pieces = {in, arc, out};
  // Corner of the two tangent lines: y = 0 and the line through the end along the deflection (symmetric fillet).
  const Pose2 end = CompositePath({}, f.pieces).end_pose();
  f.tangent_length_m = std::abs(end.y_m / std::sin(turn));
  return f;
}

ConvertedRoute polyline_to_path(const ObstacleMap& map, const std::vector<Point2>& polyline, double start_heading_rad,
                                std::optional<double> end_heading_rad, const Limits& limits, double required_m,
                                bool fillets) {
  ConvertedRoute out;
  const std::size_t legs = polyline.size() - 1;
  std::vector<double> heading(legs), length(legs), used_at_start(legs, 0.0), used_at_end(legs, 0.0);
  for (std::size_t k = 0; k < legs; ++k) {
    const double dx = polyline[k + 1].x_m - polyline[k].x_m, dy = polyline[k + 1].y_m - polyline[k].y_m;
    heading[k] = std::atan2(dy, dx);
    length[k] = std::hypot(dx, dy);
  }
  // Corners first (each needs the legs on both sides), then the pieces in order.
  std::vector<Fillet> chosen(legs);
  std::vector<bool> has_fillet(legs, false);  // index k: the corner at the start of leg k (k >= 1)
  double h = start_heading_rad;               // unwrapped heading of the path so far
  std::vector<double> deflection(legs, 0.0);
  for (std::size_t k = 1; k < legs; ++k) {
    deflection[k] = wrap_angle(heading[k] - heading[k - 1]);
    RouteCorner corner;
    corner.vertex = polyline[k];
    corner.deflection_rad = deflection[k];
    const double turn = std::abs(deflection[k]);
    if (fillets && turn > tol::kAngleEps && turn < M_PI) {
      const double room_in = length[k - 1] - used_at_start[k - 1];
      const double room_out = k + 1 < legs ? 0.5 * length[k] : length[k];  // half the next leg for the next corner
      double kappa = widest_fillet_curvature(deflection[k], limits);
      for (int attempt = 0; attempt < kFilletTries && !has_fillet[k]; ++attempt, kappa *= 2.0) {
        const Fillet f = make_fillet(deflection[k], kappa, limits);
        if (f.tangent_length_m > room_in || f.tangent_length_m > room_out) continue;
        // The fillet in place: from the point of leg k-1 at tangent_length before the vertex.
        const double dir = heading[k - 1];
        const Pose2 at{polyline[k].x_m - f.tangent_length_m * std::cos(dir),
                       polyline[k].y_m - f.tangent_length_m * std::sin(dir), dir};
        const CompositePath placed(at, f.pieces);
        const ClearanceCheck check = check_curve_clearance(
            map, [&](double s) { return position(placed.eval(s).pose); }, 0.0, placed.length(), 1.0, required_m,
            kClearanceSeedStepM, kClearanceResolutionM);
        if (!check.ok) continue;
        chosen[k] = f;
        has_fillet[k] = true;
        used_at_end[k - 1] = used_at_start[k] = f.tangent_length_m;
        corner.fillet = true;
        corner.kappa_per_m = kappa;
        corner.clothoid_length_m = f.clothoid_length_m;
        corner.arc_length_m = f.arc_length_m;
        corner.tangent_length_m = f.tangent_length_m;
        corner.rule_sized = attempt == 0 && f.rule_sized;
      }
    }
    out.corners.push_back(corner);
  }
  std::vector<PieceDesc> pieces;
  auto add_turn = [&](double angle, int index) {
    PieceDesc t;
    t.kind = PieceKind::kTurn;
    t.turn_angle_rad = angle;
    t.segment_index = index;
    pieces.push_back(t);
    h += angle;
  };
  if (legs > 0) add_turn(wrap_angle(heading[0] - h), 0);
  for (std::size_t k = 0; k < legs; ++k) {
    if (k >= 1) {
      if (has_fillet[k]) {
        for (PieceDesc p : chosen[k].pieces) {
          p.segment_index = static_cast<int>(k);
          pieces.push_back(p);
        }
        h += deflection[k];
      } else {
        add_turn(deflection[k], static_cast<int>(k));
      }
    }
    PieceDesc line;
    line.segment_index = static_cast<int>(k);
    line.length_m = std::max(0.0, length[k] - used_at_start[k] - used_at_end[k]);
    pieces.push_back(line);
  }
  const Pose2 start{polyline.front().x_m, polyline.front().y_m, start_heading_rad};
  out.path = CompositePath(start, pieces);
  if (end_heading_rad) {  // onto the goal heading from the heading the pieces really reach
    add_turn(wrap_angle(*end_heading_rad - out.path.end_pose().theta_rad), static_cast<int>(legs));
    out.path = CompositePath(start, pieces);
  }
  return out;
}

}  // namespace huygens::route
