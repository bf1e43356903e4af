#include "profile_pass.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace huygens::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kOnCurveRel = 1e-12;  // u within this of the MVC counts as on it
constexpr double kSkipRel = 1e-13;     // roots this close to the current point (relative to span) are the point itself
constexpr double kTouchRel = 10.0 * kSkipRel;  // arcs this short (relative to span) are touch points
constexpr int kMaxEvents = 10000;              // per span; a handful in practice
constexpr double kTangentRel = 1e-6;           // crossings flatter than this (relative) are tangencies
constexpr double kTieRel = 1e-12;              // two bounds this close (relative, in u) are a tie in the envelope
constexpr double kPolishRel = 1e-9;            // a crossing is polished within this (relative to span) of its root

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

// u (kLin) or u k^2 (kInv, or kLin when times_k2), the products written out (a hot path).
Poly poly(const Curve& c, const Span& sp, bool times_k2) {
  Poly r;
  if (c.kind == Curve::kLin) {
    const double p0 = c.us - c.m * c.xs, p1 = c.m;
    if (!times_k2) return Poly(p0, p1);
    // (p0 + p1 x)(k0 + ks x)^2
    const double k0 = sp.k0, ks = sp.ks;
    r.c[0] = p0 * (k0 * k0);
    r.c[1] = p1 * (k0 * k0) + p0 * (2.0 * k0 * ks);
    r.c[2] = p1 * (2.0 * k0 * ks) + p0 * (ks * ks);
    r.c[3] = p1 * (ks * ks);
    return r;
  }
  // W + B (x - xs)(k0 + kx + ks x)
  const double a = sp.k0 + c.kx;
  r.c[0] = c.W + c.B * (-c.xs * a);
  r.c[1] = c.B * (a - c.xs * sp.ks);
  r.c[2] = c.B * sp.ks;
  return r;
}

// f - g in a common form whose sign is that of f(x) - g(x) where k > 0.
Poly difference(const Curve& f, const Curve& g, const Span& sp) {
  const bool k2 = f.kind == Curve::kInv || g.kind == Curve::kInv;
  return poly(f, sp, k2) - poly(g, sp, k2);
}

/// The components of the MVC on a span (v_max; omega unless straight; the alpha band where ks != 0).
struct MvcSet {
  std::array<Curve, 3> c;
  std::size_t n = 0;

  const Curve* begin() const { return c.data(); }
  const Curve* end() const { return c.data() + n; }
  std::size_t size() const { return n; }
  const Curve& operator[](std::size_t i) const { return c[i]; }
};

MvcSet mvc_components(const Span& sp, const PassLimits& lim) {
  MvcSet comps;
  comps.c[comps.n++] = lin(0.0, lim.v2, 0.0, ProfileConstraint::kVelocity);
  if (!sp.straight()) {
    Curve w = inv(sp, 0.0, 0.0, 0.0, ProfileConstraint::kOmega);
    w.W = lim.w2;
    comps.c[comps.n++] = w;
  }
  if (sp.ks != 0.0) {
    const double aks = std::abs(sp.ks);
    comps.c[comps.n++] =
        lin(0.0, (lim.alpha + lim.a * sp.k0) / aks, lim.a * sp.ks / aks, ProfileConstraint::kAlphaBand);
  }
  return comps;
}

bool on_mvc(const Curve& c) {
  return c.constraint == ProfileConstraint::kVelocity || c.constraint == ProfileConstraint::kOmega ||
         c.constraint == ProfileConstraint::kAlphaBand;
}

// The lower of the two bounds f, g at x; a tie (header of lower_envelope) goes to the arc at an a or alpha
// limit, and between two of a kind to the current arc.
const Curve& lower_at(const Curve& f, const Curve& g, const Span& sp, double x, const Curve* current) {
  const double vf = value(f, sp, x), vg = value(g, sp, x);
  if (!(std::abs(vf - vg) <= kTieRel * std::max(std::abs(vf), std::abs(vg)))) return vf <= vg ? f : g;
  if (on_mvc(f) != on_mvc(g)) return on_mvc(f) ? g : f;
  if (current && same_curve(*current, g)) return g;
  if (current && same_curve(*current, f)) return f;
  return vf <= vg ? f : g;
}

// Relative to the span's own length, so that the passes behave alike at every scale (a 1e-6 m lane change
// has features of 1e-14 m).
double skip_of(const Span& sp) { return kSkipRel * sp.len; }

