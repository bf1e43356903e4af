#include "profile_pass.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace huygens::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kOnCurveRel = 1e-12;  // u within this of the MVC counts as on it
constexpr double kSkipRel = 1e-13;     // roots this close to the current point (relative to span) are the point itself
constexpr int kMaxEvents = 10000;      // per span; a handful in practice
constexpr double kTangentRel = 1e-6;   // crossings flatter than this (relative) are tangencies

Curve lin(double xs, double us, double m, ProfileConstraint c) {
  Curve r;
  r.kind = Curve::kLin;
  r.constraint = c;
  r.xs = xs;
  r.us = us;
  r.m = m;
  return r;
}

Curve inv(const Span& sp, double xs, double us, double B, ProfileConstraint c) {
  Curve r;
  r.kind = Curve::kInv;
  r.constraint = c;
  r.xs = xs;
  r.kx = sp.k(xs);
  r.W = us * r.kx * r.kx;
  r.B = B;
  return r;
}

bool same_curve(const Curve& a, const Curve& b) {
  return a.kind == b.kind && a.constraint == b.constraint && a.xs == b.xs && a.us == b.us && a.m == b.m &&
         a.kx == b.kx && a.W == b.W && a.B == b.B;
}

Poly kpoly(const Span& sp) { return Poly(sp.k0, sp.ks); }

// u (kLin) or u k^2 (kInv, or kLin when times_k2).
Poly poly(const Curve& c, const Span& sp, bool times_k2) {
  if (c.kind == Curve::kLin) {
    const Poly p(c.us - c.m * c.xs, c.m);
    return times_k2 ? p * (kpoly(sp) * kpoly(sp)) : p;
  }
  return Poly(c.W) + c.B * (Poly(-c.xs, 1.0) * Poly(sp.k0 + c.kx, sp.ks));
}

// f - g in a common form whose sign is that of f(x) - g(x) where k > 0.
Poly difference(const Curve& f, const Curve& g, const Span& sp) {
  const bool k2 = f.kind == Curve::kInv || g.kind == Curve::kInv;
  return poly(f, sp, k2) - poly(g, sp, k2);
}

std::vector<Curve> mvc_components(const Span& sp, const PassLimits& lim) {
  std::vector<Curve> comps{lin(0.0, lim.v2, 0.0, ProfileConstraint::kVelocity)};
  if (!sp.straight()) {
    Curve w = inv(sp, 0.0, 0.0, 0.0, ProfileConstraint::kOmega);
    w.W = lim.w2;
    comps.push_back(w);
  }
  if (sp.ks != 0.0) {
    const double aks = std::abs(sp.ks);
    comps.push_back(lin(0.0, (lim.alpha + lim.a * sp.k0) / aks, lim.a * sp.ks / aks, ProfileConstraint::kAlphaBand));
  }
  return comps;
}

double skip_of(const Span& sp) { return kSkipRel * std::max(1.0, sp.len); }

// Index of the MVC component that is the minimum just after x.
std::size_t active_component(const std::vector<Curve>& comps, const Span& sp, double x) {
  double vmin = kInf;
  for (const Curve& c : comps) vmin = std::min(vmin, value(c, sp, x));
  std::size_t best = 0;
  bool found = false;
  for (std::size_t i = 0; i < comps.size() && !found; ++i) {
    if (value(comps[i], sp, x) > vmin * (1.0 + kOnCurveRel)) continue;
    bool beaten = false;
    for (std::size_t j = 0; j < comps.size() && !beaten; ++j) {
      if (j == i || value(comps[j], sp, x) > vmin * (1.0 + kOnCurveRel)) continue;
      beaten = first_rise(difference(comps[i], comps[j], sp), x, sp.len, skip_of(sp)) <= x;
    }
    if (!beaten) {
      best = i;
      found = true;
    }
  }
  return best;
}

