#pragma once
// The voltage-driven drivetrain side of WPILib SysId (issue 10, docs/real_logs.md): per side
//      V = kS sgn(v) + kV v + kA a,        v = r phi', a = r phi''  (wheel surface speed and acceleration)
// with V the motor voltage [V], kS [V], kV [V s/m], kA [V s^2/m]. Per wheel angle it is eq. (6) of the
// synchronization paper with the voltage as the input: H = kA r, b = kV r, c = kS (as_wheel_params), which is how
// the plant (plant.hpp) integrates it; the inputs of the plant are then volts, not N m.
#include <limits>
#include <string>

#include "huygens/model/wheel_dynamics.hpp"

namespace huygens {

/// One side: V = kS sgn(v) + kV v + kA a.
struct VoltageSide {
  double kS_V = 0.0;      ///< >= 0
  double kV_Vspm = 1.0;   ///< > 0 [V s/m]
  double kA_Vs2pm = 0.1;  ///< > 0 [V s^2/m]
};

struct VoltageDynamics {
  VoltageSide left, right;
  double wheel_radius_m = 0.0762;  ///< r (robot.wheel_radius): converts wheel angles to distances
  double voltage_limit_V = std::numeric_limits<double>::infinity();  ///< |V| <= limit, applied by simulators

  /// r > 0, then param_table's IsValid (kA, kV > 0, kS >= 0, all finite, limit > 0); otherwise names the first bad one.
  bool IsValid(std::string* error) const;
  /// r = the wheel radius.
  void use_geometry(const DiffDriveGeometry& g) { wheel_radius_m = g.wheel_radius_m; }
  /// The per-wheel-angle parameters of eq. (6) with the voltage as input: H = kA r, b = kV r, c = kS.
  WheelParams as_wheel_params(const VoltageSide& side) const {
    return {side.kA_Vs2pm * wheel_radius_m, side.kV_Vspm * wheel_radius_m, side.kS_V};
  }
  /// Both sides as the wheels model per wheel angle (inputs in V), the voltage limit as its input limit.
  WheelDynamics as_wheels() const {
    WheelDynamics w;
    w.left = as_wheel_params(left);
    w.right = as_wheel_params(right);
    w.torque_limit_Nm = voltage_limit_V;
    return w;
  }
  /// The inverse of as_wheels for wheel radius r: kA = H / r, kV = b / r, kS = c (the limit is left at none).
  static VoltageDynamics from_wheels(const WheelDynamics& w, double r) {
    VoltageDynamics d;
    d.wheel_radius_m = r;
    d.left = {w.left.coulomb_Nm, w.left.viscous_Nms / r, w.left.inertia_kgm2 / r};
    d.right = {w.right.coulomb_Nm, w.right.viscous_Nms / r, w.right.inertia_kgm2 / r};
    return d;
  }
};

/// (kA, kV, kS) left, then right: in the order of the wheels model they map to (H, b, c).
template <>
const ParamTable<VoltageDynamics>& param_table<VoltageDynamics>();

}  // namespace huygens
