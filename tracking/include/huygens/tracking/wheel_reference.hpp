#pragma once
// Wheel-level references for the synchronization controller (../shared/papers/README.md §2) from any motion
// reference (model/motion_reference.hpp): the time-optimal profile or a polynomial time law s(t) = sum_k c_k t^k
// (planner/planned_motion.hpp; the paper's circle is driven by s(t) = r_w (0.3571 t^2 - 0.0119 t^3)).
//
// Wheel mapping (eq. (4) of the planned-trajectories paper, R = half the track width, r_w the wheel radius,
// wheel 1 = left, 2 = right): with Delta theta the heading turned since the start,
//   phi_d1 = (s - R Delta theta) / r_w,   phi_d2 = (s + R Delta theta) / r_w,
//   phi_d1' = (v - R omega) / r_w,        phi_d2' = (v + R omega) / r_w,   and likewise with (a, alpha).
// Coupling coefficients of eqs. (10), (11), (25) from the signed curvature kappa (CCW positive), Assumption 1:
//   c1 = 1 / (1 - kappa R),  c2 = -1 / (1 + kappa R)   (clockwise R_c: c1 = R_c/(R_c + R), c2 = -R_c/(R_c - R)),
//   c1' = R kappa' / (1 - kappa R)^2,  c2' = R kappa' / (1 + kappa R)^2,  kappa' = (dkappa/ds) v,
//   c1'' = R kappa'' / (1 - kappa R)^2 + 2 R^2 kappa'^2 / (1 - kappa R)^3,
//   c2'' = R kappa'' / (1 + kappa R)^2 - 2 R^2 kappa'^2 / (1 + kappa R)^3,  kappa'' = (dkappa/ds) a
// (dkappa/ds is constant on every piece; the impulses of kappa'' where it jumps between pieces are dropped).
// These coefficients (CouplingForm::kCurvature) are singular where a wheel stands still (|kappa| R = 1) and undefined
// for turns in place. What eps must measure is only the wheel error across the reference's wheel-velocity direction
// d = (1 - kappa R, 1 + kappa R) (e along d is a displacement along the path: eps = 0 there); (11) is one scaling of
// that cross component. CouplingForm::kAngle uses the scaling that is defined everywhere:
//   psi = atan2(1 + kappa R, 1 - kappa R) in (-pi/4, 3pi/4),  c = sqrt(2) (sin psi, -cos psi),
//   psi' = R kappa' / (1 + kappa^2 R^2),  psi'' = R kappa'' / (1 + kappa^2 R^2) - 2 R^3 kappa kappa'^2 / (1 + kappa^2
//   R^2)^2,
// c1^2 + c2^2 = 2 on every reference, c = (1, -1) on a straight line (as (11)), c = sqrt(2) (1, 0) where the left
// wheel stands still, and on a turn in place (d = (-1, 1), the limit kappa -> +-inf) psi = 3pi/4, c = (1, 1)
// counter-clockwise, psi = -pi/4, c = (-1, -1) clockwise. It differs from (11) by the positive factor
// (1 - kappa^2 R^2) / sqrt(1 + kappa^2 R^2) (0.990 on the paper's circle), so on gentle paths both agree to first
// order. c jumps (at rest) where a turn in place begins or ends; the impulses of c' there are dropped, like those of
// kappa''. CouplingForm::kAuto (default) takes (11) when the whole path has |kappa| R <= kMaxCurvatureTrack and no
// turn in place, kAngle otherwise.
#include "huygens/model/diff_drive.hpp"
#include "huygens/model/motion_reference.hpp"
#include "huygens/model/pose.hpp"
#include "huygens/tracking/reference.hpp"

namespace huygens {

/// Largest |kappa| R the coupling coefficients (11) are used at (c1 or c2 = 10 there).
inline constexpr double kMaxCurvatureTrack = 0.9;

/// Which scaling of the synchronization error's coupling coefficients (see above).
enum class CouplingForm {
  kAuto,       ///< kCurvature when the path allows it, kAngle otherwise
  kCurvature,  ///< eq. (11): c1 = 1 / (1 - kappa R), c2 = -1 / (1 + kappa R); |kappa| R <= 0.9, no turn in place
  kAngle,      ///< c = sqrt(2) (sin psi, -cos psi): every path, turns in place included
};

/// The scenario's spelling: "auto", "curvature", "angle".
const char* coupling_form_name(CouplingForm form);

/// kAuto resolved for `path` (the other forms are returned as they are).
CouplingForm resolve_coupling_form(CouplingForm form, const ReferencePath& path, const DiffDriveGeometry& geometry);

/// What the controller needs from the reference at one time; index 0 = left (wheel 1), 1 = right (wheel 2).
struct WheelReference {
  double t_s = 0.0;
  double phi[2] = {0.0, 0.0}, dphi[2] = {0.0, 0.0}, ddphi[2] = {0.0, 0.0};  ///< [rad, rad/s, rad/s^2]
  double c[2] = {1.0, -1.0}, dc[2] = {0.0, 0.0}, ddc[2] = {0.0, 0.0};       ///< eqs. (11), (25) and derivatives
  Pose2 pose;
  double kappa_per_m = 0.0;
};

/// The wheel mapping above. kCurvature requires |kappa| R < 1 and no turn in place; kAuto is read as kCurvature
/// (resolve it for the path first).
WheelReference wheel_reference(const MotionState& m, const DiffDriveGeometry& geometry,
                               CouplingForm form = CouplingForm::kCurvature);

/// Synchronization error (10): eps = c1 e1 + c2 e2.
inline double synchronization_error(const WheelReference& r, double e_left_rad, double e_right_rad) {
  return r.c[0] * e_left_rad + r.c[1] * e_right_rad;
}

}  // namespace huygens