// Up to where the forward bound can ride on component c from x (its slope within U), x if not at all.
double followable_until(const Curve& c, const Span& sp, const PassLimits& lim, double x) {
  switch (c.constraint) {
    case ProfileConstraint::kVelocity:  // slope 0 <= U_alpha = 2 (alpha - ks v^2) / k
      return (sp.straight() || sp.ks * lim.v2 <= lim.alpha * (1.0 + kOnCurveRel)) ? sp.len : x;
    case ProfileConstraint::kOmega: {  // slope -2 ks u / k <= 2 a  (always <= U_alpha)
      if (sp.ks >= 0.0) return sp.len;
      const Poly k = kpoly(sp);
      return first_rise(Poly(-sp.ks * c.W) - lim.a * (k * k * k), x, sp.len, skip_of(sp));
    }
    case ProfileConstraint::kAlphaBand:  // the bands force u' = -2a (ks > 0) or +2a (ks < 0); slope is +-a
      return sp.ks < 0.0 ? sp.len : x;
    default:
      return x;
  }
}

}  // namespace

double value(const Curve& c, const Span& sp, double x) {
  if (c.kind == Curve::kLin) return c.us + c.m * (x - c.xs);
  const double k = sp.k(x);
  if (k > 0.0) return (c.W + c.B * (x - c.xs) * (k + c.kx)) / (k * k);
  return c.W > 0.0 ? kInf : (sp.ks != 0.0 ? c.B / sp.ks : kInf);
}

double mvc(const Span& sp, const PassLimits& lim, double x) {
  double m = kInf;
  for (const Curve& c : mvc_components(sp, lim)) m = std::min(m, value(c, sp, x));
  return m;
}

std::vector<LocalArc> forward_pass(const Span& sp, const PassLimits& lim, double u_in, double* u_out) {
  const std::vector<Curve> comps = mvc_components(sp, lim);
  const double skip = skip_of(sp);
  const Poly k = kpoly(sp);
  std::vector<LocalArc> out;
  double x = 0.0;
  double u = std::min(u_in, mvc(sp, lim, 0.0));
  for (int event = 0; x < sp.len && event < kMaxEvents; ++event) {
    const std::size_t ci = active_component(comps, sp, x);
    const double cu = value(comps[ci], sp, x);
    if (u >= cu * (1.0 - kOnCurveRel)) {
      u = std::min(u, cu);
      double xe = followable_until(comps[ci], sp, lim, x);
      for (std::size_t j = 0; j < comps.size(); ++j)
        if (j != ci) xe = std::min(xe, first_rise(difference(comps[ci], comps[j], sp), x, sp.len, skip));
      if (xe > x) {
        Curve c = comps[ci];
        out.push_back({x, xe, c});
        u = value(c, sp, xe);
        x = xe;
        continue;
      }
    }
    // Free ascent: a-limited while a k - alpha + ks u <= 0 (i.e. 2a <= U_alpha), else alpha-limited.
    Curve f = lin(x, u, 2.0 * lim.a, ProfileConstraint::kAccel);
    Poly sw = lim.a * k + sp.ks * poly(f, sp, false) - Poly(lim.alpha);
    double xe = first_rise(sw, x, sp.len, skip);
    if (xe <= x && sp.k(x) == 0.0) {
      // alpha-limited at kappa = 0: only on the alpha-MVC, u = alpha/ks, where U_alpha = 0 keeps u constant
      // (the member of u = A + C/k^2 with C = 0), written as a line to keep its polynomials well conditioned.
      f = lin(x, u, 0.0, ProfileConstraint::kAlphaAccel);
      xe = sp.len;
    } else if (xe <= x) {
      f = inv(sp, x, u, lim.alpha, ProfileConstraint::kAlphaAccel);
      // Back to a-limited when the alpha curve's slope (2/k)(B - ks u) exceeds 2a: B k^2 - ks N - a k^3 > 0.
      sw = lim.alpha * (k * k) - sp.ks * poly(f, sp, false) - lim.a * (k * k * k);
      xe = first_rise(sw, x, sp.len, skip);
      if (xe <= x) xe = first_rise(sw, x, sp.len, 1e3 * skip);  // both tests tie at a switch point
    }
    for (const Curve& c : comps) xe = std::min(xe, first_rise(difference(f, c, sp), x, sp.len, skip));
    if (xe <= x) xe = std::min(sp.len, x + skip);  // degenerate tie: step past it
    out.push_back({x, xe, f});
    u = std::min(value(f, sp, xe), mvc(sp, lim, xe));
    x = xe;
  }
  if (u_out) *u_out = u;
  return out;
}

