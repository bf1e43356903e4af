#pragma once
// Identification of a robot's dynamics (model/plant.hpp) from a wheel log (docs/identification.md).
//
// 1. Equation error (the initial guess): wheel speeds and accelerations from a centred (zero-phase) local cubic
//    fit of the angles over +-filter_half_window samples on the logged, non-uniform timestamps; the model is
//    linear in its parameters, solved by least squares and clamped to the physical bounds.
// 2. Output error (Ceres): multiple shooting over segments of `segment_length_s`; each segment's initial state
//    (phi_L, phi_R, w_L, w_R) is a parameter block; the model is integrated on the logged timestamps (`substeps`
//    RK4 steps per interval, the input between samples as IdentifyOptions::input_hold says); residuals (phi_sim -
//    phi_meas) / sigma with sigma = q / sqrt(12) (q the encoder resolution); soft continuity between segments:
//    continuity_weight * defect / sigma on the angles and continuity_weight * defect * dt_mean / sigma on the speeds.
//    Automatic differentiation. Bounds: H_i > 0, friction and damping >= 0, and M positive definite by optimising
//    lambda_+- = m11 +- m12 > 0 (M's eigenvalues). Coulomb sgn(w) is smoothed as tanh(w / coulomb_width_radps)
//    (wheel_dynamics.hpp). Unicycle: D and (b1, b2) give only three viscous coefficients, so b1 is held at the initial
//    guess's value (0 without one) and reported as not identifiable; d11, d22, b2 then absorb it (wheel_dynamics.hpp).
// 3. Uncertainty: a cluster-robust (sandwich) covariance with the shooting segments as clusters, which allows for
//    residuals correlated within a segment (the input noise acts as process noise); when its J^T J is singular,
//    ceres::Covariance (SPARSE_QR; DENSE_SVD pseudo-inverse when rank-deficient) scaled by the residual variance
//    2 cost / (residuals - parameters), which assumes white residuals (kept as std_white: docs/identification.md).
//    std > identifiable_rel_std |value| means "not identifiable from this log".
// Model kVoltage (voltage_dynamics.hpp): the log's inputs are volts; it is fitted as the wheels model per wheel
// angle (H = kA r, b = kV r, c = kS with r = geometry.wheel_radius_m) and reported as kA, kV, kS.
// 4. Fit quality: the last held_out_fraction of the log is not fitted; from the state there (measured angle,
//    filtered speed) the estimate is simulated over it; NRMSE = RMS(error) / std(measured) of angles and speeds.
//
// Inter-sample behaviour (IdentifyOptions::input_hold, as MATLAB iddata's InterSample): kZeroOrder holds u_k over
// [t_k, t_{k+1}) (a command: SysId voltages, simulate-log's torques; plant.hpp's step_plant); kFirstOrder takes
// u(t) linear between the samples (samples of a continuous signal: efforts, currents). Used by all three steps:
// the equation-error regression pairs the filtered derivatives at t_k with the centred held input
// (u_{k-1} + u_k) / 2 (zoh) or with u_k (foh); the output-error and held-out integrations evaluate the input at
// each RK4 stage's time (foh) or hold it (zoh).
//
// Refusals (identify_checks.hpp, docs/identification.md "Refusals"): before fitting, a log that does not excite
// what is identified is refused (kBadInput); after fitting, a sign-inverted log, a failed evaluation, a non-physical
// estimate or a held-out misfit (kNotConverged). IdentifyReport::refusal names the cause, `checks` the measures.
//
// Parameters: the model's ParamTable (model/dynamics_params.hpp) gives their order, names, robot-file keys, units,
// bounds (positive: >= kPositiveFloor in the fit, non-negative: >= 0, finite: free) and which are held; a
// DefinitePair is optimised as its eigenvalues (the unicycle's M above).
//
// Deadline (IdentifyOptions::deadline, model/deadline.hpp): polled between blocks of rows of the derivative filter,
// before and at every iteration of the output-error fit (Ceres max_solver_time_in_seconds from remaining_s() and an
// IterationCallback that stops on expiry or cancellation, keeping the last iterate), and before the covariance
// and the held-out fit, which are skipped once it has expired. The report then says kDeadline and what it holds.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "huygens/estimation/identify_checks.hpp"
#include "huygens/estimation/wheel_log.hpp"
#include "huygens/model/deadline.hpp"
#include "huygens/model/diff_drive.hpp"
#include "huygens/model/plant.hpp"

