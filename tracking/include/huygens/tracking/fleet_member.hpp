#pragma once
// One robot of a fleet, as simulate_fleet (fleet.hpp) and the fleet-member process (`huygens node fleet-member`,
// docs/ros2.md) both run it: its plant (the dynamic unicycle (1), RK4 with the torques held over each sample), its
// path-following law (fleet_controller.hpp) on its measured pose, its coordination law (fleet_coordination.hpp) from
// its own s_i and the latest messages of its neighbours, and its own metrics and recorded samples. The member knows
// nothing of how the messages travel (a MessageChannel in process, DDS between processes): the caller hands it the sum
// of its neighbours' s~_j = s_j - d_j(t) (neighbour_s_tilde) and their count. Per sample t_k:
//   message(t_k) -> (the caller delivers) -> control(t_k, sum, degree) -> record(k, t_k) -> integrate().
// Cost per sample: O(1) plus the plant's sub-steps; no allocation except the recorded samples.
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "huygens/model/plant.hpp"
#include "huygens/tracking/fleet.hpp"
#include "huygens/tracking/window_stats.hpp"

namespace huygens {

/// What one robot's record step found (simulate_fleet combines the robots' into its divergence message).
enum class FleetMemberHealth {
  kOk,
  kTooFar,     ///< the robot is more than divergence_position_m from its target
  kNotFinite,  ///< a state or command is not finite
};

class FleetMember {
 public:
  /// True pose and wheel speeds of the robot.
  struct Body {
    double x = 0.0, y = 0.0, psi = 0.0, wl = 0.0, wr = 0.0;
  };
  /// Robot `i` (0-based, id i + 1) of `options` at t = 0 (at rest at its start; its neighbours' initial messages are
  /// initial_message()). `options` must be valid (FleetOptions::Validate) and outlive the member.
  FleetMember(const FleetOptions& options, int i);

  int index() const { return i_; }
  /// What this robot's neighbours know of it before the first delivery (the hand-shake at start).
  FleetMessage initial_message() const;
  /// (1) What it sends at t: {id, t, s_i(t), s_i' of the previous sample}.
  FleetMessage message(double t_s) const;
  /// s~_j at t of a message received from robot `j` (0-based): s_j, or s_j + s_j' (t - stamp) when the options
  /// predict neighbours, less the scheduled offset d_j(t) (known to every robot).
  double neighbour_s_tilde(const FleetMessage& m, int j, double t_s) const;
  /// (3) Coordination rates and torques at t from `neighbour_s_tilde_sum` = sum of neighbour_s_tilde over the
  /// `degree` neighbours it uses.
  void control(double t_s, double neighbour_s_tilde_sum, int degree);
  /// The true errors (4), metrics over [metrics_from_s, end] and (every record_every-th k) the recorded sample.
  /// `why` is set (one line naming the robot, the value and t) unless kOk.
  FleetMemberHealth record(long long k, double t_s, std::string* why);
  /// (4) The plant over one sample with the torques held; s, xi, theta^ by explicit Euler.
  void integrate();

  double s() const { return coord_.s; }
  double d() const { return d_[0]; }  ///< d_i at the last control()
  /// The metrics so far, RMS values included.
  FleetRobotMetrics metrics() const;
  const std::vector<FleetSample>& samples() const { return samples_; }
  /// Moves the recorded samples out (the member records on into an empty list).
  std::vector<FleetSample> take_samples() { return std::move(samples_); }

 private:
  const FleetOptions* o_;
  int i_;
  RobotDynamics plant_;     ///< the true dynamics
  UnicycleDynamics model_;  ///< the controller's model: the plant without body friction
  int substeps_ = 1;
  double h_s_ = 0.0;  ///< RK4 step
  Body body_;
  CoordinationState coord_;
  double s_dot_ = 0.0;  ///< s_i' of the last control()
  std::mt19937_64 noise_rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::array<double, 3> d_{};  ///< d_i, d_i', d_i'' at the last control()
  double psi_d_prev_ = 0.0;
  bool first_ = true;
  PathFollowingCommand cmd_;
  CoordinationRates rates_;
  PathGeometry geo_;
  FleetRobotMetrics metrics_;
  WindowStats pos_rms_, head_rms_;  ///< over [metrics_from_s, end]: absent (NaN) while empty
  std::vector<FleetSample> samples_;
};

}  // namespace huygens
