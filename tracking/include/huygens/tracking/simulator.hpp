#pragma once
// Closed-loop simulation of a kinematic tracker on a differential-drive robot.
//
// Each sample T_s: encoders are read (model/encoder.hpp: true wheel angles quantised to counts, optional seeded
// Gaussian noise), odometry (eqs. 5-6) updates the estimate, the controller commands a twist from the estimate,
// and the drives follow it within the actuator limits: over the sample v and omega ramp linearly from
// their current values to the command (constant a and alpha), so the true motion never exceeds a limit.
// A command the drives cannot follow exactly (beyond v_max/omega_max, or a change beyond a_max T_s /
// alpha_max T_s) is clipped and counted. The pose is integrated over each sample by the unicycle interval
// integration (model/unicycle_interval.hpp: composite Gauss-Legendre, theta quadratic in time) with the fewest
// panels whose proven error bound under the actuator limits is <= tol::kPoseQuadrature_m = 1e-16 m per sample
// (one panel at T_s = 0.02 s and the paper's limits): exact to round-off. A run has sample_count(duration +
// settle_time, T_s) + 1 samples (model/sampling.hpp).
//
// The controller is told the encoders' resolution as bands (TrackingContext::heading_band_rad and
// position_band_m). Odometry starts from the true pose; its heading is (R/l_A) times the change of the
// wheel-angle difference since the first reading, its distance travelled R/2 times the change of their sum.
// Each reading is quantised down by less than one count c, so the change of each wheel's error lies in
// (-c, c): the heading's in (-2c, 2c) R/l_A, the distance's in (-c, c) R. With encoder noise sigma (four
// readings enter) each band adds three standard deviations: 3 (2 sigma) R/l_A and 3 sigma R. The position
// also drifts with the heading error (at most 2c R/l_A per metre travelled), which no band bounds.
//
// The plant (issue 18) is a DrivePlant (model/drive_plant.hpp): the kinematic one above by default, or the robot's
// dynamics with a wheel-speed servo and imperfections. Odometry and the controllers use the nominal geometry.
// The estimator is the same for every controller (Estimator): the odometry pose, or the banded pose (BandedPose,
// bang_bang.hpp: the robot's commanded motion kept within the encoders' bands around the odometry), which the
// loop computes from the command it issued.
#include <vector>

#include "huygens/model/diff_drive.hpp"
#include "huygens/model/drive_plant.hpp"
#include "huygens/model/encoder.hpp"
#include "huygens/model/status.hpp"
#include "huygens/model/trajectory.hpp"
#include "huygens/model/trajectory_check.hpp"
#include "huygens/tracking/controller.hpp"

namespace huygens {

/// What the controllers see as the pose (tracking.estimator).
enum class Estimator {
  kOdometry,  ///< wheel odometry from the encoders
  kBanded,    ///< BandedPose around the odometry (bang_bang.hpp)
};
/// "odometry", "banded".
const char* to_string(Estimator estimator);
bool parse_estimator(const std::string& text, Estimator* out);

struct SimulationOptions {
  double sample_time_s = 0.02;         ///< T_s, > 0
  Pose2 start_offset;                  ///< robot's start pose in the frame of the reference's start pose
  EncoderSpec encoder;                 ///< the wheel encoders (model/encoder.hpp); 0 counts: exact angles
  double settle_time_s = 5.0;          ///< simulated time after the reference ends
  double divergence_distance_m = 1.0;  ///< a position error beyond this ends the run as diverged
  double settle_lateral_m = 0.01;      ///< settling: |e_y| below this ...
  double settle_heading_rad = 0.05;    ///< ... and |e_theta| below this for the rest of the run
  double goal_position_m = 0.02;       ///< completion: within this of the end pose ...
  double goal_heading_rad = 0.05;      ///< ... and this of its heading, after the reference ended
  Estimator estimator = Estimator::kOdometry;
  /// The plant; its `encoder` and servo.command_period_s are replaced by `encoder` and sample_time_s.
  PlantOptions plant;
  /// A dynamics run whose servo saturates in more than this fraction of its ticks ends kNotConverged, in [0, 1].
  double saturated_fraction_max = 0.5;

  bool IsValid(std::string* error) const;
};

/// One sample of a run: the true state at t (v, omega at t; a, alpha over [t, t + T_s]), the estimate,
/// the command issued at t, the target and the true errors.
struct TrackingSample {
  double t_s = 0.0;
  Pose2 truth;
  double v_mps = 0.0, omega_radps = 0.0, a_mps2 = 0.0, alpha_radps2 = 0.0;
  double phi_left_rad = 0.0, phi_right_rad = 0.0;
  Pose2 estimate;
  Twist command;
  MotionState target;
  TrackingErrors errors;  ///< of the true pose against the target
};

struct TrackingMetrics {
  double rms_lateral_m = 0.0, max_lateral_m = 0.0, max_heading_rad = 0.0;
  double settling_time_s = 0.0;    ///< NaN when the errors never settle
  double completion_time_s = 0.0;  ///< NaN when the goal is not reached
  TrackingErrors final_errors;
  double final_position_error_m = 0.0;
  int clipped_commands = 0;
};

struct SimulationResult {
  Status status;  ///< kNotConverged when the run diverged (with where and when)
  std::vector<TrackingSample> samples;
  TrackingMetrics metrics;
  ServoStats servo;  ///< the wheel-speed servo's counts (dynamics plant; zeros for the kinematic one)
  /// The servo saturated in more than options.saturated_fraction_max of its ticks (status kNotConverged says so).
  bool saturated = false;
  Trajectory truth() const;  ///< the true motion as a Trajectory (for the checker)
};

/// The metrics of a run's samples (their errors and true poses) against a reference that ends at `goal` after
/// `reference_duration_s`, with the settling and goal thresholds of `options`; clipped_commands is left 0.
/// simulate_tracking uses it; public for other closed loops (the CLI's synchronization runs).
TrackingMetrics tracking_metrics(const std::vector<TrackingSample>& samples, const Pose2& goal,
                                 double reference_duration_s, const SimulationOptions& options);

/// The plant a loop drives: options.plant with options.encoder and the sample time as its command period.
PlantOptions loop_plant_options(const SimulationOptions& options);

/// The checker's options for a run's true motion (SimulationResult::truth()): it has no s or kappa of its own, so the
/// limits and the consistency of x, y, theta with v, omega are checked (`row_base` as for a file: 2 after a header).
CheckOptions truth_check_options(std::size_t row_base = 0);

SimulationResult simulate_tracking(const MotionReference& reference, const DiffDriveGeometry& geometry,
                                   const Limits& actuator_limits, KinematicController& controller,
                                   const SimulationOptions& options = {});

}  // namespace huygens
