#pragma once
// Path-following controller of one robot of a fleet on the dynamic unicycle (1) of the coordination paper
// (../shared/papers/README.md §3; the paper does not print its law, this one is ours; derivation and Lyapunov
// argument in docs/fleet.md). The robot follows a virtual target at path parameter s on its path eta_d(s) that
// moves at s' (set by the coordination law, fleet_coordination.hpp); the law is a pure function of its inputs.
//
// Kinematic step (backstepping on the Kanayama error, robot frame):
//   x_e = cos psi dx + sin psi dy,  y_e = -sin psi dx + cos psi dy,  psi_e = psi_d - psi,   (dx, dy) = eta_d - eta,
//   v_r = sigma s',  w_r = psi_d' s'   (target speed and turn rate),
//   v_c = v_r cos psi_e + k1 x_e,      w_c = w_r + k2 v_r y_e + k3 sin psi_e,
// which makes V_k = (x_e^2 + y_e^2)/2 + (1 - cos psi_e)/k2 decrease as V_k' = -k1 x_e^2 - (k3/k2) sin^2 psi_e
// - x_e z_v - sin(psi_e) z_w / k2 with (z_v, z_w) the body-velocity error of the wheels.
// Dynamic step (torques): nu = (w_R, w_L), nu_c = B^-1 (v_c, w_c), z = nu - nu_c,
//   F = M (nu_c' - k_w z) + C(psi') nu + D nu + B^T (x_e, sin(psi_e)/k2),
// so that M z' = -k_w M z + B^T (x_e, sin psi_e / k2) and V = V_k + z^T M z / 2 has
//   V' = -k1 x_e^2 - (k3/k2) sin^2 psi_e - k_w z^T M z <= 0.
// nu_c' is exact (analytic in the measured wheel speeds, the path's derivatives, s' and s''). The controller's
// model is M, C, D of the robot; the plant's Coulomb and viscous body friction (a1, b1, a2, b2) is not in it.
// Limits: v_c, w_c are clamped to +-v_max, +-omega_max (their derivative is then 0) and the torques to
// +-torque_limit; where a clamp acts, the decrease of V is not guaranteed (docs/fleet.md).
#include "huygens/model/limits.hpp"
#include "huygens/model/pose.hpp"
#include "huygens/model/wheel_dynamics.hpp"
#include "huygens/tracking/fleet_path.hpp"

namespace huygens {

struct PathFollowingGains {
  double k1_per_s = 1.0;        ///< along-path error gain
  double k2_per_m2 = 0.5;       ///< lateral error gain [1/m^2]
  double k3_per_s = 2.0;        ///< heading error gain
  double k_wheel_per_s = 10.0;  ///< wheel-speed error rate k_w

  bool IsValid(std::string* error) const;
};

/// The target as the coordination law moves it: where it is on the path and how fast.
struct TargetMotion {
  PathGeometry at;      ///< path geometry at s
  double s_dot = 0.0;   ///< s'
  double s_ddot = 0.0;  ///< s''
};

/// What the robot measures: its pose (possibly noisy) and its wheel speeds.
struct RobotMeasurement {
  Pose2 pose;
  double w_left_radps = 0.0, w_right_radps = 0.0;
};

struct PathFollowingCommand {
  double tau_left_Nm = 0.0, tau_right_Nm = 0.0;
  double v_cmd_mps = 0.0, omega_cmd_radps = 0.0;     ///< v_c, w_c after the clamps
  double x_e_m = 0.0, y_e_m = 0.0, psi_e_rad = 0.0;  ///< Kanayama errors of the measured pose (target minus robot)
  bool clamped = false;                              ///< some clamp acted
};

/// The law above. `model` supplies r, b, M, C, D (its friction is ignored); `limits` v_max and omega_max;
/// `torque_limit_Nm` the torque clamp.
PathFollowingCommand path_following_law(const RobotMeasurement& m, const TargetMotion& target,
                                        const PathFollowingGains& gains, const UnicycleDynamics& model,
                                        const Limits& limits, double torque_limit_Nm);

}  // namespace huygens