// A crossing of f and g at r, a root of their difference polynomial, polished on the curves' own values
// (regula falsi, Illinois, in a bracket about r within [lo, hi]) where one of them is an inverse-square
// curve: that polynomial is u k^2 expanded about x = 0 and loses digits far from it, where kappa -> 0 at
// the span's other end (a crossing 2e-12 m off there left a 1e-10 jump in v between the two arcs).
double polish_crossing(const Curve& f, const Curve& g, const Span& sp, double r, double lo, double hi) {
  if (f.kind != Curve::kInv && g.kind != Curve::kInv) return r;
  auto d = [&](double x) { return value(f, sp, x) - value(g, sp, x); };
  const double w = kPolishRel * sp.len;
  double a = std::max(lo, r - w), b = std::min(hi, r + w);
  double fa = d(a), fb = d(b);
  if (!(fa < 0.0 ? fb > 0.0 : (fa > 0.0 && fb < 0.0))) return r;  // no sign change about r: keep it
  int last = 0;                                                   // side moved last: -1 a, +1 b
  for (int it = 0; it < 100; ++it) {
    const double m = (a * fb - b * fa) / (fb - fa);
    if (!(m > a && m < b)) break;
    const double fm = d(m);
    if (fm == 0.0) return m;
    if ((fm < 0.0) == (fa < 0.0)) {
      a = m;
      fa = fm;
      if (last == -1) fb *= 0.5;
      last = -1;
    } else {
      b = m;
      fb = fm;
      if (last == +1) fa *= 0.5;
      last = +1;
    }
  }
  return std::abs(fa) <= std::abs(fb) ? a : b;
}

// Index of the MVC component that is the minimum just after x.
std::size_t active_component(const MvcSet& comps, const Span& sp, double x) {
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
      // Up to k^3 = |ks| W / a, in closed form: as the root of |ks| W - a k^3 expanded about x = 0 it is off
      // by eps k0^3 / (k^2 |ks|), 4e-10 relative in x where k = k0 / 150 (1.2e-9 in a: a ~ 1 / k^3).
      const double x_end = (sp.k0 - std::cbrt(-sp.ks * c.W / lim.a)) / -sp.ks;
      return x_end <= x + skip_of(sp) ? x : std::min(x_end, sp.len);
    }
    case ProfileConstraint::kAlphaBand:  // the bands force u' = -2a (ks > 0) or +2a (ks < 0); slope is +-a
      return sp.ks < 0.0 ? sp.len : x;
    default:
      return x;
  }
}

}  // namespace

double touch_length(const Span& sp) { return kTouchRel * sp.len; }

double value(const Curve& c, const Span& sp, double x) {
  if (c.kind == Curve::kLin) return c.us + c.m * (x - c.xs);
  const double k = sp.k(x);
  if (k > 0.0) return (c.W + c.B * (x - c.xs) * (k + c.kx)) / (k * k);
  return c.W > 0.0 ? kInf : (sp.ks != 0.0 ? c.B / sp.ks : kInf);
}

double mvc(const Span& sp, const PassLimits& lim, double x) {
  // The least of the values of mvc_components(sp, lim) at x, the same expressions without building them.
  double m = lim.v2;
  if (!sp.straight()) {
    const double k = sp.k(x);
    m = std::min(m, k > 0.0 ? lim.w2 / (k * k) : kInf);
  }
  if (sp.ks != 0.0) {
    const double aks = std::abs(sp.ks);
    m = std::min(m, (lim.alpha + lim.a * sp.k0) / aks + lim.a * sp.ks / aks * x);
  }
  return m;
}

