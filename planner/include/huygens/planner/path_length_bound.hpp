#pragma once
// Lower bounds that say how far a route or a trajectory can still be improved on a map.
//
// shortest_path_bound(): the length of the shortest path of the robot's centre between two points that avoids the
// map's circles inflated by the required distance (footprint + clearance). Polygons and walls are left out, and
// leaving obstacles out can only make the shortest path shorter, so the result is a lower bound on the length of
// every collision-free path (the exact shortest length when the map has only circles and the walls are not in
// the way). It is found exactly, by Dijkstra on the tangent graph: a shortest path among discs consists of straight
// segments tangent to the discs and arcs of their boundaries (it never touches a point where two discs meet: free
// space has an angle below pi there), so its nodes are the start, the goal and the tangent points of the free
// segments between them and the discs, and its edges those segments and the free arcs between consecutive
// tangent points of a circle. Segments and arcs are tested exactly (a segment against each disc's centre distance,
// an arc against the angular interval of its circle inside each other disc), with a tolerance of 1e-9 (m for
// distances, the arc test's cosine and angle) that counts touching as free: it can only make the result shorter, so
// the bound stays a bound. A start or goal on a circle's boundary is its own tangent point.
// Cost: O(n^3) in the number n of circles (4 n^2 candidate bitangents, each tested against n discs): 0.7 ms on
// map_circles (25), 2.8 / 15 / 58 ms CPU on random fields of 25 / 50 / 100 circles (bench_route,
// BM_ShortestPathBound*); above kMaxBoundCircles it is not computed.
//
// min_rest_to_rest_duration(): the least duration of a motion from rest to rest that covers `length_m` with
// |v| <= v_max and |dv/dt| <= a_max (the bang-coast-bang profile). With the bound above it bounds the duration of
// every trajectory between the two points on the map from below, whatever its path.
#include <vector>

#include "huygens/model/limits.hpp"
#include "huygens/planner/obstacle_map.hpp"

namespace huygens {

/// More circles than this: shortest_path_bound() returns `skipped` instead of spending seconds (it runs after every
/// route search, outside the search's time budget).
inline constexpr int kMaxBoundCircles = 100;

struct PathLengthBound {
  bool skipped = false;    ///< the map has more than kMaxBoundCircles circles: nothing computed
  bool reachable = false;  ///< false when the start or the goal lies within the required distance of a circle, or
                           ///< the inflated circles separate them
  double length_m = 0.0;   ///< the bound (when reachable)
  int graph_nodes = 0;     ///< tangent-graph size, for the record
};

PathLengthBound shortest_path_bound(const ObstacleMap& map, double required_m, const Point2& from, const Point2& to);

/// A node of that shortest path: the start or the goal (circle -1), or a tangent point on map.circles[circle] at
/// `angle_rad` about its centre. From a node the path runs straight to the next one, or, when `turn_rad` != 0, along
/// the inflated circle by that signed angle (counter-clockwise > 0) to the next node, on the same circle.
struct CirclePathNode {
  Point2 point;
  int circle = -1;
  double angle_rad = 0.0;
  double turn_rad = 0.0;
};

/// The bound and the path that attains it (empty unless bound.reachable), start to goal.
struct CirclePath {
  PathLengthBound bound;
  std::vector<CirclePathNode> nodes;
};

CirclePath shortest_path_among_circles(const ObstacleMap& map, double required_m, const Point2& from, const Point2& to);

double min_rest_to_rest_duration(double length_m, const Limits& limits);

}  // namespace huygens
