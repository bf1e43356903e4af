#pragma once
// SE(2) pose and body twist. Frames follow ROS REP-103: x forward, y left, theta counter-clockwise [rad].
#include <cmath>

namespace huygens {

struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double theta_rad = 0.0;  ///< unwrapped heading: continuous along a path, not reduced to (-pi, pi]
};

/// Body twist of a differential drive: forward speed and yaw rate.
struct Twist {
  double v_mps = 0.0;
  double omega_radps = 0.0;
};

/// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a) {
  const double two_pi = 2.0 * M_PI;
  a = std::fmod(a + M_PI, two_pi);
  if (a < 0) a += two_pi;
  return a - M_PI;
}

/// Pose `b` expressed in the frame of pose `a` (a^-1 * b); the heading difference is not wrapped.
inline Pose2 relative_pose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.theta_rad), s = std::sin(a.theta_rad);
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  return {c * dx + s * dy, -s * dx + c * dy, b.theta_rad - a.theta_rad};
}

/// Pose `b`, given in the frame of pose `a`, in the frame `a` is given in (a * b): the inverse of relative_pose.
inline Pose2 compose_pose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.theta_rad), s = std::sin(a.theta_rad);
  return {a.x_m + c * b.x_m - s * b.y_m, a.y_m + s * b.x_m + c * b.y_m, a.theta_rad + b.theta_rad};
}

}  // namespace huygens
