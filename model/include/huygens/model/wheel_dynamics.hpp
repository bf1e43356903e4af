#pragma once
// Robot dynamics: the two plants of the papers ([Nijmeijer 2004], [Ghommam 2010]; docs/references.md), shared by the
// simulator and the identification (estimation/identify.hpp), which evaluates them on ceres::Jet, hence the templates.
//
// 1. Per-wheel plant, [Nijmeijer 2004, eq. (6)] with C_i = 0 (its wheels are decoupled):
//      H_i phi_i'' + b_i phi_i' + c_i sgn(phi_i') = tau_i,   i = left, right,
//    H_i > 0 the wheel's inertia [kg m^2], b_i >= 0 viscous [N m s/rad], c_i >= 0 Coulomb [N m].
// 2. Coupled unicycle, [Ghommam 2010, eq. (1)], nu = (w_R, w_L):
//      M nu' + C(eta') nu + D nu + F_fric = F,   M = [[m11, m12], [m12, m11]],  C = [[0, c psi'], [-c psi', 0]],
//      psi' = r (w_R - w_L) / (2 b),  c = r^2 m_c a / (2 b),  D = diag(d11, d22).
//    F_fric is the paper's friction on the body velocities, [F_v; T_w] = [a1 sgn(v) + b1 v; a2 sgn(w) + b2 w] with
//    v = r (w_R + w_L)/2 and w = psi', mapped to wheel torques by virtual work (F_v v + T_w w = f_R w_R + f_L w_L):
//      f_R = (r/2) F_v + (r/(2b)) T_w,   f_L = (r/2) F_v - (r/(2b)) T_w.
//    Note: D and (b1, b2) together give only three independent viscous coefficients (both diagonals and the
//    off-diagonal r^2 (b1 - b2/b^2)/4): one direction of (d11, d22, b1, b2) is structurally unidentifiable.
//
// Coulomb sign: sgn(x) exactly when the smoothing width is 0, tanh(x / width) otherwise (width in wheel speed,
// rad/s; for the unicycle sgn(v) = sgn(w_R + w_L) and sgn(w) = sgn(w_R - w_L) are smoothed as
// tanh((w_R + w_L) / (2 width)) and tanh((w_R - w_L) / (2 width))).
//
// State order everywhere: x = (phi_L, phi_R, w_L, w_R) [rad, rad/s]; torques (tau_L, tau_R) [N m].
//
// Each model's parameters, their robot-file keys, units and bounds are its ParamTable (dynamics_params.hpp).
#include <cmath>
#include <limits>
#include <string>

#include "huygens/model/diff_drive.hpp"
#include "huygens/model/dynamics_params.hpp"

namespace huygens {

/// sgn(x) for width == 0, tanh(x / width) for width > 0 (width in the units of x).
template <typename T>
T coulomb_sign(const T& x, double width) {
  using std::tanh;
  if (width > 0.0) return tanh(x / width);
  if (x > T(0.0)) return T(1.0);
  if (x < T(0.0)) return T(-1.0);
  return T(0.0);
}

/// One wheel of eq. (6).
struct WheelParams {
  double inertia_kgm2 = 0.5;  ///< H_i > 0
  double viscous_Nms = 0.0;   ///< b_i >= 0 [N m s / rad]
  double coulomb_Nm = 0.0;    ///< c_i >= 0
};

/// Two decoupled wheels of eq. (6). Default: the synchronization paper's H1 = 0.50 (left), H2 = 0.52 (right).
struct WheelDynamics {
  WheelParams left{0.50, 0.0, 0.0};
  WheelParams right{0.52, 0.0, 0.0};
  double torque_limit_Nm = std::numeric_limits<double>::infinity();  ///< |tau_i| <= limit, applied by simulators

  /// True when H > 0 and every friction >= 0 and finite, limit > 0; otherwise names the first bad one
  /// (param_table's IsValid).
  bool IsValid(std::string* error) const;
  /// Per wheel angle, eq. (6) needs no geometry: nothing to set.
  void use_geometry(const DiffDriveGeometry&) {}
};

/// The coordination paper's friction on body velocities (Section 6: a1 = 0.05, a2 = 0.25, b1 = 0.01, b2 = 0.3).
struct BodyFriction {
  double a1_N = 0.0;     ///< Coulomb on v
  double b1_Nspm = 0.0;  ///< viscous on v [N s/m]
  double a2_Nm = 0.0;    ///< Coulomb on omega
  double b2_Nms = 0.0;   ///< viscous on omega [N m s/rad]
};

/// Eq. (1) of the coordination paper in wheel coordinates.
struct UnicycleDynamics {
  double wheel_radius_m = 0.15;  ///< r
  double half_track_m = 0.75;    ///< b: half the distance between the wheels
  double m11_kgm2 = 0.0;
  double m12_kgm2 = 0.0;       ///< may be negative; M positive definite: m11 > |m12|
  double coriolis_kgm2 = 0.0;  ///< c = r^2 m_c a / (2 b)
  double d11_Nms = 0.0;        ///< damping of the right wheel
  double d22_Nms = 0.0;        ///< damping of the left wheel
  BodyFriction friction;
  double torque_limit_Nm = std::numeric_limits<double>::infinity();  ///< |tau_i| <= limit, applied by simulators

