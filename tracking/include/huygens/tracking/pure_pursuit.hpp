#pragma once
// Pure pursuit with curvature-regulated speed (after Coulter 1992 and Nav2's Regulated Pure Pursuit,
// Macenski et al. 2023): the controller most users pick today, as the baseline of the comparison.
//  * lookahead L = clamp(lookahead_time * |v|, lookahead_min, lookahead_max) along the path from the
//    point nearest to the robot (searched forward from the last one, so progress is monotone);
//  * curvature to the lookahead point kappa = 2 y_L / L^2 (y_L its lateral offset in the robot's frame);
//  * speed: the time-based target's speed plus k_progress times how far (in arc length) the robot lags
//    it, so that it keeps the schedule the trajectory trackers follow; then reduced on tight curves
//    (v *= r / r_min when r = 1/|kappa| < r_min), by omega_max / |kappa|, and by sqrt(2 a_max d) within d
//    of the path's end or of a stop;
//  * rotate in place toward the lookahead point when it lies more than rotate_threshold off the heading
//    (the turns in place of the composite paths), and keep rotating until it lies within
//    rotate_release (hysteresis: a robot left at rest half-turned would otherwise start off at an angle).
//    The bearing is taken on the branch (mod 2 pi) nearest to the path's own heading change from the robot's
//    heading to the lookahead point's, so that a turn in place of 180 deg or more turns the way the path turns,
//    not the short way back (the controller keeps the robot's heading unwrapped, whether the estimate is).
#include <cmath>
#include <string>

#include "huygens/tracking/controller.hpp"

namespace huygens {

struct PurePursuitGains {
  double lookahead_time_s = 1.5;
  double lookahead_min_m = 0.05;
  double lookahead_max_m = 0.6;
  double regulation_radius_m = 0.3;  ///< r_min
  double k_progress_per_s = 1.0;
  double rotate_threshold_rad = 0.8;
  double rotate_release_rad = 0.05;
  double k_rotate_per_s = 2.0;

  bool IsValid(std::string* error) const;
};

struct PurePursuitInput {
  Pose2 estimate;
  Pose2 lookahead_point;
  double lookahead_m = 0.0;
  double v_planned_mps = 0.0;  ///< the time-based target's speed
  double lag_m = 0.0;          ///< s_target(t) - s_nearest
  double remaining_m = 0.0;    ///< distance to the path's end or the next stop
  bool rotating = false;       ///< rotating in place since the last step
  /// The path's heading at the lookahead point minus the robot's, both unwrapped [rad]: the bearing is taken on
  /// the branch nearest to it. NaN: the principal value (-pi, pi].
  double heading_change_rad = NAN;
};

struct PurePursuitOutput {
  Twist desired;          ///< before shaping
  bool rotating = false;  ///< rotating in place (the controller's state for the next step)
};

/// The law itself (pure): desired twist before shaping.
PurePursuitOutput pure_pursuit_law(const PurePursuitInput& in, const Limits& limits, const PurePursuitGains& gains);

class PurePursuit final : public KinematicController {
 public:
  explicit PurePursuit(const PurePursuitGains& gains = {}) : gains_(gains) {}
  std::string name() const override { return "pure_pursuit"; }
  void reset() override {
    s_near_ = 0.0;
    rotating_ = false;
    heading_known_ = false;
  }
  Twist step(const TrackingContext& ctx) override;

 private:
  PurePursuitGains gains_;
  double s_near_ = 0.0;
  bool rotating_ = false;
  bool heading_known_ = false;
  double heading_rad_ = 0.0;  ///< the estimate's heading, unwrapped from the path's start heading
};

}  // namespace huygens
