#include "huygens/tracking/reference.hpp"

#include <algorithm>
#include <cmath>

#include "huygens/planner/trajectory_sampler.hpp"

namespace huygens {

ReferenceState PlannedReference::at(double t) const {
  ReferenceState r;
  r.t_s = t;
  if (profile_.arcs.empty()) {
    r.pose = path_.start_pose();
    return r;
  }
  const bool before = t <= 0.0, after = t >= profile_.duration_s;
  const TrajectorySample row = sample_at(path_, profile_.at(t));
  r.s_m = row.s_m;
  r.pose = {row.x_m, row.y_m, row.theta_rad};
  r.kappa_per_m = row.kappa_per_m;
  if (!before && !after) {
    r.v_mps = row.v_mps;
    r.a_mps2 = row.a_mps2;
    r.omega_radps = row.omega_radps;
    r.alpha_radps2 = row.alpha_radps2;
  }
  return r;
}

double PlannedReference::project(const Pose2& p, double s_lo, double s_hi) const {
  s_lo = std::max(0.0, s_lo);
  s_hi = std::min(path_.length(), s_hi);
  if (!(s_hi > s_lo)) return std::clamp(s_lo, 0.0, path_.length());
  auto dist2 = [&](double s) {
    const Pose2 q = path_.eval(s).pose;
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

TrackingErrors tracking_errors(const Pose2& target, const Pose2& robot) {
  const double dx = target.x_m - robot.x_m, dy = target.y_m - robot.y_m;
  const double c = std::cos(target.theta_rad), s = std::sin(target.theta_rad);
  return {dx * c + dy * s, -dx * s + dy * c, wrap_angle(target.theta_rad - robot.theta_rad)};
}

}  // namespace huygens
