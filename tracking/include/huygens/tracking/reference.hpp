#pragma once
// The reference a tracker follows is a MotionReference (model/motion_reference.hpp; the planner's adapters are in
// planner/planned_motion.hpp); here, the tracking errors against it.
#include "huygens/model/motion_reference.hpp"
#include "huygens/model/pose.hpp"

namespace huygens {

/// Tracking errors in the target's frame, eqs. (7)-(8) of the planned-trajectories paper:
/// e_x along the target's heading (positive: the target is ahead), e_y lateral (positive: the target is to
/// the left of the robot's position, in the target's frame), e_theta = theta_t - theta_c wrapped to (-pi, pi].
struct TrackingErrors {
  double e_x_m = 0.0, e_y_m = 0.0, e_theta_rad = 0.0;
};
TrackingErrors tracking_errors(const Pose2& target, const Pose2& robot);

}  // namespace huygens
