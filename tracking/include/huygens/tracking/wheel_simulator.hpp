#pragma once
// Torque-level closed loop of the synchronization controller (docs/synchronization.md).
//
// Each sample T: the encoders read the true wheel angles (model/encoder.hpp: quantised down to whole counts, 0 counts:
// exact; optional seeded noise),
// the controller (synchronization.hpp) computes the torques from those readings and its observers, the torques are
// clamped to the plant's torque limit (clamps are counted) and held over the sample, and the plant
// H_i phi_i'' + b_i phi_i' + c_i sgn(phi_i') = tau_i (model/wheel_dynamics.hpp, friction the controller need not know)
// is integrated by `plant_substeps` classical RK4 steps. The body pose follows from the true wheel increments of every
// RK4 step by the exact arc update (estimation/odometry.hpp, eqs. (4)-(5)); its error is that of treating the wheel
// speeds as constant over one RK4 step. The body starts at the reference's start pose, at rest, with the wheels at
// phi_d(0) + initial_error (the paper's e(0) = (0.2, 0.1) rad), and the observers at the first readings.
#include <vector>

#include "huygens/model/encoder.hpp"
#include "huygens/model/status.hpp"
#include "huygens/model/wheel_dynamics.hpp"
#include "huygens/tracking/simulator.hpp"
#include "huygens/tracking/synchronization.hpp"
#include "huygens/tracking/window_stats.hpp"

namespace huygens {

struct WheelSimOptions {
  WheelDynamics plant;                       ///< the true wheels (default: the paper's H, no friction, no torque limit)
  int plant_substeps = 4;                    ///< RK4 steps per sample, >= 1
  double coulomb_width_radps = 0.01;         ///< tanh smoothing of the plant's sgn (0: exact sgn)
  EncoderSpec encoder{0.0};                  ///< the wheel encoders (model/encoder.hpp); default exact angles
  double initial_error_rad[2] = {0.0, 0.0};  ///< e(0) = phi(0) - phi_d(0), left and right
  double settle_time_s = 0.0;                ///< simulated time after the reference ends
  double threshold_rad = 0.01;               ///< |e_i|, |eps| bound for the settling times
  double divergence_rad = 100.0;             ///< |e_i| beyond this ends the run as diverged

  bool IsValid(std::string* error) const;
};

/// One sample (index 0 = left, 1 = right); torques as commanded at t, before the torque limit.
struct WheelSimSample {
  double t_s = 0.0;
  double phi_true_rad[2] = {0, 0}, phi_meas_rad[2] = {0, 0}, phi_hat_rad[2] = {0, 0};
  double omega_true_radps[2] = {0, 0}, omega_hat_radps[2] = {0, 0};
  double phi_ref_rad[2] = {0, 0};      ///< phi_d
  double phi_nominal_rad[2] = {0, 0};  ///< phi_r of (17)
  double tau_Nm[2] = {0, 0};
  double e_rad[2] = {0, 0};  ///< measured phi - phi_d (what the controller sees)
  double eps_rad = 0.0;
  double kappa_ref_per_m = 0.0;  ///< the reference's curvature (the c_i of this sample come from it)
  Pose2 pose, ref_pose;
  TrackingErrors errors;  ///< of the true pose against the reference pose (reference.hpp)
};

/// Every maximum over a window ("after 2 s", "after 1 s") is NaN (absent, window_stats.hpp) when the run ended before
/// the window began; a run without samples has every figure NaN.
struct WheelSimMetrics {
  double eps0_rad = kAbsentMetric;        ///< eps at t = 0
  double peak_torque_Nm = kAbsentMetric;  ///< max |tau_i| commanded
  double e_settle_s = kAbsentMetric;      ///< first time after which |e_1|, |e_2| < threshold for the rest (NaN: never)
  double eps_settle_s = kAbsentMetric;    ///< same for |eps|
  double max_abs_e_after_2s_rad = kAbsentMetric;  ///< max |e_i| over t >= 2 s
  double max_abs_eps_rad = kAbsentMetric, max_abs_eps_after_1s_rad = kAbsentMetric;
  double max_velocity_error_radps = kAbsentMetric;  ///< max |phi^'_i - phi_i'| over the run
  double max_velocity_error_after_1s_radps = kAbsentMetric;
  double max_cross_track_m = kAbsentMetric, rms_cross_track_m = kAbsentMetric, max_heading_rad = kAbsentMetric;
  TrackingErrors final_errors;
  int clamped_torques = 0;  ///< samples where a torque hit the plant's limit
};

struct WheelSimResult {
  Status status;                                     ///< kNotConverged when |e_i| passed divergence_rad (with when)
  CouplingForm coupling = CouplingForm::kCurvature;  ///< the form the run used (kAuto resolved for the path)
  std::vector<WheelSimSample> samples;
  WheelSimMetrics metrics;
};

WheelSimResult simulate_synchronization(const MotionReference& reference, const DiffDriveGeometry& geometry,
                                        const SynchronizationOptions& controller, const WheelSimOptions& options = {});

/// The body motion of a torque-level run in the form of the kinematic loop's (simulator.hpp), so that both are
/// written, checked and compared alike: per sample v, omega from the true wheel speeds (a, alpha their forward
/// differences over the sample, 0 at the last), the estimate by odometry (eqs. (5)-(6)) on the measured angles from
/// the true start, the "command" the observers' estimated twist (the controller commands torques, not a twist), the
/// target the reference's state; status the run's; metrics tracking_metrics against the reference's end with the
/// thresholds of `thresholds`, clipped_commands the clamped torques.
SimulationResult body_motion(const WheelSimResult& run, const MotionReference& reference,
                             const DiffDriveGeometry& geometry, const SimulationOptions& thresholds);

/// Metrics of a run's samples (used by simulate_synchronization; public for logs).
WheelSimMetrics synchronization_metrics(const std::vector<WheelSimSample>& samples, double threshold_rad);

}  // namespace huygens
