#include "huygens/tracking/linear_tracker.hpp"

#include <cmath>
#include <sstream>

namespace huygens {

bool LinearGains::IsValid(std::string* error) const {
  const std::pair<const char*, double> all[] = {{"k_x", k_x_per_s}, {"k_y", k_y_per_ms}, {"k_phi", k_phi_per_s}};
  for (const auto& [name, v] : all) {
    if (!std::isfinite(v) || v < 0.0) {
      if (error) {
        std::ostringstream os;
        os << "linear gain " << name << " " << v << " must be finite and >= 0";
        *error = os.str();
      }
      return false;
    }
  }
  return true;
}

Twist linear_law(const TrackingErrors& e, const MotionState& target, const LinearGains& g) {
  return {target.v_mps + g.k_x_per_s * e.e_x_m,
          target.omega_radps + g.k_y_per_ms * e.e_y_m + g.k_phi_per_s * e.e_theta_rad};
}

Twist LinearTracker::step(const TrackingContext& ctx) {
  const MotionState target = ctx.reference->at(ctx.t_s);
  const Twist desired = linear_law(tracking_errors(target.pose, ctx.estimate), target, gains_);
  return shape_command(desired, ctx.previous_command, ctx.limits, ctx.dt_s);
}

}  // namespace huygens
