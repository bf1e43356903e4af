#include "huygens/model/voltage_dynamics.hpp"

#include <cmath>
#include <sstream>

namespace huygens {
namespace {

bool check(bool ok, const std::string& name, double value, const char* rule, std::string* error) {
  if (ok) return true;
  if (error) {
    std::ostringstream s;
    s << name << " " << value << " " << rule;
    *error = s.str();
  }
  return false;
}

bool side_ok(const char* side, const VoltageSide& s, std::string* e) {
  const std::string n(side);
  return check(std::isfinite(s.kS_V) && s.kS_V >= 0.0, n + " kS [V]", s.kS_V, "must be >= 0 and finite", e) &&
         check(std::isfinite(s.kV_Vspm) && s.kV_Vspm > 0.0, n + " kV [V s/m]", s.kV_Vspm, "must be positive and finite",
               e) &&
         check(std::isfinite(s.kA_Vs2pm) && s.kA_Vs2pm > 0.0, n + " kA [V s^2/m]", s.kA_Vs2pm,
               "must be positive and finite", e);
}

}  // namespace

bool VoltageDynamics::IsValid(std::string* error) const {
  return side_ok("left", left, error) && side_ok("right", right, error) &&
         check(std::isfinite(wheel_radius_m) && wheel_radius_m > 0.0, "wheel radius [m]", wheel_radius_m,
               "must be positive and finite", error) &&
         check(voltage_limit_V > 0.0, "voltage limit [V]", voltage_limit_V, "must be positive", error);
}

}  // namespace huygens
