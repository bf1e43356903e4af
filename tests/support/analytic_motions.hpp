#pragma once
// Closed-form motions within given limits, sampled at any times: reference trajectories for the checker's
// tests and for planner and controller tests that need a known-good trajectory.
#include <functional>
#include <vector>

#include "huygens/model/limits.hpp"
#include "huygens/model/trajectory.hpp"

namespace huygens::testing {

/// The exact state of a motion at time t [s].
using Motion = std::function<TrajectorySample(double t)>;

struct TimedMotion {
  Motion motion;
  double duration_s = 0.0;
};

/// Straight line from (1, 2) at heading 0.3 rad: trapezoidal speed profile, a_max up to exactly v_max,
/// 1 s cruise, a_max down to rest. Uses the v and a limits exactly.
TimedMotion line_motion(const Limits& limits);

/// Clockwise arc, kappa = -0.8 1/m, at constant v = 0.8 m/s from (-1, 0.5) heading 1 rad, for 4 s
/// (omega = -0.64 rad/s, a = alpha = 0): within any limits at least that large.
TimedMotion arc_motion();

/// Turn in place at (3, -1) from heading -2 rad with a triangular omega: alpha_max up to exactly
/// omega_max, then alpha_max down to rest (v = kappa = 0). Uses the omega and alpha limits exactly.
TimedMotion turn_in_place_motion(const Limits& limits);

/// 0, dt, 2 dt, ... (computed as i * dt), then exactly `duration_s`.
std::vector<double> regular_times(double duration_s, double dt_s);

/// 0, then seeded uniform random steps in [min_step_s, max_step_s], then exactly `duration_s`.
std::vector<double> irregular_times(double duration_s, unsigned seed, double min_step_s = 0.002,
                                    double max_step_s = 0.03);

/// The motion evaluated at each time.
Trajectory sample_motion(const TimedMotion& motion, const std::vector<double>& times_s);

}  // namespace huygens::testing