void forward_pass(const Span& sp, const PassLimits& lim, double u_in, double* u_out, std::vector<LocalArc>* out) {
  const MvcSet comps = mvc_components(sp, lim);
  const double skip = skip_of(sp);
  const Poly k = kpoly(sp);
  double x = 0.0;
  double u = std::min(u_in, mvc(sp, lim, 0.0));
  for (int event = 0; x < sp.len && event < kMaxEvents; ++event) {
    const std::size_t ci = active_component(comps, sp, x);
    const double cu = value(comps[ci], sp, x);
    if (u >= cu * (1.0 - kOnCurveRel)) {
      u = std::min(u, cu);
      double xe = followable_until(comps[ci], sp, lim, x);
      for (std::size_t j = 0; j < comps.size(); ++j) {
        if (j == ci) continue;
        const double r = first_rise(difference(comps[ci], comps[j], sp), x, sp.len, skip);
        if (r < xe) xe = (r > x && r < sp.len) ? polish_crossing(comps[ci], comps[j], sp, r, x, sp.len) : r;
      }
      if (xe > x) {
        out->push_back({x, xe, comps[ci]});
        u = value(comps[ci], sp, xe);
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
    // Where the free curve leaves an MVC component (u on it at x), the rise is decided past the contact.
    for (const Curve& c : comps) {
      const double cx = value(c, sp, x);
      const Poly d = difference(f, c, sp);
      const bool contact = std::abs(u - cx) <= kOnCurveRel * cx;
      const double r = contact ? first_rise_from_contact(d, x, sp.len, skip) : first_rise(d, x, sp.len, skip);
      if (r < xe) xe = (r > x && r < sp.len) ? polish_crossing(f, c, sp, r, x, sp.len) : r;
    }
    if (xe <= x) xe = std::min(sp.len, x + skip);  // degenerate tie: step past it
    out->push_back({x, xe, f});
    u = std::min(value(f, sp, xe), mvc(sp, lim, xe));
    x = xe;
  }
  if (u_out) *u_out = u;
}

void backward_pass(const Span& sp, const PassLimits& lim, double u_end, double* u_start, std::vector<LocalArc>* out) {
  const std::size_t first = out->size();
  forward_pass(sp.reflected(), lim, u_end, u_start, out);
  std::reverse(out->begin() + static_cast<std::ptrdiff_t>(first), out->end());
  for (std::size_t i = first; i < out->size(); ++i) {
    LocalArc& a = (*out)[i];
    const double x0 = sp.len - a.x1, x1 = sp.len - a.x0;
    a.x0 = x0;
    a.x1 = x1;
    a.c.xs = sp.len - a.c.xs;
    a.c.m = -a.c.m;
    a.c.B = -a.c.B;
    if (a.c.constraint == ProfileConstraint::kAccel) a.c.constraint = ProfileConstraint::kDecel;
    if (a.c.constraint == ProfileConstraint::kAlphaAccel) a.c.constraint = ProfileConstraint::kAlphaDecel;
  }
  if (out->size() > first) {
    (*out)[first].x0 = 0.0;
    out->back().x1 = sp.len;
  }
}

void lower_envelope(const Span& sp, const LocalArc* f, std::size_t nf, const LocalArc* g, std::size_t ng,
                    std::vector<LocalArc>* out) {
  const std::size_t first = out->size();
  const double skip = skip_of(sp);
  std::size_t i = 0, j = 0;
  double x = 0.0;
  while (x < sp.len && i < nf && j < ng) {
    const double xe = std::min(f[i].x1, g[j].x1);
    if (xe > x) {
      // Crossings of the two bounds. Roots where the difference has (almost) no slope are tangencies, where
      // bisection is only sqrt(eps)-accurate and no crossing is needed: they are dropped, and the side is
      // decided on the whole sub-interval.
      const Poly d = difference(f[i].c, g[j].c, sp);
      const Poly dd = d.derivative();
      const double span_d = std::max({std::abs(d(x)), std::abs(d(xe)), std::abs(d(0.5 * (x + xe)))});
      std::array<double, Roots::kCapacity + 2> cuts{};
      std::size_t nc = 0;
      cuts[nc++] = x;
      for (double r : roots_in(d, x, xe))
        if (r > cuts[nc - 1] + skip && r < xe - skip && std::abs(dd(r)) * (xe - x) > kTangentRel * span_d) {
          const double polished = polish_crossing(f[i].c, g[j].c, sp, r, cuts[nc - 1], xe);
          cuts[nc++] = polished;
        }
      cuts[nc++] = xe;
      for (std::size_t q = 0; q + 1 < nc; ++q) {
        const bool have = out->size() > first;
        if (cuts[q + 1] - cuts[q] < skip && have) {  // a touch point, not an arc
          out->back().x1 = cuts[q + 1];
          continue;
        }
        const Curve* current = have && out->back().x1 == cuts[q] ? &out->back().c : nullptr;
        const Curve& pick = lower_at(f[i].c, g[j].c, sp, 0.5 * (cuts[q] + cuts[q + 1]), current);
        if (current && same_curve(*current, pick)) {
          out->back().x1 = cuts[q + 1];
        } else {
          out->push_back({cuts[q], cuts[q + 1], pick});
        }
      }
    }
    x = xe;
    if (f[i].x1 <= x) ++i;
    if (j < ng && g[j].x1 <= x) ++j;
  }
}

}  // namespace huygens::detail
