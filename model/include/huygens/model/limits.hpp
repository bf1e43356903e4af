#pragma once
// Hard, symmetric motion limits of a differential-drive robot (Nitulescu, section 1 of the papers' README):
// |v| <= v_max, |a| <= a_max, |omega| <= omega_max, |alpha| <= alpha_max.
#include <string>

namespace huygens {

struct Limits {
  double v_max_mps = 0.0;         ///< linear speed [m/s]
  double a_max_mps2 = 0.0;        ///< linear acceleration [m/s^2]
  double omega_max_radps = 0.0;   ///< angular velocity [rad/s]
  double alpha_max_radps2 = 0.0;  ///< angular acceleration [rad/s^2]

  /// True when every limit is finite and positive; otherwise names the first bad one in *error.
  bool IsValid(std::string* error) const;

  /// Every limit multiplied by `factor` (e.g. 0.5 for the tracking reference).
  Limits scaled(double factor) const {
    return {v_max_mps * factor, a_max_mps2 * factor, omega_max_radps * factor, alpha_max_radps2 * factor};
  }
};

}  // namespace huygens
