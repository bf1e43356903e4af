#pragma once
// The geometry of a route (private to planner/, no OMPL here): exact clearance of a straight motion, the greedy
// shortcut of a polyline, and the conversion of a polyline into a CompositePath with fillets and turns in place
// (route_planner.hpp, steps 2 and 3).
#include <optional>
#include <vector>

#include "huygens/model/limits.hpp"
#include "huygens/planner/composite_path.hpp"
#include "huygens/planner/obstacle_map.hpp"
#include "huygens/planner/path_length_bound.hpp"
#include "huygens/planner/route_planner.hpp"

namespace huygens::route {

/// Euclidean distance from p to the closed segment ab (to a when a = b).
double point_segment_distance(const Point2& p, const Point2& a, const Point2& b);

/// Smallest signed distance from the segment ab to every obstacle and wall, exact: a circle's is the distance from
/// its centre to the segment minus its radius; a polygon's is the smallest distance between the segment and an edge,
/// or <= 0 when the segment crosses an edge or lies inside; the walls' is the smaller at the two ends (the distance
/// to the walls is concave inside the bounds). Negative or zero values only say "in contact", not how deep.
double segment_clearance(const ObstacleMap& map, const Point2& a, const Point2& b);

/// `path` (shortest_path_among_circles with the circles inflated by inflate_m) as a polyline from its start to its
/// goal that never enters the inflated circles: each arc, from where the path reaches a circle to where it leaves,
/// becomes the circumscribed polygon of ceil(|turn| / max_piece_rad) equal pieces, whose edges touch the circle at
/// the pieces' ends, so the first and the last edge continue the path's straight segments (an arc however small is
/// one piece: its corner is where the two tangent lines meet). Only an arc below kMinArcTurnRad is left out: its two
/// segments then cut into the inflated circle by at most kMinArcTurnRad times half the longer of them (< 1e-8 m on
/// a 20 m map). Every vertex is a corner of at most max_piece_rad; the polyline is longer than the path by at most
/// the inflated radius * (2 tan(step / 2) - step) per piece of `step`. Empty when `path` has no nodes.
inline constexpr double kMinArcTurnRad = 1e-9;
std::vector<Point2> circumscribed_polyline(const ObstacleMap& map, const CirclePath& path, double inflate_m,
                                           double max_piece_rad);

/// The greedy shortcut: from each kept vertex, the farthest later vertex whose segment keeps `threshold_m`
/// (segment_clearance). Deterministic; keeps the first and the last vertex.
std::vector<Point2> shortcut(const ObstacleMap& map, const std::vector<Point2>& polyline, double threshold_m);

/// Fillet of a corner of deflection `deflection_rad` (|.| in (0, pi)) at curvature kappa_per_m (> 0): two clothoids of
/// sharpness given by path_builder's rule (shortened when the deflection is too small for them and an arc), the arc
/// between them. Pieces start at heading 0 at the origin; tangent_length_m is where they leave / join the lines.
struct Fillet {
  std::vector<PieceDesc> pieces;
  double clothoid_length_m = 0.0;
  double arc_length_m = 0.0;
  double tangent_length_m = 0.0;
  bool rule_sized = false;  ///< the clothoids have the rule's length (not shortened)
};
Fillet make_fillet(double deflection_rad, double kappa_per_m, const Limits& limits);

/// The curvature of the widest fillet the rule allows for this deflection: omega_max / v_max, or less for a small
/// deflection (then the two clothoids meet without an arc).
double widest_fillet_curvature(double deflection_rad, const Limits& limits);

struct ConvertedRoute {
  CompositePath path;
  std::vector<RouteCorner> corners;
};

/// The polyline (>= 1 vertex; consecutive vertices distinct) from `start_heading_rad` as a CompositePath: a turn in
/// place onto the first leg, each corner a fillet (when `fillets` and one fits the legs and keeps `required_m` by
/// check_curve_clearance) or a stop with a turn in place, and at the end a turn in place onto `end_heading_rad` (the
/// shortest, so the end heading equals it modulo 2 pi) when given.
ConvertedRoute polyline_to_path(const ObstacleMap& map, const std::vector<Point2>& polyline, double start_heading_rad,
                                std::optional<double> end_heading_rad, const Limits& limits, double required_m,
                                bool fillets);

/// Heading wrapped to (-pi, pi].
double wrap_angle(double a_rad);

}  // namespace huygens::route
