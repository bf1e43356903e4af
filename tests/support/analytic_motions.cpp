#include "support/analytic_motions.hpp"

#include <cmath>
#include <random>

namespace huygens::testing {

TimedMotion line_motion(const Limits& l) {
  const double a = l.a_max_mps2, v = l.v_max_mps, ta = v / a, tc = 1.0, total = 2 * ta + tc;
  const Motion motion = [=](double t) {
    TrajectorySample p;  // fields: t, s, x, y, theta, kappa, v, a, omega, alpha
    if (t < ta) {
      p = {t, 0.5 * a * t * t, 0, 0, 0, 0, a * t, a, 0, 0};
    } else if (t < ta + tc) {
      p = {t, 0.5 * v * ta + v * (t - ta), 0, 0, 0, 0, v, 0, 0, 0};
    } else {
      const double td = total - t;
      p = {t, v * (ta + tc) - 0.5 * a * td * td, 0, 0, 0, 0, a * td, -a, 0, 0};
    }
    p.theta_rad = 0.3;
    p.x_m = 1.0 + p.s_m * std::cos(0.3);
    p.y_m = 2.0 + p.s_m * std::sin(0.3);
    return p;
  };
  return {motion, total};
}

TimedMotion arc_motion() {
  const Motion motion = [](double t) {
    const double v = 0.8, kappa = -0.8, omega = kappa * v, theta0 = 1.0, theta = theta0 + omega * t;
    const double x = -1.0 + (std::sin(theta) - std::sin(theta0)) / kappa;
    const double y = 0.5 - (std::cos(theta) - std::cos(theta0)) / kappa;
    return TrajectorySample{t, v * t, x, y, theta, kappa, v, 0.0, omega, 0.0};
  };
  return {motion, 4.0};
}

TimedMotion turn_in_place_motion(const Limits& l) {
  const double alpha = l.alpha_max_radps2, tr = l.omega_max_radps / alpha, turned = l.omega_max_radps * tr;
  const Motion motion = [=](double t) {
    TrajectorySample p{t, 0, 3.0, -1.0, 0, 0, 0, 0, 0, 0};
    const double rising = t < tr ? t : 2 * tr - t;  // time since start, or until the end
    p.theta_rad = t < tr ? -2.0 + 0.5 * alpha * t * t : -2.0 + turned - 0.5 * alpha * rising * rising;
    p.omega_radps = alpha * rising;
    p.alpha_radps2 = t < tr ? alpha : -alpha;
    return p;
  };
  return {motion, 2 * tr};
}

std::vector<double> regular_times(double duration_s, double dt_s) {
  std::vector<double> t;
  for (int i = 0; i * dt_s < duration_s - 0.5 * dt_s; ++i) t.push_back(i * dt_s);
  t.push_back(duration_s);
  return t;
}

std::vector<double> irregular_times(double duration_s, unsigned seed, double min_step_s, double max_step_s) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> step(min_step_s, max_step_s);
  std::vector<double> t{0.0};
  while (t.back() + max_step_s < duration_s) t.push_back(t.back() + step(rng));
  t.push_back(duration_s);
  return t;
}

Trajectory sample_motion(const TimedMotion& motion, const std::vector<double>& times_s) {
  Trajectory trajectory;
  trajectory.samples.reserve(times_s.size());
  for (double t : times_s) trajectory.samples.push_back(motion.motion(t));
  return trajectory;
}

}  // namespace huygens::testing