  /// r, b > 0, then param_table's IsValid (bounds, M positive definite, limit > 0); otherwise names the first bad one.
  bool IsValid(std::string* error) const;
  /// r = the wheel radius, b = half the track width.
  void use_geometry(const DiffDriveGeometry& g) {
    wheel_radius_m = g.wheel_radius_m;
    half_track_m = 0.5 * g.track_width_m;
  }
};

/// (H, b, c) left, then right: wheel_accelerations' p (robot.yaml: H_left, viscous_left, coulomb_left, ...).
template <>
const ParamTable<WheelDynamics>& param_table<WheelDynamics>();
/// (m11, m12, c, d11, d22, a1, b1, a2, b2): unicycle_accelerations' p; b1 held (see the note on D above); M definite.
template <>
const ParamTable<UnicycleDynamics>& param_table<UnicycleDynamics>();

/// The inertial parameters of the coordination paper's Table 1 (SI) and the formulas below eq. (1).
struct UnicycleInertia {
  double r = 0.15, b = 0.75, a = 0.3, m_c = 30.0, m_w = 1.0, I_c = 15.625, I_w = 0.005, I_m = 0.0025;

  /// m = m_c + 2 m_w, I = m_c a^2 + 2 m_w b^2 + I_c + 2 I_m, m11 = r^2 (m b^2 + I)/(4 b^2) + I_w,
  /// m12 = r^2 (m b^2 - I)/(4 b^2), c = r^2 m_c a / (2 b); damping and friction as given.
  UnicycleDynamics to_dynamics(double d11_Nms, double d22_Nms, const BodyFriction& friction) const;
};

/// Table 1's robot (m11 = 0.37955, m12 = -0.01455, c = 0.135) with the damping d11 = 0.20, d22 = 0.22 N m s
/// (the paper's values are lost in the extraction; these are ours) and Section 6's friction.
UnicycleDynamics table1_unicycle();

/// The synchronization paper's wheel robot (H1 = 0.50, H2 = 0.52) with the friction our tests state:
/// b = 0.05, 0.06 N m s, c = 0.10, 0.12 N m (the paper's plant (22) has none).
WheelDynamics synchronization_wheels();

/// Wheel accelerations (w_L', w_R') of eq. (6). p = (H_L, b_L, c_L, H_R, b_R, c_R).
template <typename T>
void wheel_accelerations(const T* p, const T* w, const T* tau, double width, T* dw) {
  dw[0] = (tau[0] - p[1] * w[0] - p[2] * coulomb_sign(w[0], width)) / p[0];
  dw[1] = (tau[1] - p[4] * w[1] - p[5] * coulomb_sign(w[1], width)) / p[3];
}

/// Wheel accelerations (w_L', w_R') of eq. (1). p = (m11, m12, c, d11, d22, a1, b1, a2, b2); r, b the geometry.
template <typename T>
void unicycle_accelerations(const T* p, const T* w, const T* tau, double r, double b, double width, T* dw) {
  const T& wl = w[0];
  const T& wr = w[1];
  const T psi_dot = (r / (2.0 * b)) * (wr - wl);
  const T v = (0.5 * r) * (wr + wl);
  const T f_v = p[5] * coulomb_sign(T(wr + wl), 2.0 * width) + p[6] * v;
  const T t_w = p[7] * coulomb_sign(T(wr - wl), 2.0 * width) + p[8] * psi_dot;
  const T f_r = (0.5 * r) * f_v + (r / (2.0 * b)) * t_w;
  const T f_l = (0.5 * r) * f_v - (r / (2.0 * b)) * t_w;
  const T g_r = tau[1] - p[2] * psi_dot * wl - p[3] * wr - f_r;  // row 1 of eq. (1)
  const T g_l = tau[0] + p[2] * psi_dot * wr - p[4] * wl - f_l;  // row 2
  const T det = p[0] * p[0] - p[1] * p[1];
  dw[1] = (p[0] * g_r - p[1] * g_l) / det;
  dw[0] = (p[0] * g_l - p[1] * g_r) / det;
}

/// One classical RK4 step of length dt on x = (phi_L, phi_R, w_L, w_R) with the torques held constant (zero-order
/// hold); `accel(w, dw)` gives the wheel accelerations for wheel speeds w.
template <typename T, typename Accel>
void rk4_step(const Accel& accel, T* x, double dt) {
  T k[4][4];
  T xs[4];
  const double c[4] = {0.0, 0.5, 0.5, 1.0};
  for (int s = 0; s < 4; ++s) {
    for (int i = 0; i < 4; ++i) xs[i] = s == 0 ? x[i] : x[i] + (c[s] * dt) * k[s - 1][i];
    k[s][0] = xs[2];
    k[s][1] = xs[3];
    accel(xs + 2, k[s] + 2);
  }
  for (int i = 0; i < 4; ++i) x[i] += (dt / 6.0) * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
}

}  // namespace huygens
