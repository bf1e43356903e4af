#pragma once
// The state of a motion at one time: the one field set for t, s, pose, v, a, omega, alpha, kappa that references
// (motion_reference.hpp), controllers and simulators exchange. Rows of a written trajectory stay TrajectorySample
// (trajectory.hpp), whose flat fields are the columns of trajectory.csv; to_sample/from_sample convert.
#include "huygens/model/pose.hpp"
#include "huygens/model/trajectory.hpp"

namespace huygens {

struct MotionState {
  double t_s = 0.0;
  double s_m = 0.0;  ///< arc length travelled along the path
  Pose2 pose;        ///< theta unwrapped
  double v_mps = 0.0, a_mps2 = 0.0;
  double omega_radps = 0.0, alpha_radps2 = 0.0;
  double kappa_per_m = 0.0;         ///< path curvature (0 during a turn in place, where it is undefined)
  double dkappa_ds_per_m2 = 0.0;    ///< d kappa / d s of the path at s (constant along a clothoid)
  double heading_change_rad = 0.0;  ///< theta - theta(0): the heading turned since the start
  bool turning_in_place = false;    ///< inside a turn in place (v = 0, omega != 0 or about to be)
  double turn_sign = 0.0;           ///< while turning in place: +1 counter-clockwise, -1 clockwise
};

/// The trajectory row of `m` (t, s, x, y, theta, kappa, v, a, omega, alpha).
TrajectorySample to_sample(const MotionState& m);
/// The state of row `row` (dkappa/ds, heading change and the turn fields, which a row does not have, stay 0).
MotionState from_sample(const TrajectorySample& row);

}  // namespace huygens