namespace huygens {

/// How a logged input behaves between its samples (see "Inter-sample behaviour" above).
enum class InputHold {
  kZeroOrder,   ///< "zoh": held from t_k to t_{k+1}
  kFirstOrder,  ///< "foh": linear from u_k at t_k to u_{k+1} at t_{k+1}
};
/// "zoh", "foh".
const char* to_string(InputHold hold);
/// "zoh" or "foh"; false otherwise.
bool parse_input_hold(const std::string& text, InputHold* out);

struct IdentifyOptions {
  DynamicsModel model = DynamicsModel::kWheels;
  DiffDriveGeometry geometry{0.04, 0.29};        ///< unicycle: r = wheel radius, b = track / 2
  double coulomb_width_radps = 1e-3;             ///< tanh smoothing width of sgn(w) (bias: docs/identification.md)
  int substeps = 2;                              ///< RK4 steps per logged interval (stiff near w = 0 for a small width)
  InputHold input_hold = InputHold::kZeroOrder;  ///< the inputs between samples (see above)
  double segment_length_s = 0.0;                 ///< multiple-shooting segment length; 0: automatic_segment_length_s
  double continuity_weight = 1.0;                ///< soft continuity weight (see above)
  double held_out_fraction = 0.2;                ///< last part of the log kept for validation
  int filter_half_window = 8;                    ///< equation-error derivative filter, samples each side
  double angle_noise_rad = 0.0;  ///< residual sigma; 0: q / sqrt(12) from the log (kUnknownAngleNoise_rad if unknown)
  int max_iterations = 100;
  /// Wall-clock budget of the whole identification (and cancellation); default: none. See "Deadline" above.
  Deadline deadline;
  double identifiable_rel_std = 0.2;
  bool output_error = true;  ///< false: the equation-error estimate alone
  /// false: fit a log the excitation checks refuse (identify_checks.hpp); the measures are still reported. The
  /// checks after the fit always apply.
  bool check_excitation = true;
  std::optional<RobotDynamics> initial_guess;  ///< skips the equation-error guess when given

  bool IsValid(std::string* error) const;
};

/// Lower bound of a positive parameter in the fit [kg m^2] (an inertia H_i, kA r for the voltage model, M's
/// eigenvalues m11 +- m12): the equation-error guess is clamped to it and the output-error fit bounded by it.
inline constexpr double kPositiveFloor = 1e-6;
/// The residual sigma [rad] when neither IdentifyOptions::angle_noise_rad nor the log's resolution gives one.
inline constexpr double kUnknownAngleNoise_rad = 1e-3;

struct ParameterEstimate {
  std::string name;  ///< the library's name (ParamTable): "left.inertia_kgm2", "m12_kgm2"
  std::string key;   ///< its robot.yaml key: "H_left", "m12"
  std::string unit;  ///< "kg m^2"
  double value = 0.0;
  double std = 0.0;        ///< infinity when not estimated (held, no covariance); cluster-robust (step 3 above)
  double std_white = 0.0;  ///< the white-residual std sigma^2 (J^T J)^-1 Ceres gives, for comparison
  double initial = 0.0;    ///< equation-error (or given) initial value
  bool identifiable = false;
  bool held = false;  ///< held at `initial` (ParamField::held)
};

/// How identify() ended (as Ceres' TerminationType, for the whole identification).
enum class IdentifyTermination {
  kConverged,          ///< the output-error fit converged
  kEquationErrorOnly,  ///< IdentifyOptions::output_error is false: the equation-error estimate, as asked
  kNoConvergence,      ///< the fit used max_iterations without converging: the estimate is its last iterate
  kDeadline,           ///< the deadline expired or was cancelled: the report holds what was reached then
  kFailedEvaluation,   ///< Ceres FAILURE: the model could not be evaluated (non-finite at the guess, too many
                       ///< invalid steps); the estimate is the initial guess, no covariance
  kRefused,            ///< a check refused the log before the output-error fit (IdentifyReport::refusal)
};

/// "converged", "equation_error_only", "no_convergence", "deadline", "failed_evaluation", "refused".
const char* to_string(IdentifyTermination termination);

struct SolverSummary {
  IdentifyTermination termination = IdentifyTermination::kConverged;
  std::string detail;  ///< Ceres' TerminationType: CONVERGENCE, NO_CONVERGENCE, ... (EQUATION_ERROR_ONLY, DEADLINE)
  bool hit_deadline = false;         ///< the deadline expired before identify() finished (termination kDeadline)
  bool covariance_computed = false;  ///< false: every std is infinity (no fit, deadline, failed fit)
  int iterations = 0;
  double time_s = 0.0;
  double initial_cost = 0.0, final_cost = 0.0;
  int num_segments = 0;
  double segment_length_s = 0.0;  ///< the segment length used (the automatic one when the option is 0)
  bool covariance_rank_deficient = false;

