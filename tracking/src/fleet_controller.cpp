#include "huygens/tracking/fleet_controller.hpp"

#include <algorithm>
#include <cmath>

#include "huygens/model/csv.hpp"

namespace huygens {
namespace {

/// Clamps *x to +-limit; the derivative *dx becomes 0 where it does. True when it clamped.
bool clamp_with_rate(double limit, double* x, double* dx) {
  if (std::abs(*x) <= limit) return false;
  *x = std::copysign(limit, *x);
  *dx = 0.0;
  return true;
}

}  // namespace

bool PathFollowingGains::IsValid(std::string* error) const {
  const std::pair<const char*, double> gains[] = {
      {"k1", k1_per_s}, {"k2", k2_per_m2}, {"k3", k3_per_s}, {"k_wheel", k_wheel_per_s}};
  for (const auto& [name, value] : gains) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      if (error)
        *error = std::string("path-following gain ") + name + " " + format_csv_number(value) + " must be positive";
      return false;
    }
  }
  return true;
}

PathFollowingCommand path_following_law(const RobotMeasurement& m, const TargetMotion& target,
                                        const PathFollowingGains& g, const UnicycleDynamics& model,
                                        const Limits& limits, double torque_limit_Nm) {
  const double r = model.wheel_radius_m, b = model.half_track_m;
  const PathGeometry& p = target.at;
  const double c = std::cos(m.pose.theta_rad), n = std::sin(m.pose.theta_rad);
  const double dx = p.x_m - m.pose.x_m, dy = p.y_m - m.pose.y_m;
  const double xe = c * dx + n * dy, ye = -n * dx + c * dy, pe = wrap_angle(p.psi_rad - m.pose.theta_rad);
  const double v = 0.5 * r * (m.w_right_radps + m.w_left_radps);
  const double w = (r / (2.0 * b)) * (m.w_right_radps - m.w_left_radps);

  // Target speed and turn rate, and their derivatives through s'' and the path's d/ds.
  const double sd = target.s_dot, sdd = target.s_ddot;
  const double vr = p.sigma * sd, wr = p.dpsi * sd;
  const double vr_dot = p.dsigma * sd * sd + p.sigma * sdd, wr_dot = p.ddpsi * sd * sd + p.dpsi * sdd;

  // Kinematic law and the error dynamics along the measured motion.
  const double cpe = std::cos(pe), spe = std::sin(pe);
  double vc = vr * cpe + g.k1_per_s * xe;
  double wc = wr + g.k2_per_m2 * vr * ye + g.k3_per_s * spe;
  const double xe_dot = w * ye - v + vr * cpe, ye_dot = -w * xe + vr * spe, pe_dot = wr - w;
  double vc_dot = vr_dot * cpe - vr * spe * pe_dot + g.k1_per_s * xe_dot;
  double wc_dot = wr_dot + g.k2_per_m2 * (vr_dot * ye + vr * ye_dot) + g.k3_per_s * cpe * pe_dot;
  PathFollowingCommand out;
  out.clamped = clamp_with_rate(limits.v_max_mps, &vc, &vc_dot);
  out.clamped = clamp_with_rate(limits.omega_max_radps, &wc, &wc_dot) || out.clamped;

  // Wheel level: nu_c = B^-1 (v_c, w_c), z = nu - nu_c, a = nu_c' - k_w z.
  const double wr_c = (vc + b * wc) / r, wl_c = (vc - b * wc) / r;
  const double ar = (vc_dot + b * wc_dot) / r - g.k_wheel_per_s * (m.w_right_radps - wr_c);
  const double al = (vc_dot - b * wc_dot) / r - g.k_wheel_per_s * (m.w_left_radps - wl_c);
  // B^T (x_e, sin psi_e / k2): the cross terms of V_k' cancelled at the torque level.
  const double g1 = xe, g2 = spe / g.k2_per_m2;
  const double bt_r = 0.5 * r * g1 + (r / (2.0 * b)) * g2, bt_l = 0.5 * r * g1 - (r / (2.0 * b)) * g2;
  // F = M a + C(psi') nu + D nu + B^T g, rows (right, left) as in eq. (1).
  double tau_r = model.m11_kgm2 * ar + model.m12_kgm2 * al + model.coriolis_kgm2 * w * m.w_left_radps +
                 model.d11_Nms * m.w_right_radps + bt_r;
  double tau_l = model.m12_kgm2 * ar + model.m11_kgm2 * al - model.coriolis_kgm2 * w * m.w_right_radps +
                 model.d22_Nms * m.w_left_radps + bt_l;
  if (std::abs(tau_r) > torque_limit_Nm || std::abs(tau_l) > torque_limit_Nm) out.clamped = true;
  tau_r = std::clamp(tau_r, -torque_limit_Nm, torque_limit_Nm);
  tau_l = std::clamp(tau_l, -torque_limit_Nm, torque_limit_Nm);
  out.tau_right_Nm = tau_r;
  out.tau_left_Nm = tau_l;
  out.v_cmd_mps = vc;
  out.omega_cmd_radps = wc;
  out.x_e_m = xe;
  out.y_e_m = ye;
  out.psi_e_rad = pe;
  return out;
}

}  // namespace huygens
