#pragma once
// Coordinated path following of a fleet in closed-loop simulation (coordination paper, ../shared/papers/README.md
// §3; docs/fleet.md). Every robot is the dynamic unicycle (1) (model/wheel_dynamics.hpp, integrated by RK4 with the
// torques held over each sample), runs the path-following law of fleet_controller.hpp on its measured pose (seeded
// Gaussian noise on x and y) and wheel speeds, and moves its virtual target by the coordination law of
// fleet_coordination.hpp from its own s_i and what its neighbours sent it through a MessageChannel (delay, loss).
// The plant's body friction (a1, b1, a2, b2) is unknown to the controllers.
//
// Each sample t_k: (1) every robot sends {id, t_k, s_i(t_k), s_i' of the previous sample}; (2) the channel delivers
// what is due by t_k (with tau = 0 that is this sample's messages); (3) every robot computes its coordination rates
// and torques; (4) the plants advance over [t_k, t_k + T] and s, xi, theta^ by explicit Euler. Cost per sample:
// O(robots + edges). A run diverges (Status kNotConverged, `diverged`) when a robot's distance to its target or an
// edge's coordination error |s_i - s_j - (d_i - d_j)| exceeds its bound, or a state is not finite.
#include <cstdint>
#include <utility>
#include <vector>

#include "huygens/model/limits.hpp"
#include "huygens/model/pose.hpp"
#include "huygens/model/status.hpp"
#include "huygens/model/wheel_dynamics.hpp"
#include "huygens/tracking/fleet_comm.hpp"
#include "huygens/tracking/fleet_controller.hpp"
#include "huygens/tracking/fleet_coordination.hpp"
#include "huygens/tracking/fleet_path.hpp"
#include "huygens/tracking/window_stats.hpp"

namespace huygens {

/// The size of a run is bounded before it starts (FleetOptions::Validate), so that its time and memory follow from
/// its inputs (docs/reliability.md, "Bounded time and memory"): at most kMaxFleetEdges undirected edges (a complete
/// graph on 1,415 robots), at most kMaxFleetRecordedRows recorded robot samples (about 0.2 kB each: 1 GB), at most
/// kMaxFleetWork units of work (one unit: one robot's plant sub-step or one directed edge's message in one sample)
/// and at most kMaxFleetQueuedMessages messages in flight in the delayed channel.
inline constexpr long long kMaxFleetEdges = 1'000'000;
inline constexpr double kMaxFleetRecordedRows = 5e6;
inline constexpr double kMaxFleetWork = 2e9;
inline constexpr double kMaxFleetQueuedMessages = 1e7;

struct FleetRobotSpec {
  FleetPath path;
  Pose2 start;      ///< true pose at t = 0 (at rest)
  double s0 = 0.0;  ///< the target's path parameter at t = 0
};

struct FleetOptions {
  std::vector<FleetRobotSpec> robots;        ///< robot i has id i + 1; robot 1 (index 0) is the leader
  std::vector<std::pair<int, int>> edges;    ///< undirected, 0-based; must connect the robots
  UnicycleDynamics plant = default_plant();  ///< every robot's true dynamics (friction included)
  Limits limits{3.0, 3.0, 2.0, 6.0};         ///< v_max and omega_max bound the kinematic commands
  PathFollowingGains path_following;
  CoordinationGains coordination;
  LeaderSpeed leader;
  FormationSchedule formation;
  double position_noise_std_m = 0.0;  ///< std of the Gaussian noise on measured x and y
  std::uint64_t noise_seed = 1;
  ChannelOptions channel;
  bool predict_neighbours = false;  ///< use s_j + s_j' (t - stamp) for a received message
  double duration_s = 60.0;
  double sample_time_s = 0.01;            ///< controller and channel period T
  double max_step_s = 2e-3;               ///< RK4 step bound of the plant
  double divergence_position_m = 50.0;    ///< distance robot-target beyond which the run diverged
  double divergence_coordination = 50.0;  ///< |s_i - s_j - (d_i - d_j)| beyond which it diverged
  double metrics_from_s = 0.0;            ///< RMS errors are over [metrics_from_s, end]
  int record_every = 1;                   ///< keep every k-th sample (>= 1); 0: keep none (benchmarks)

  /// Table 1's robot (m11 = 0.37955, m12 = -0.01455) with model/'s damping, no friction and a 20 N m torque limit.
  static UnicycleDynamics default_plant();
  Status Validate() const;
  /// The size bounds above (called by Validate): kBadInput naming duration, sample time, robots and edges and the
  /// size they imply.
  Status check_size() const;
};

/// One recorded sample of one robot. e_x, e_y, e_theta are the paper's (4): R^T(psi)(eta - eta_d(s)).
struct FleetSample {
  double t_s = 0.0;
  Pose2 truth;                                         ///< theta unwrapped
  double x_d_m = 0.0, y_d_m = 0.0, theta_d_rad = 0.0;  ///< target (theta_d unwrapped)
  double e_x_m = 0.0, e_y_m = 0.0, e_theta_rad = 0.0;
  double v_mps = 0.0, omega_radps = 0.0, w_left_radps = 0.0, w_right_radps = 0.0;
  double tau_left_Nm = 0.0, tau_right_Nm = 0.0, v_cmd_mps = 0.0, omega_cmd_radps = 0.0;
  double s = 0.0, s_dot = 0.0, xi = 0.0, theta_hat = 0.0, v_L_hat_mps = 0.0, d = 0.0;
};

struct FleetRobotMetrics {
  double final_position_error_m = 0.0, final_heading_error_rad = 0.0;
  /// over [metrics_from_s, end]; NaN (absent, window_stats.hpp) when the run ended before metrics_from_s
  double rms_position_error_m = kAbsentMetric, rms_heading_error_rad = kAbsentMetric;
  double max_abs_tau_Nm = 0.0, max_abs_v_cmd_mps = 0.0, max_abs_omega_cmd_radps = 0.0;
  long long clamped_samples = 0;
  double final_theta_hat = 0.0;
};

struct FleetEdgeMetrics {
  int i = 0, j = 0;                                                 ///< 0-based
  double final_error = 0.0;                                         ///< s_i - s_j - (d_i - d_j) at the end
  double rms_error = kAbsentMetric, max_abs_error = kAbsentMetric;  ///< over [metrics_from_s, end]; NaN: empty
};

struct FleetResult {
  Status status;  ///< kBadInput (nothing run) or kNotConverged when diverged
  bool diverged = false;
  double end_time_s = 0.0;                        ///< last simulated time
  std::vector<std::vector<FleetSample>> samples;  ///< per robot, the recorded samples
  std::vector<std::vector<double>> edge_s_diff;   ///< per recorded sample, per edge: s_i - s_j
  std::vector<std::vector<double>> edge_d_diff;   ///< per recorded sample, per edge: d_i - d_j
  std::vector<FleetRobotMetrics> robots;
  std::vector<FleetEdgeMetrics> edges;
  long long messages_lost = 0;
};

FleetResult simulate_fleet(const FleetOptions& options);

}  // namespace huygens
