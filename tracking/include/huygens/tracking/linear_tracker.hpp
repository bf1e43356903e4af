#pragma once
// Method B of the planned-trajectories paper (after Kanayama / Kriegman-Triendl), eq. (11):
//   v = v_t + K_x e_x,   omega = omega_t + K_y e_y + K_phi e_theta,
// with the errors (7)-(8) of the robot's estimate against the virtual target, the command then shaped
// within the actuator limits (rates included). The paper chooses the gains by hand; the defaults below are
// ours (critically damped lateral dynamics at the paper's 0.1 m/s target speed: K_y ~ K_phi^2 / 4 v ...,
// chosen by simulation on the paper's path, see docs/tracking.md).
#include <string>

#include "huygens/tracking/controller.hpp"

namespace huygens {

struct LinearGains {
  double k_x_per_s = 1.0;    ///< K_x [1/s]
  double k_y_per_ms = 4.0;   ///< K_y [rad/(m s)]
  double k_phi_per_s = 2.0;  ///< K_phi [1/s]

  bool IsValid(std::string* error) const;
};

/// The law (11) itself: desired twist before shaping.
Twist linear_law(const TrackingErrors& e, const MotionState& target, const LinearGains& gains);

class LinearTracker final : public KinematicController {
 public:
  explicit LinearTracker(const LinearGains& gains = {}) : gains_(gains) {}
  std::string name() const override { return "linear"; }
  Twist step(const TrackingContext& ctx) override;

 private:
  LinearGains gains_;
};

}  // namespace huygens