  /// The estimate is usable as it is: the fit converged, or the equation-error estimate was all that was asked.
  bool converged() const {
    return termination == IdentifyTermination::kConverged || termination == IdentifyTermination::kEquationErrorOnly;
  }
};

struct HeldOutFit {
  static constexpr double kNotComputed = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> t_s;
  std::vector<double> speed_measured_left, speed_measured_right;  ///< filtered from the angles [rad/s]
  std::vector<double> speed_simulated_left, speed_simulated_right;
  /// NaN when the held-out fit was not run (held_out_fraction 0, no valid estimate, the deadline): t_s is then empty.
  double nrmse_angle_left = kNotComputed, nrmse_angle_right = kNotComputed;
  double nrmse_speed_left = kNotComputed, nrmse_speed_right = kNotComputed;
};

struct IdentifyReport {
  Status status;  ///< kNotConverged: `estimate` holds what the solver returned (solver.termination says why)
  RobotDynamics estimate;
  RobotDynamics equation_error;  ///< the initial guess (or the given one)
  /// In param_table order; empty when the deadline expired before the equation-error guess was complete.
  std::vector<ParameterEstimate> parameters;
  double residual_sigma_rad = 0.0;  ///< RMS of the weighted residuals times sigma
  HeldOutFit held_out;
  SolverSummary solver;
  InputHold input_hold = InputHold::kZeroOrder;      ///< the inter-sample behaviour used
  IdentifyRefusal refusal = IdentifyRefusal::kNone;  ///< why the estimate was refused (status says it in a line)
  IdentifyChecks checks;                             ///< the measures the refusals were decided on
};

/// Identifies `options.model` from `log`. kBadInput for invalid options or a log too short for the parameters.
IdentifyReport identify(const WheelLog& log, const IdentifyOptions& options);

/// The automatic multiple-shooting segment length (IdentifyOptions::segment_length_s = 0; docs/identification.md,
/// "Segment length"). Each segment's initial angle and speed are free, so a segment carries information on the
/// dynamics (H, friction) only through the curvature of its angles, the motion the model integrates beyond the
/// straight line its free state already fits; at constant acceleration a over a segment of length T that is the
/// chord deviation phi(t + T/2) - (phi(t) + phi(t + T)) / 2 = -a T^2 / 8. The rule: T is the shortest segment whose
/// RMS chord deviation over the fitted rows, for each wheel, is kSegmentCurvatureSigmas times the angle noise
/// sigma (q / sqrt(12)), the noise's own share removed; i.e. T ~ sqrt(8 K sigma / a_rms), so T grows as sqrt(q):
/// 4x coarser counts, 2x longer segments. Clamped to [kMinSegmentLength_s, min(kMaxSegmentLength_s, fitted
/// duration / kMinSegments)]. Measured from the angles alone: no derivative filter, no model, no parameter guess.
double automatic_segment_length_s(const WheelLog& log, std::size_t n_fit, double sigma_rad);
inline constexpr double kSegmentCurvatureSigmas = 175.0;  ///< K of the rule above (choice: docs/identification.md)
inline constexpr double kMinSegmentLength_s = 0.25;
inline constexpr double kMaxSegmentLength_s = 8.0;
inline constexpr double kMinSegments = 8.0;  ///< the covariance's clusters (S / (S - 1) correction) need several

/// The names of a model's parameters (6 wheels, 9 unicycle, 6 voltage) in report order (its ParamTable's).
std::vector<std::string> parameter_names(DynamicsModel model);
/// The parameters of `dynamics` in parameter_names order.
std::vector<double> parameter_values(const RobotDynamics& dynamics);

}  // namespace huygens
