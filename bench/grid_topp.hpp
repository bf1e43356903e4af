#pragma once
// "The widely used grid-based method" of issue 3, in its plain textbook form, for comparison only: N points
// spread uniformly over the whole path, u = v^2 at the points, constant acceleration a_i = (u_{i+1} - u_i)/(2h)
// between them, a backward pass (controllable caps) then a greedy forward pass. It knows only
//   v <= v_max and v <= omega_max/|kappa|   at the points (the omega limit is not checked between them),
//   |a_i| <= a_max                           on each interval,
//   |kappa_i' u_i + kappa_i a_i| <= alpha_max at the left point of each interval (kappa' sampled there),
// plus the pointwise MVC of the alpha and a bands, (alpha_max + a_max |kappa|)/|kappa'|. Curvature jumps
// between points are invisible to it, and it has no turns in place (run it on paths without them).
// The discretisation (u_{i+1} = u_i + 2 h a_i, constraints collocated at the points, controllable sets
// backward, greedy forward) is that of TOPP-RA: H. Pham, Q.-C. Pham, "A new approach to time-optimal path
// parameterization based on reachability analysis", IEEE Trans. Robotics 34(3), 645-659, 2018.
// evaluate_dense() measures what its motion really does between the points.
#include <algorithm>
#include <cmath>
#include <vector>

#include "huygens/model/limits.hpp"
#include "huygens/planner/composite_path.hpp"
#include "support/profile_grids.hpp"

namespace huygens::bench {

struct TextbookGrid {
  double h_m = 0.0;
  std::vector<double> kappa, dkappa;  ///< per point: curvature and its derivative, sampled from the path
  std::vector<double> u;              ///< per point: the solution v^2 (filled by textbook_time)
};

/// Index of the curve piece that holds arc length s (the later one at a boundary); turns are skipped.
inline std::size_t piece_at(const CompositePath& path, double s, std::size_t from) {
  const auto& pieces = path.pieces();
  std::size_t i = from;
  while (i + 1 < pieces.size() && (pieces[i].kind == PieceKind::kTurn || s >= pieces[i].s0_m + pieces[i].length_m)) ++i;
  return i;
}

inline void sample_textbook_grid(const CompositePath& path, int points, TextbookGrid& g) {
  g.h_m = path.length() / (points - 1);
  g.kappa.resize(points);
  g.dkappa.resize(points);
  std::size_t piece = 0;
  for (int i = 0; i < points; ++i) {
    const double s = std::min(i * g.h_m, path.length());
    piece = piece_at(path, s, piece);
    const PathPiece& p = path.pieces()[piece];
    g.kappa[i] = p.kappa_at(s - p.s0_m);
    g.dkappa[i] = p.sigma_per_m2;
  }
}

/// The constraints of interval i on (p, q) = (u_i, u_{i+1}): |a_i| <= a_max, and |alpha| <= alpha_max at
/// point i, alpha_i = kappa_i' p + kappa_i (q - p)/(2h).
inline testing::Lines textbook_lines(const TextbookGrid& g, std::size_t i, const Limits& l) {
  const double cq = g.kappa[i] / (2 * g.h_m), cp = g.dkappa[i] - cq;
  testing::Lines L;
  L.add(-1.0, 1.0, 2 * l.a_max_mps2 * g.h_m);
  L.add(1.0, -1.0, 2 * l.a_max_mps2 * g.h_m);
  L.add(cp, cq, l.alpha_max_radps2);
  L.add(-cp, -cq, l.alpha_max_radps2);
  return L;
}

/// Minimum time on the grid; leaves the solution in g.u.
inline double textbook_time(TextbookGrid& g, const Limits& l) {
  const std::size_t n = g.kappa.size();
  const double a = l.a_max_mps2;
  g.u.assign(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {  // MVC at the points; rest at both ends
    const double k = std::abs(g.kappa[i]), ks = std::abs(g.dkappa[i]);
    double m = l.v_max_mps * l.v_max_mps;
    if (k > 0.0) m = std::min(m, l.omega_max_radps * l.omega_max_radps / (k * k));
    if (ks > 0.0) m = std::min(m, (l.alpha_max_radps2 + a * k) / ks);
    g.u[i] = m;
  }
  for (std::size_t i = n - 1; i-- > 0;)  // backward: the largest u_i from which u_{i+1} is reachable
    g.u[i] = std::max(0.0, testing::max_controllable_p(textbook_lines(g, i, l), g.u[i + 1], g.u[i]));
  double t = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {  // forward: the greedy largest u_{i+1}
    g.u[i + 1] = std::max(0.0, testing::max_reachable_q(textbook_lines(g, i, l), g.u[i], g.u[i + 1]));
    t += 2 * g.h_m / (std::sqrt(g.u[i]) + std::sqrt(g.u[i + 1]));
  }
  return t;
}

/// What the grid motion really does: its worst |omega| and |alpha| relative to the limits on a dense
/// evaluation between the points (`per_interval` points each, plus every piece boundary), and the largest
/// step of omega at a curvature jump (an instantaneous change: unbounded alpha).
struct DenseExcess {
  double omega_ratio = 0.0, alpha_ratio = 0.0, omega_step_radps = 0.0;
};

inline DenseExcess evaluate_dense(const CompositePath& path, const TextbookGrid& g, const Limits& l, int per_interval) {
  DenseExcess e;
  const auto& pieces = path.pieces();
  std::size_t piece = 0;
  auto visit = [&](std::size_t i, double s0, double s, const PathPiece& p) {
    const double x = std::clamp(s - s0, 0.0, g.h_m), a = (g.u[i + 1] - g.u[i]) / (2 * g.h_m);
    const double u = std::max(0.0, g.u[i] + 2 * a * x), k = p.kappa_at(std::clamp(s - p.s0_m, 0.0, p.length_m));
    e.omega_ratio = std::max(e.omega_ratio, std::abs(k) * std::sqrt(u) / l.omega_max_radps);
    e.alpha_ratio = std::max(e.alpha_ratio, std::abs(p.sigma_per_m2 * u + k * a) / l.alpha_max_radps2);
  };
  for (std::size_t i = 0; i + 1 < g.kappa.size(); ++i) {
    const double s0 = static_cast<double>(i) * g.h_m, s1 = s0 + g.h_m;
    const std::size_t first = piece_at(path, s0, piece);
    for (int j = 0; j <= per_interval; ++j) {
      const double s = s0 + g.h_m * j / per_interval;
      piece = piece_at(path, std::min(s, path.length()), piece);
      visit(i, s0, s, pieces[piece]);
    }
    // Piece boundaries inside the interval: both sides, and the omega step if the curvature jumps.
    for (std::size_t q = first; q + 1 < pieces.size() && pieces[q].s0_m + pieces[q].length_m < s1; ++q) {
      const double sb = pieces[q].s0_m + pieces[q].length_m;
      if (sb <= s0 || pieces[q + 1].kind == PieceKind::kTurn) continue;
      visit(i, s0, sb, pieces[q]);
      visit(i, s0, sb, pieces[q + 1]);
      const double u = g.u[i] + (g.u[i + 1] - g.u[i]) * (sb - s0) / g.h_m;
      const double jump = std::abs(pieces[q + 1].kappa0_per_m - pieces[q].kappa1());
      e.omega_step_radps = std::max(e.omega_step_radps, jump * std::sqrt(u));
    }
  }
  return e;
}

}  // namespace huygens::bench
