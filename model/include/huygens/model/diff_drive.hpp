#pragma once
// Differential-drive geometry and the wheel <-> body velocity mapping, eq. (4) of the planned-trajectories
// paper: v = R (w_R + w_L) / 2, omega = R (w_R - w_L) / l_A (the extraction's "/2" for omega is a typo:
// dimensionally it must be the track width l_A).
#include <string>

#include "huygens/model/pose.hpp"

namespace huygens {

struct DiffDriveGeometry {
  double wheel_radius_m = 0.05;  ///< R
  double track_width_m = 0.4;    ///< l_A: distance between the wheel contact points

  bool IsValid(std::string* error) const;
};

/// Wheel angular velocities [rad/s].
struct WheelSpeeds {
  double left_radps = 0.0;
  double right_radps = 0.0;
};

/// Inverse kinematics (4): w_R = (v + l_A w / 2) / R, w_L = (v - l_A w / 2) / R.
inline WheelSpeeds to_wheel_speeds(const DiffDriveGeometry& g, const Twist& t) {
  const double half = 0.5 * g.track_width_m * t.omega_radps;
  return {(t.v_mps - half) / g.wheel_radius_m, (t.v_mps + half) / g.wheel_radius_m};
}

/// Forward kinematics: v = R (w_R + w_L) / 2, omega = R (w_R - w_L) / l_A.
inline Twist to_twist(const DiffDriveGeometry& g, const WheelSpeeds& w) {
  return {0.5 * g.wheel_radius_m * (w.right_radps + w.left_radps),
          g.wheel_radius_m * (w.right_radps - w.left_radps) / g.track_width_m};
}

}  // namespace huygens
