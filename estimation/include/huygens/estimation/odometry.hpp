#pragma once
// Wheel odometry with the exact arc update of the planned-trajectories paper, eqs. (5)-(6).
//
// From the wheel angle increments over one sample, ds = R (dphi_R + dphi_L)/2 and dtheta = R (dphi_R -
// dphi_L)/l_A. If the robot moved on a circular arc (constant v and omega over the sample) the pose update
// is exact:  x += ds/dtheta (sin(theta + dtheta) - sin theta),  y -= ds/dtheta (cos(theta + dtheta) - cos theta);
// for |dtheta| below tol::kAngleEps the straight update with the mid-sample heading is used (its error is
// O(ds dtheta^2), below round-off there).
#include "huygens/model/diff_drive.hpp"
#include "huygens/model/pose.hpp"

namespace huygens {

/// Pose after wheel increments (dphi_left, dphi_right) [rad] from `pose`.
Pose2 odometry_update(const Pose2& pose, const DiffDriveGeometry& geometry, double dphi_left_rad,
                      double dphi_right_rad);

/// Incremental odometry from absolute wheel angles (e.g. encoder readings converted to radians).
class Odometry {
 public:
  Odometry(const DiffDriveGeometry& geometry, const Pose2& start, double phi_left_rad, double phi_right_rad)
      : geometry_(geometry), pose_(start), phi_left_(phi_left_rad), phi_right_(phi_right_rad) {}

  /// Integrates the motion since the last reading; returns the new pose estimate.
  const Pose2& update(double phi_left_rad, double phi_right_rad);
  const Pose2& pose() const { return pose_; }

 private:
  DiffDriveGeometry geometry_;
  Pose2 pose_;
  double phi_left_ = 0.0, phi_right_ = 0.0;
};

}  // namespace huygens
