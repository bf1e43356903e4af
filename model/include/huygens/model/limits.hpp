#pragma once
// Hard, symmetric motion limits of a differential-drive robot (Nitulescu, section 1 of the papers' README):
// |v| <= v_max, |a| <= a_max, |omega| <= omega_max, |alpha| <= alpha_max.
#include <cmath>
#include <string>

namespace huygens {

struct Limits {
  double v_max_mps = 0.0;         ///< linear speed [m/s]
  double a_max_mps2 = 0.0;        ///< linear acceleration [m/s^2]
  double omega_max_radps = 0.0;   ///< angular velocity [rad/s]
  double alpha_max_radps2 = 0.0;  ///< angular acceleration [rad/s^2]

  /// True when every limit is finite and positive; otherwise names the first bad one in *error.
  bool IsValid(std::string* error) const;

  /// Bound on |d^2 p / dt^2| of the robot's centre p [m/s^2]: its tangential part is a, its normal part v omega, so
  /// |p''| = sqrt(a^2 + (v omega)^2) <= sqrt(a_max^2 + (v_max omega_max)^2). The checker's position residuals
  /// (trajectory_check.hpp) and the refinement's clearance margins (min_time_refine.hpp, A) use it.
  double planar_acceleration_bound_mps2() const { return std::hypot(a_max_mps2, v_max_mps * omega_max_radps); }

  /// Every limit multiplied by `factor` (e.g. 0.5 for the tracking reference).
  Limits scaled(double factor) const {
    return {v_max_mps * factor, a_max_mps2 * factor, omega_max_radps * factor, alpha_max_radps2 * factor};
  }
};

}  // namespace huygens
