#pragma once
// Internal: one span of the speed profile (a stretch of a path piece on which kappa keeps its sign), the
// closed-form curves u(x) = v(x)^2 that make up the profile on it, the forward pass and the lower envelope.
// See speed_profile.hpp for the mathematics. Nothing here allocates except the output vectors the caller
// passes, which only grow (ProfileWorkspace keeps them between calls).
#include <algorithm>
#include <cstddef>
#include <vector>

#include "huygens/planner/speed_profile.hpp"
#include "polynomial.hpp"

namespace huygens::detail {

struct Span {
  std::size_t piece = 0;
  double s0 = 0.0, len = 0.0;
  double k0 = 0.0, ks = 0.0;  ///< |kappa|(x) = k0 + ks x, x in [0, len]
  double k1 = 0.0;            ///< |kappa| at x = len, exactly 0 where the piece's curvature reaches 0
  double sign = 1.0;          ///< sign of kappa on the span
  double sigma = 0.0;         ///< d kappa / d s (signed)

  double k(double x) const { return x >= len ? k1 : std::max(0.0, k0 + ks * x); }
  bool straight() const { return k0 == 0.0 && ks == 0.0; }
  Span reflected() const { return {piece, s0, len, k1, -ks, k0, sign, -sigma}; }
};

/// u(x) on a span: kLin u = us + m (x - xs); kInv u k^2 = W + B (x - xs)(k(x) + kx), kx = k(xs).
struct Curve {
  enum Kind { kLin, kInv };
  Kind kind = kLin;
  ProfileConstraint constraint = ProfileConstraint::kAccel;
  double xs = 0.0, us = 0.0, m = 0.0;
  double kx = 0.0, W = 0.0, B = 0.0;
};

struct LocalArc {
  double x0 = 0.0, x1 = 0.0;
  Curve c;
};

struct PassLimits {
  double v2 = 0.0;     ///< v_max^2
  double w2 = 0.0;     ///< omega_max^2
  double a = 0.0;      ///< a_max
  double alpha = 0.0;  ///< alpha_max
};

double value(const Curve& c, const Span& sp, double x);
/// Envelope arcs no longer than this are touch points (the passes step past ties), not arcs [m].
double touch_length(const Span& sp);
double mvc(const Span& sp, const PassLimits& lim, double x);

/// Steepest admissible ascent from u_in at x = 0, clamped to the followable parts of the MVC; its arcs are
/// appended to *out.
void forward_pass(const Span& sp, const PassLimits& lim, double u_in, double* u_out, std::vector<LocalArc>* out);
/// The forward pass of the reflected span, mapped back: the steepest-descent bound ending at u_end,
/// appended to *out.
void backward_pass(const Span& sp, const PassLimits& lim, double u_end, double* u_start, std::vector<LocalArc>* out);
/// Pointwise minimum of two arc lists f[0, nf) and g[0, ng) that both cover [0, len], appended to *out.
/// Where the two agree to round-off (a tangency, whose touch point no root finder locates better than
/// sqrt(eps)) the arc at an a or alpha limit is kept rather than an MVC component: a pass follows the MVC
/// checking only its own slope bound, so past the true touch point the MVC may be steeper than the other
/// bound allows, while a limit arc is admissible by construction.
void lower_envelope(const Span& sp, const LocalArc* f, std::size_t nf, const LocalArc* g, std::size_t ng,
                    std::vector<LocalArc>* out);

}  // namespace huygens::detail
