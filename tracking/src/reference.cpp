#include "huygens/tracking/reference.hpp"

#include <cmath>

namespace huygens {

TrackingErrors tracking_errors(const Pose2& target, const Pose2& robot) {
  const double dx = target.x_m - robot.x_m, dy = target.y_m - robot.y_m;
  const double c = std::cos(target.theta_rad), s = std::sin(target.theta_rad);
  return {dx * c + dy * s, -dx * s + dy * c, wrap_angle(target.theta_rad - robot.theta_rad)};
}

}  // namespace huygens
