#pragma once
// Controller interfaces. A kinematic tracker maps (time, pose estimate, previous command, reference) to a
// body twist command; the wheel-torque controllers of the synchronization paper (a later issue) get their
// own interface at the torque level. Each law itself is a pure function of its inputs and gains
// (linear_law, pure_pursuit_law); the classes only keep the controller's own state.
#include <memory>
#include <string>

#include "huygens/model/limits.hpp"
#include "huygens/model/pose.hpp"
#include "huygens/tracking/reference.hpp"

namespace huygens {

struct TrackingContext {
  double t_s = 0.0;
  double dt_s = 0.02;                          ///< sample time
  Pose2 estimate;                              ///< the controller sees only the estimate (odometry)
  Twist previous_command;                      ///< what it commanded one sample ago (the drives track it exactly)
  const MotionReference* reference = nullptr;  ///< what to follow (never null during a run)
  Limits limits;                               ///< actuator limits the command must respect
  /// The sensor's resolution, as bands around the estimate (0: exact or unknown; the simulator derives them
  /// from the encoders, simulator.hpp): |true heading - estimate.theta_rad| <= heading_band_rad, and the
  /// distance travelled since the start is known within position_band_m.
  double heading_band_rad = 0.0;
  double position_band_m = 0.0;
};

class KinematicController {
 public:
  virtual ~KinematicController() = default;
  virtual std::string name() const = 0;
  /// Called once before a run.
  virtual void reset() {}
  /// The command for the next sample; must lie within ctx.limits (shape_command does this).
  virtual Twist step(const TrackingContext& ctx) = 0;
};

/// Clamps a desired twist so that |v| <= v_max, |omega| <= omega_max and the change from `previous` over
/// dt respects a_max and alpha_max: the command the drives can follow exactly over the next sample.
Twist shape_command(const Twist& desired, const Twist& previous, const Limits& limits, double dt_s);

}  // namespace huygens
