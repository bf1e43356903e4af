#include "huygens/model/wheel_dynamics.hpp"

#include <cmath>
#include <sstream>

namespace huygens {
namespace {

bool check(bool ok, const char* name, double value, const char* rule, std::string* error) {
  if (ok) return true;
  if (error) {
    std::ostringstream s;
    s << name << " " << value << " " << rule;
    *error = s.str();
  }
  return false;
}

bool positive(const char* name, double v, std::string* e) {
  return check(std::isfinite(v) && v > 0.0, name, v, "must be positive and finite", e);
}
bool nonnegative(const char* name, double v, std::string* e) {
  return check(std::isfinite(v) && v >= 0.0, name, v, "must be >= 0 and finite", e);
}

}  // namespace

bool WheelDynamics::IsValid(std::string* error) const {
  return positive("left inertia [kg m^2]", left.inertia_kgm2, error) &&
         nonnegative("left viscous friction [N m s]", left.viscous_Nms, error) &&
         nonnegative("left Coulomb friction [N m]", left.coulomb_Nm, error) &&
         positive("right inertia [kg m^2]", right.inertia_kgm2, error) &&
         nonnegative("right viscous friction [N m s]", right.viscous_Nms, error) &&
         nonnegative("right Coulomb friction [N m]", right.coulomb_Nm, error) &&
         check(torque_limit_Nm > 0.0, "torque limit [N m]", torque_limit_Nm, "must be positive", error);
}

bool UnicycleDynamics::IsValid(std::string* error) const {
  if (!(positive("wheel radius [m]", wheel_radius_m, error) && positive("half track [m]", half_track_m, error) &&
        positive("m11 [kg m^2]", m11_kgm2, error)))
    return false;
  if (!check(std::isfinite(m12_kgm2) && m11_kgm2 > std::abs(m12_kgm2), "m12 [kg m^2]", m12_kgm2,
             "must satisfy |m12| < m11 (M positive definite)", error))
    return false;
  return check(std::isfinite(coriolis_kgm2), "coriolis c [kg m^2]", coriolis_kgm2, "must be finite", error) &&
         nonnegative("d11 [N m s]", d11_Nms, error) && nonnegative("d22 [N m s]", d22_Nms, error) &&
         nonnegative("friction a1 [N]", friction.a1_N, error) &&
         nonnegative("friction b1 [N s/m]", friction.b1_Nspm, error) &&
         nonnegative("friction a2 [N m]", friction.a2_Nm, error) &&
         nonnegative("friction b2 [N m s]", friction.b2_Nms, error) &&
         check(torque_limit_Nm > 0.0, "torque limit [N m]", torque_limit_Nm, "must be positive", error);
}

UnicycleDynamics UnicycleInertia::to_dynamics(double d11_Nms, double d22_Nms, const BodyFriction& friction) const {
  const double m = m_c + 2.0 * m_w;
  const double inertia = m_c * a * a + 2.0 * m_w * b * b + I_c + 2.0 * I_m;
  UnicycleDynamics d;
  d.wheel_radius_m = r;
  d.half_track_m = b;
  d.m11_kgm2 = r * r * (m * b * b + inertia) / (4.0 * b * b) + I_w;
  d.m12_kgm2 = r * r * (m * b * b - inertia) / (4.0 * b * b);
  d.coriolis_kgm2 = r * r * m_c * a / (2.0 * b);
  d.d11_Nms = d11_Nms;
  d.d22_Nms = d22_Nms;
  d.friction = friction;
  return d;
}

UnicycleDynamics table1_unicycle() { return UnicycleInertia{}.to_dynamics(0.20, 0.22, {0.05, 0.01, 0.25, 0.3}); }

WheelDynamics synchronization_wheels() {
  WheelDynamics w;
  w.left = {0.50, 0.05, 0.10};
  w.right = {0.52, 0.06, 0.12};
  return w;
}

}  // namespace huygens
