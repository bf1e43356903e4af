#pragma once
// The reference a tracker follows: the virtual target vehicle of the planned-trajectories paper, moving
// exactly along a planned composite path with its exact time-optimal profile (not an interpolated sample).
#include "huygens/model/pose.hpp"
#include "huygens/planner/composite_path.hpp"
#include "huygens/planner/speed_profile.hpp"

namespace huygens {

struct ReferenceState {
  double t_s = 0.0;
  double s_m = 0.0;
  Pose2 pose;
  double v_mps = 0.0, a_mps2 = 0.0;
  double omega_radps = 0.0, alpha_radps2 = 0.0;
  double kappa_per_m = 0.0;
};

class PlannedReference {
 public:
  PlannedReference(CompositePath path, ProfileResult profile) : path_(std::move(path)), profile_(std::move(profile)) {}

  /// State of the target at time t; before 0 the start at rest, after the end the end pose at rest.
  ReferenceState at(double t) const;
  double duration() const { return profile_.duration_s; }
  const CompositePath& path() const { return path_; }
  const ProfileResult& profile() const { return profile_; }

  /// Arc length of the path point nearest to `p`, searched in [s_lo, s_hi] (sampling then golden section).
  double project(const Pose2& p, double s_lo, double s_hi) const;

 private:
  CompositePath path_;
  ProfileResult profile_;
};

/// Tracking errors in the target's frame, eqs. (7)-(8) of the planned-trajectories paper:
/// e_x along the target's heading (positive: the target is ahead), e_y lateral (positive: the target is to
/// the left of the robot's position, in the target's frame), e_theta = theta_t - theta_c wrapped to (-pi, pi].
struct TrackingErrors {
  double e_x_m = 0.0, e_y_m = 0.0, e_theta_rad = 0.0;
};
TrackingErrors tracking_errors(const Pose2& target, const Pose2& robot);

}  // namespace huygens