std::vector<LocalArc> backward_pass(const Span& sp, const PassLimits& lim, double u_end, double* u_start) {
  const Span r = sp.reflected();
  std::vector<LocalArc> rev = forward_pass(r, lim, u_end, u_start);
  std::vector<LocalArc> out;
  out.reserve(rev.size());
  for (auto it = rev.rbegin(); it != rev.rend(); ++it) {
    LocalArc a = *it;
    a.x0 = sp.len - it->x1;
    a.x1 = sp.len - it->x0;
    a.c.xs = sp.len - it->c.xs;
    a.c.m = -it->c.m;
    a.c.B = -it->c.B;
    if (a.c.constraint == ProfileConstraint::kAccel) a.c.constraint = ProfileConstraint::kDecel;
    if (a.c.constraint == ProfileConstraint::kAlphaAccel) a.c.constraint = ProfileConstraint::kAlphaDecel;
    out.push_back(a);
  }
  if (!out.empty()) {
    out.front().x0 = 0.0;
    out.back().x1 = sp.len;
  }
  return out;
}

std::vector<LocalArc> lower_envelope(const Span& sp, const std::vector<LocalArc>& f, const std::vector<LocalArc>& g) {
  std::vector<LocalArc> out;
  const double skip = skip_of(sp);
  std::size_t i = 0, j = 0;
  double x = 0.0;
  while (x < sp.len && i < f.size() && j < g.size()) {
    const double xe = std::min(f[i].x1, g[j].x1);
    if (xe > x) {
      // Crossings of the two bounds. Roots where the difference has (almost) no slope are tangencies, where
      // bisection is only sqrt(eps)-accurate and no crossing is needed: they are dropped, and the side is
      // decided on the whole sub-interval.
      const Poly d = difference(f[i].c, g[j].c, sp);
      const Poly dd = d.derivative();
      const double span_d = std::max({std::abs(d(x)), std::abs(d(xe)), std::abs(d(0.5 * (x + xe)))});
      std::vector<double> cuts{x};
      for (double r : roots_in(d, x, xe))
        if (r > cuts.back() + skip && r < xe - skip && std::abs(dd(r)) * (xe - x) > kTangentRel * span_d)
          cuts.push_back(r);
      cuts.push_back(xe);
      for (std::size_t q = 0; q + 1 < cuts.size(); ++q) {
        if (cuts[q + 1] - cuts[q] < skip && !out.empty()) {  // a touch point, not an arc
          out.back().x1 = cuts[q + 1];
          continue;
        }
        const double mid = 0.5 * (cuts[q] + cuts[q + 1]);
        const Curve& pick = value(f[i].c, sp, mid) <= value(g[j].c, sp, mid) ? f[i].c : g[j].c;
        if (!out.empty() && out.back().x1 == cuts[q] && same_curve(out.back().c, pick)) {
          out.back().x1 = cuts[q + 1];
        } else {
          out.push_back({cuts[q], cuts[q + 1], pick});
        }
      }
    }
    x = xe;
    if (f[i].x1 <= x) ++i;
    if (j < g.size() && g[j].x1 <= x) ++j;
  }
  return out;
}

}  // namespace huygens::detail
