#include "huygens/model/limits.hpp"

#include <cmath>
#include <sstream>

#include "huygens/model/diff_drive.hpp"

namespace huygens {
namespace {

bool positive_finite(const char* name, double value, const char* unit, std::string* error) {
  if (std::isfinite(value) && value > 0.0) return true;
  if (error) {
    std::ostringstream os;
    os << name << " " << value << " " << unit << " must be a positive finite number";
    *error = os.str();
  }
  return false;
}

}  // namespace

bool Limits::IsValid(std::string* error) const {
  return positive_finite("v_max", v_max_mps, "m/s", error) && positive_finite("a_max", a_max_mps2, "m/s^2", error) &&
         positive_finite("omega_max", omega_max_radps, "rad/s", error) &&
         positive_finite("alpha_max", alpha_max_radps2, "rad/s^2", error);
}

bool DiffDriveGeometry::IsValid(std::string* error) const {
  return positive_finite("wheel_radius", wheel_radius_m, "m", error) &&
         positive_finite("track_width", track_width_m, "m", error);
}

}  // namespace huygens
