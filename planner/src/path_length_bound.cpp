#include "huygens/planner/path_length_bound.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "route_geometry.hpp"

namespace huygens {
namespace {

/// A segment or a point this close to a disc's boundary [m], and an arc this close to a disc (in the cosine and
/// angle of its test), still counts as free: it errs toward a shorter result, so the bound stays a bound.
constexpr double kTouchTol = 1e-9;

struct Disc {
  double x, y, r;
};

struct Graph {
  std::vector<Point2> nodes;
  std::vector<int> disc;      ///< the disc a node lies on, -1 for the start and the goal
  std::vector<double> angle;  ///< its angle on that disc
  struct Edge {
    int to;
    double length;
    double turn;  ///< an arc's signed angle from this node to `to` (counter-clockwise > 0); 0 for a segment
  };
  std::vector<std::vector<Edge>> edges;

  int add(const Point2& p, int d, double a) {
    nodes.push_back(p);
    disc.push_back(d);
    angle.push_back(a);
    edges.emplace_back();
    return static_cast<int>(nodes.size()) - 1;
  }
  void link(int a, int b, double w, double turn = 0.0) {
    edges[static_cast<std::size_t>(a)].push_back({b, w, turn});
    edges[static_cast<std::size_t>(b)].push_back({a, w, -turn});
  }
};

bool segment_free(const std::vector<Disc>& discs, const Point2& a, const Point2& b) {
  return std::none_of(discs.begin(), discs.end(), [&](const Disc& d) {
    return route::point_segment_distance({d.x, d.y}, a, b) < d.r - kTouchTol;
  });
}

Point2 on_disc(const Disc& d, double a) { return {d.x + d.r * std::cos(a), d.y + d.r * std::sin(a)}; }

/// The arc of disc i from angle a0 counter-clockwise by da is clear of every other disc. Circle i lies inside disc o
/// where |c_i + r_i u(phi) - c_o| < r_o, i.e. cos(phi - psi) > k = (D^2 + r_i^2 - r_o^2) / (2 D r_i) (D, psi the
/// distance and direction from c_i to c_o): an open interval of half-width acos(k) around psi, tested against the arc.
bool arc_free(const std::vector<Disc>& discs, std::size_t i, double a0, double da) {
  const Disc& c = discs[i];
  for (std::size_t o = 0; o < discs.size(); ++o) {
    if (o == i) continue;
    const double D = std::hypot(discs[o].x - c.x, discs[o].y - c.y);
    if (D == 0.0) {
      if (discs[o].r > c.r + kTouchTol) return false;  // concentric and larger: the whole circle is inside
      continue;
    }
    const double k = (D * D + c.r * c.r - discs[o].r * discs[o].r) / (2.0 * D * c.r);
    if (k >= 1.0 - kTouchTol) continue;  // never inside (or touching)
    if (k <= -1.0) return false;         // the whole circle is inside disc o
    const double w = std::acos(k), psi = std::atan2(discs[o].y - c.y, discs[o].x - c.x);
    const double start = std::fmod(std::fmod(psi - w - a0, 2.0 * M_PI) + 2.0 * M_PI, 2.0 * M_PI);
    if (start < da - kTouchTol || start + 2.0 * w > 2.0 * M_PI + kTouchTol) return false;
  }
  return true;
}

/// The two tangents from point node p to disc i, where free.
void point_tangents(const std::vector<Disc>& discs, int p, std::size_t i, Graph* g) {
  const Disc& d = discs[i];
  const Point2 q = g->nodes[static_cast<std::size_t>(p)];
  const double dist = std::hypot(q.x_m - d.x, q.y_m - d.y);
  if (dist < d.r - kTouchTol) return;
  // A point on the circle (within the tolerance) is its own tangent point: both tangents meet there, so the arcs
  // from it along the circle are in the graph.
  const double base = std::atan2(q.y_m - d.y, q.x_m - d.x), off = std::acos(std::min(1.0, d.r / dist));
  for (const double a : {base - off, base + off}) {
    const Point2 t = on_disc(d, a);
    if (segment_free(discs, q, t)) {
      g->link(p, g->add(t, static_cast<int>(i), a), std::hypot(t.x_m - q.x_m, t.y_m - q.y_m));
    }
  }
}

/// The (up to) four bitangents of discs i and j, where free: outer ones (normal angle base +- acos((ri - rj) / d))
/// and inner ones (base +- acos((ri + rj) / d), opposite normals).
void disc_tangents(const std::vector<Disc>& discs, std::size_t i, std::size_t j, Graph* g) {
  const Disc &a = discs[i], &b = discs[j];
  const double d = std::hypot(b.x - a.x, b.y - a.y), base = std::atan2(b.y - a.y, b.x - a.x);
  for (const bool inner : {false, true}) {
    const double k = (inner ? a.r + b.r : a.r - b.r) / d;
    if (!(std::abs(k) <= 1.0 + kTouchTol)) continue;  // touching discs keep their contact point
    for (const double s : {-1.0, 1.0}) {
      const double na = base + s * std::acos(std::clamp(k, -1.0, 1.0)), nb = inner ? na + M_PI : na;
      const Point2 p = on_disc(a, na), q = on_disc(b, nb);
      if (segment_free(discs, p, q)) {
        g->link(g->add(p, static_cast<int>(i), na), g->add(q, static_cast<int>(j), nb),
                std::hypot(q.x_m - p.x_m, q.y_m - p.y_m));
      }
    }
  }
}

}  // namespace

CirclePath shortest_path_among_circles(const ObstacleMap& map, double required_m, const Point2& from,
                                       const Point2& to) {
  CirclePath result;
  PathLengthBound& out = result.bound;
  if (static_cast<int>(map.circles.size()) > kMaxBoundCircles) {
    out.skipped = true;
    return result;
  }
  std::vector<Disc> discs;
  for (const CircleObstacle& c : map.circles) discs.push_back({c.x_m, c.y_m, c.radius_m + required_m});
  for (const Disc& d : discs) {
    if (std::hypot(from.x_m - d.x, from.y_m - d.y) < d.r - kTouchTol ||
        std::hypot(to.x_m - d.x, to.y_m - d.y) < d.r - kTouchTol) {
      return result;
    }
  }
  Graph g;
  const int s = g.add(from, -1, 0.0), t = g.add(to, -1, 0.0);
  if (segment_free(discs, from, to)) g.link(s, t, std::hypot(to.x_m - from.x_m, to.y_m - from.y_m));
  for (std::size_t i = 0; i < discs.size(); ++i) {
    point_tangents(discs, s, i, &g);
    point_tangents(discs, t, i, &g);
    for (std::size_t j = i + 1; j < discs.size(); ++j) disc_tangents(discs, i, j, &g);
  }
  // Arcs between consecutive tangent points around each disc (a longer arc is a chain of these).
  for (std::size_t i = 0; i < discs.size(); ++i) {
    std::vector<std::pair<double, int>> around;
    for (std::size_t n = 0; n < g.nodes.size(); ++n) {
      if (g.disc[n] == static_cast<int>(i)) {
        around.push_back({std::remainder(g.angle[n], 2.0 * M_PI), static_cast<int>(n)});
      }
    }
    std::sort(around.begin(), around.end());
    for (std::size_t k = 0; k < around.size() && around.size() > 1; ++k) {
      const auto& [a0, n0] = around[k];
      const auto& [a1, n1] = around[(k + 1) % around.size()];
      const double da = k + 1 < around.size() ? a1 - a0 : a1 - a0 + 2.0 * M_PI;
      if (arc_free(discs, i, a0, da)) g.link(n0, n1, da * discs[i].r, da);
    }
  }
  std::vector<double> dist(g.nodes.size(), std::numeric_limits<double>::infinity());
  std::vector<int> previous(g.nodes.size(), -1);
  std::vector<double> previous_turn(g.nodes.size(), 0.0);  // of the edge that reached the node
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[static_cast<std::size_t>(s)] = 0.0;
  queue.push({0.0, s});
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[static_cast<std::size_t>(u)]) continue;
    for (const Graph::Edge& e : g.edges[static_cast<std::size_t>(u)]) {
      const auto v = static_cast<std::size_t>(e.to);
      if (d + e.length < dist[v]) {
        dist[v] = d + e.length;
        previous[v] = u;
        previous_turn[v] = e.turn;
        queue.push({dist[v], e.to});
      }
    }
  }
  out.graph_nodes = static_cast<int>(g.nodes.size());
  out.reachable = std::isfinite(dist[static_cast<std::size_t>(t)]);
  out.length_m = dist[static_cast<std::size_t>(t)];
  if (!out.reachable) return result;
  for (int n = t; n >= 0; n = previous[static_cast<std::size_t>(n)]) {
    const auto k = static_cast<std::size_t>(n);
    result.nodes.push_back({g.nodes[k], g.disc[k], g.angle[k], previous_turn[k]});  // the turn into the node
  }
  std::reverse(result.nodes.begin(), result.nodes.end());
  // Each node's turn is that of the edge into it: shift it to the node the edge leaves (the last node has none).
  for (std::size_t k = 0; k + 1 < result.nodes.size(); ++k) result.nodes[k].turn_rad = result.nodes[k + 1].turn_rad;
  result.nodes.back().turn_rad = 0.0;
  return result;
}

PathLengthBound shortest_path_bound(const ObstacleMap& map, double required_m, const Point2& from, const Point2& to) {
  return shortest_path_among_circles(map, required_m, from, to).bound;
}

double min_rest_to_rest_duration(double length_m, const Limits& limits) {
  const double v = limits.v_max_mps, a = limits.a_max_mps2;
  if (length_m >= v * v / a) return length_m / v + v / a;  // accelerate to v_max, cruise, brake
  return 2.0 * std::sqrt(length_m / a);                    // triangular: v_max never reached
}

}  // namespace huygens
