#include "huygens/estimation/odometry.hpp"

#include <cmath>

#include "huygens/model/tolerances.hpp"

namespace huygens {

Pose2 odometry_update(const Pose2& pose, const DiffDriveGeometry& g, double dphi_left_rad, double dphi_right_rad) {
  const double ds = 0.5 * g.wheel_radius_m * (dphi_right_rad + dphi_left_rad);
  const double dtheta = g.wheel_radius_m * (dphi_right_rad - dphi_left_rad) / g.track_width_m;
  Pose2 next = pose;
  if (std::abs(dtheta) > tol::kAngleEps) {
    const double r = ds / dtheta;  // eq. (5): exact on a circular arc
    next.x_m += r * (std::sin(pose.theta_rad + dtheta) - std::sin(pose.theta_rad));
    next.y_m -= r * (std::cos(pose.theta_rad + dtheta) - std::cos(pose.theta_rad));
  } else {  // eq. (6): straight motion
    const double mid = pose.theta_rad + 0.5 * dtheta;
    next.x_m += ds * std::cos(mid);
    next.y_m += ds * std::sin(mid);
  }
  next.theta_rad += dtheta;
  return next;
}

const Pose2& Odometry::update(double phi_left_rad, double phi_right_rad) {
  pose_ = odometry_update(pose_, geometry_, phi_left_rad - phi_left_, phi_right_rad - phi_right_);
  phi_left_ = phi_left_rad;
  phi_right_ = phi_right_rad;
  return pose_;
}

}  // namespace huygens
