#pragma once
// Two independent grid computations of the minimum time along a composite path, used by the speed-profile
// property tests and by bench/ as the grid-based reference (header-only: the support library does not
// depend on the planner).
//  * relaxed_time: necessary conditions at the nodes only (MVC, |du| <= 2 a h, |d(kappa^2 u)| <= 2 alpha
//    int|kappa|), so its time is a lower bound on the optimum;
//  * conservative_time: u linear on each interval with every limit enforced on the whole interval, a
//    feasible motion, so its time is an upper bound.
// Both converge to the optimum as the grid is refined; neither uses the planner's profile code.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "huygens/model/limits.hpp"
#include "huygens/model/tolerances.hpp"
#include "huygens/planner/composite_path.hpp"

namespace huygens::testing {

/// Grid intervals over the curve pieces of a path; stops (u = 0) at curvature jumps and turns.
struct Grid {
  std::vector<double> h, ka, kb, sigma, absint;  ///< per interval: length, kappa at ends, kappa', int |kappa|
  std::vector<double> node_cap;                  ///< per node: 0 at a stop, else infinity
  double turn_time = 0.0;                        ///< closed-form time of the turns in place
};

inline double turn_time(double angle, const Limits& l) {
  const double th = std::abs(angle), w = l.omega_max_radps, al = l.alpha_max_radps2;
  return th >= w * w / al ? th / w + w / al : 2.0 * std::sqrt(th / al);
}

// Fills `g` (reusing its storage: the property test builds a thousand grids of 10^5 points).
inline void fill_grid(const CompositePath& path, const Limits& lim, int points, Grid& g) {
  for (auto* v : {&g.h, &g.ka, &g.kb, &g.sigma, &g.absint, &g.node_cap}) v->clear();
  g.turn_time = 0.0;
  g.node_cap.push_back(0.0);
  bool stop = false;
  double kprev = 0.0;
  // Turns in place of one sign in a row are one rotation from rest to rest (its closed-form time), not several.
  double turning = 0.0;
  const auto end_turn = [&] {
    if (turning != 0.0) g.turn_time += turn_time(turning, lim);
    turning = 0.0;
  };
  for (const PathPiece& p : path.pieces()) {
    if (p.kind == PieceKind::kTurn) {
      if (turning != 0.0 && (turning > 0.0) != (p.turn_angle_rad > 0.0)) end_turn();
      turning += p.turn_angle_rad;
      stop = true;
      continue;
    }
    end_turn();
    if (!g.h.empty() && (stop || std::abs(p.kappa0_per_m - kprev) > tol::kCurvatureEps)) g.node_cap.back() = 0.0;
    stop = false;
    const int n = std::max(2, static_cast<int>(std::lround(points * p.length_m / path.length())));
    const double h = p.length_m / n;
    for (int i = 0; i < n; ++i) {
      const double k0 = p.kappa_at(i * h), k1 = p.kappa_at((i + 1) * h);
      g.h.push_back(h);
      g.ka.push_back(k0);
      g.kb.push_back(k1);
      g.sigma.push_back(p.sigma_per_m2);
      // int |kappa| over the interval (kappa linear; split at its zero).
      g.absint.push_back(k0 * k1 >= 0 ? 0.5 * (std::abs(k0) + std::abs(k1)) * h
                                      : 0.5 * (k0 * k0 + k1 * k1) / std::abs(k1 - k0) * h);
      g.node_cap.push_back(std::numeric_limits<double>::infinity());
    }
    kprev = p.kappa1();
  }
  end_turn();
  g.node_cap.back() = 0.0;
}

inline Grid make_grid(const CompositePath& path, const Limits& lim, int points) {
  Grid g;
  fill_grid(path, lim, points, g);
  return g;
}

// Pointwise maximum-velocity bound at a point with curvature k and curvature rate sigma (necessary).
inline double point_mvc(double k, double sigma, const Limits& l) {
  double m = l.v_max_mps * l.v_max_mps;
  if (k != 0.0) m = std::min(m, l.omega_max_radps * l.omega_max_radps / (k * k));
  if (sigma != 0.0) m = std::min(m, (l.alpha_max_radps2 + l.a_max_mps2 * std::abs(k)) / std::abs(sigma));
  return m;
}

// int_0^X dx / sqrt(min(p + 2 a x, v2))
inline double ramp_time(double p, double a, double v2, double X) {
  if (X <= 0) return 0.0;
  const double xv = std::max(0.0, (v2 - p) / (2 * a));
  const double x1 = std::min(X, xv);
  return (std::sqrt(p + 2 * a * x1) - std::sqrt(p)) / a + (X - x1) / std::sqrt(v2);
}

/// Relaxed: necessary conditions at the nodes (MVC, |du| <= 2 a h, |d(kappa^2 u)| <= 2 alpha int|kappa|),
/// forward and backward; time of the tent envelope min(p + 2ax, q + 2a(h-x), v^2) >= u* between nodes.
inline double relaxed_time(const Grid& g, const Limits& l) {
  const std::size_t n = g.h.size();
  const double a = l.a_max_mps2, al = l.alpha_max_radps2, v2 = l.v_max_mps * l.v_max_mps;
  static thread_local std::vector<double> cap, F, B;
  cap.resize(n + 1);
  F.resize(n + 1);
  B.resize(n + 1);
  for (std::size_t i = 0; i <= n; ++i) {
    cap[i] = g.node_cap[i];
    if (i > 0) cap[i] = std::min(cap[i], point_mvc(std::abs(g.kb[i - 1]), g.sigma[i - 1], l));
    if (i < n) cap[i] = std::min(cap[i], point_mvc(std::abs(g.ka[i]), g.sigma[i], l));
  }
  F[0] = cap[0];
  for (std::size_t i = 0; i < n; ++i) {
    double q = std::min(cap[i + 1], F[i] + 2 * a * g.h[i]);
    if (g.kb[i] != 0.0) q = std::min(q, (g.ka[i] * g.ka[i] * F[i] + 2 * al * g.absint[i]) / (g.kb[i] * g.kb[i]));
    F[i + 1] = q;
  }
  B[n] = cap[n];
  for (std::size_t i = n; i-- > 0;) {
    double p = std::min(cap[i], B[i + 1] + 2 * a * g.h[i]);
    if (g.ka[i] != 0.0) p = std::min(p, (g.kb[i] * g.kb[i] * B[i + 1] + 2 * al * g.absint[i]) / (g.ka[i] * g.ka[i]));
    B[i] = p;
  }
  double t = g.turn_time;
  for (std::size_t i = 0; i < n; ++i) {
    const double p = std::min(F[i], B[i]), q = std::min(F[i + 1], B[i + 1]), h = g.h[i];
    const double xs = std::clamp((q - p + 2 * a * h) / (4 * a), 0.0, h);
    t += ramp_time(p, a, v2, xs) + ramp_time(q, a, v2, h - xs);
  }
  return t;
}

/// Conservative: u linear on each interval (constant acceleration), with v, omega checked against the
/// interval's worst curvature and alpha (linear in s on the interval) at both ends: a feasible motion.
/// Backward controllable caps in closed form, then the greedy forward pass.
struct Lines {  // constraints c_p p + c_q q <= d for one interval
  double cp[8], cq[8], d[8];
  int n = 0;
  void add(double a, double b, double c) {
    cp[n] = a;
    cq[n] = b;
    d[n] = c;
    ++n;
  }
};

inline Lines interval_lines(const Grid& g, std::size_t i, const Limits& l) {
  const double h = g.h[i], ka = g.ka[i], kb = g.kb[i], s = g.sigma[i], al = l.alpha_max_radps2;
  Lines L;
  L.add(-1.0, 1.0, 2 * l.a_max_mps2 * h);
  L.add(1.0, -1.0, 2 * l.a_max_mps2 * h);
  for (double sg : {1.0, -1.0}) {
    L.add(sg * (s - ka / (2 * h)), sg * ka / (2 * h), al);     // alpha at the start
    L.add(sg * (-kb / (2 * h)), sg * (s + kb / (2 * h)), al);  // alpha at the end
  }
  return L;
}

/// The largest q <= q_max that satisfies every upper bound of L on q at this p.
inline double max_reachable_q(const Lines& L, double p, double q_max) {
  for (int j = 0; j < L.n; ++j)
    if (L.cq[j] > 0) q_max = std::min(q_max, (L.d[j] - L.cp[j] * p) / L.cq[j]);
  return q_max;
}

/// The largest p <= p_max from which some q in [0, q_max] satisfies every constraint of L: q eliminated by
/// pairing each lower bound on q with each upper bound (Fourier-Motzkin). Negative when no p >= 0 does.
inline double max_controllable_p(const Lines& L, double q_max, double p_max) {
  struct Bound {
    double c0, c1;
  };  // c0 + c1 p
  Bound lo[9] = {{0.0, 0.0}}, up[9] = {{q_max, 0.0}};
  int nlo = 1, nup = 1;
  for (int j = 0; j < L.n; ++j) {
    if (L.cq[j] > 0)
      up[nup++] = {L.d[j] / L.cq[j], -L.cp[j] / L.cq[j]};
    else if (L.cq[j] < 0)
      lo[nlo++] = {L.d[j] / L.cq[j], -L.cp[j] / L.cq[j]};
    else if (L.cp[j] > 0)
      p_max = std::min(p_max, L.d[j] / L.cp[j]);
  }
  for (int a = 0; a < nlo; ++a)
    for (int b = 0; b < nup; ++b) {
      const double slope = lo[a].c1 - up[b].c1, rhs = up[b].c0 - lo[a].c0;  // need lo(p) <= up(p): slope p <= rhs
      if (slope > 0) p_max = std::min(p_max, rhs / slope);
    }
  return p_max;
}

inline double conservative_time(const Grid& g, const Limits& l) {
  const std::size_t n = g.h.size();
  static thread_local std::vector<double> mc, G;
  mc.resize(n);
  G.resize(n + 1);
  for (std::size_t i = 0; i < n; ++i) {
    const double k = std::max(std::abs(g.ka[i]), std::abs(g.kb[i]));
    mc[i] = l.v_max_mps * l.v_max_mps;
    if (k > 0) mc[i] = std::min(mc[i], l.omega_max_radps * l.omega_max_radps / (k * k));
  }
  G[n] = g.node_cap[n];
  for (std::size_t i = n; i-- > 0;) {
    const Lines L = interval_lines(g, i, l);
    G[i] = std::max(0.0, max_controllable_p(L, std::min({G[i + 1], mc[i]}), std::min(mc[i], g.node_cap[i])));
  }
  double t = g.turn_time, p = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double q = std::max(0.0, max_reachable_q(interval_lines(g, i, l), p, std::min({G[i + 1], mc[i]})));
    t += 2 * g.h[i] / (std::sqrt(p) + std::sqrt(q));
    p = q;
  }
  return t;
}

}  // namespace huygens::testing
