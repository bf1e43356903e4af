#include "huygens/model/motion_reference.hpp"

#include <algorithm>
#include <cmath>

namespace huygens {

TrajectorySample to_sample(const MotionState& m) {
  TrajectorySample r;
  r.t_s = m.t_s;
  r.s_m = m.s_m;
  r.x_m = m.pose.x_m;
  r.y_m = m.pose.y_m;
  r.theta_rad = m.pose.theta_rad;
  r.kappa_per_m = m.kappa_per_m;
  r.v_mps = m.v_mps;
  r.a_mps2 = m.a_mps2;
  r.omega_radps = m.omega_radps;
  r.alpha_radps2 = m.alpha_radps2;
  return r;
}

MotionState from_sample(const TrajectorySample& r) {
  MotionState m;
  m.t_s = r.t_s;
  m.s_m = r.s_m;
  m.pose = {r.x_m, r.y_m, r.theta_rad};
  m.kappa_per_m = r.kappa_per_m;
  m.v_mps = r.v_mps;
  m.a_mps2 = r.a_mps2;
  m.omega_radps = r.omega_radps;
  m.alpha_radps2 = r.alpha_radps2;
  return m;
}

double ReferencePath::project(const Pose2& p, double s_lo, double s_hi) const {
  const double length = length_m();
  s_lo = std::max(0.0, s_lo);
  s_hi = std::min(length, s_hi);
  if (!(s_hi > s_lo)) return std::clamp(s_lo, 0.0, length);
  auto dist2 = [&](double s) {
    const Pose2 q = at_arc_length(s).pose;
    return (q.x_m - p.x_m) * (q.x_m - p.x_m) + (q.y_m - p.y_m) * (q.y_m - p.y_m);
  };
  constexpr int kSamples = 12;
  double best = s_lo, best_d = dist2(s_lo);
  const double step = (s_hi - s_lo) / kSamples;
  for (int i = 1; i <= kSamples; ++i) {
    const double s = s_lo + i * step, d = dist2(s);
    if (d < best_d) {
      best_d = d;
      best = s;
    }
  }
  // Golden-section refinement around the best sample.
  double a = std::max(s_lo, best - step), b = std::min(s_hi, best + step);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a), fc = dist2(c), fd = dist2(d);
  for (int it = 0; it < 32; ++it) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = dist2(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = dist2(d);
    }
  }
  return 0.5 * (a + b);
}

}  // namespace huygens
