#pragma once
// What `huygens track` and `huygens compare` share: the set-up (the scenario with every flag applied, the
// reference planned under the reference limits), one closed-loop run per controller, and its files
// (tracking.csv, summary.json). The commands themselves are cmd_track.cpp and cmd_compare.cpp.
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "huygens/cli/commands.hpp"
#include "huygens/cli/output.hpp"
#include "huygens/model/csv.hpp"
#include "huygens/model/trajectory_check.hpp"
#include "huygens/planner/path_builder.hpp"
#include "huygens/planner/planned_motion.hpp"
#include "huygens/plot/plot.hpp"
#include "huygens/scenario/scenario.hpp"
#include "huygens/tracking/simulator.hpp"
#include "huygens/tracking/wheel_reference.hpp"
#include "huygens/tracking/wheel_simulator.hpp"

namespace CLI {
class App;
}

namespace huygens {

/// tracking.csv's first data row is line 2 (after the header): the checker's row_base for its messages.
inline constexpr std::size_t kCsvLineOfFirstRow = 2;

/// Declares subcommand `name` with SCENARIO, -o/--out, --sample-time, --counts-per-rev, --gains and --no-plot
/// (which skips FIGURE.png and FIGURE.svg), writing into `*options` (which must outlive the parse).
CLI::App* add_tracking_subcommand(CLI::App& app, const std::string& name, const std::string& description,
                                  const std::string& figure, TrackingCommandOptions* options);

/// Declares --sample-time, --counts-per-rev and --gains (TrackingFlags) on `sub`.
void add_tracking_flags(CLI::App* sub, TrackingFlags* flags);

/// Writes the status's message as one line to `err`; returns its exit code.
int report_failure(std::ostream& err, const Status& status);

/// The values used and the reference every controller follows.
struct TrackSetup {
  std::string scenario_file;
  Scenario scenario;      ///< tracking.* overridden by the flags
  BuildPathResult built;  ///< the path, planned under scenario.tracking.reference_limits
  /// The reference every controller follows: reference.time_law on the path, or its time-optimal profile under the
  /// reference limits (planner/planned_motion.hpp).
  std::shared_ptr<const MotionReference> reference;

  /// The duration of the reference the run follows [s].
  double reference_duration() const { return reference->duration(); }
  /// Where that reference ends.
  Pose2 reference_end_pose() const { return reference->end_pose(); }
};

/// Validates the flags (no file needed), loads the scenario, applies the flags (the gains file over
/// tracking.gains) and `controller` (when not empty) over its tracking block, then plans the reference. `command`
/// prefixes flag messages
/// ("track: --sample-time -1 s must be positive"). kBadInput, or the planner's kNoSolution.
Status prepare_tracking(const std::string& command, const std::string& scenario_file, const TrackingFlags& flags,
                        const std::string& controller, TrackSetup* setup);

/// Fails when the reference's duration plus the settling time at `sample_time_s` gives more samples than a run may
/// have; the message names what makes the run long (the settling time or the reference), not only the sample time.
Status check_sample_count(const std::string& command, double reference_s, double settle_s, double sample_time_s);

/// One controller's run.
struct ControllerRun {
  std::string controller;
  SimulationResult result;  ///< for synchronization: the body motion of `wheels` in the same form
  CheckReport report;       ///< check_trajectory of result.truth() against the actuator limits (row_base 2: CSV lines)
  std::optional<WheelSimResult> wheels;  ///< the torque-level run of the synchronization controller

  bool diverged() const { return result.status.code == StatusCode::kNotConverged; }
  /// "saturated" (not converged: the dynamic plant's servo saturated), "diverged" (whatever else is violated),
  /// "violation" (the true motion fails the checker: a bug, or for synchronization the torque-level motion exceeds
  /// the limits) or "ok".
  const char* status_name() const;
  /// Empty when ok; else where and how it diverged, or (not diverged) the checker's first violation.
  std::string message() const;
};

/// Runs `controller` (a name of kTrackingControllers, or kSynchronizationController) on the set-up's reference.
ControllerRun run_controller(const TrackSetup& setup, const std::string& controller);

// track_sync.cpp: the synchronization controller (docs/synchronization.md).
/// After the path is built: checks robot.dynamics, the gains and the options the torque-level loop does not
/// have (start_offset) and fills the controller's model from robot.dynamics. kBadInput with one line.
Status prepare_synchronization(const std::string& command, TrackSetup* setup);
/// simulate_synchronization on setup.reference; the body motion also in run.result, checked against the limits.
ControllerRun run_synchronization(const TrackSetup& setup);
/// Appends phi_left_ref, phi_right_ref, e_left, e_right, epsilon, tau_left, tau_right, omega_err_left,
/// omega_err_right to a synchronization run's tracking table.
void add_synchronization_columns(const WheelSimResult& wheels, CsvTable* table);

/// tracking.csv: t,x,y,theta,v,omega,a,alpha (true state), x_ref,y_ref,theta_ref,v_ref,omega_ref,
/// e_x,e_y,e_theta, x_est,y_est,theta_est, v_cmd,omega_cmd, phi_left,phi_right.
CsvTable tracking_table(const SimulationResult& result);

/// summary.json of one run (docs/cli.md lists every key).
std::string track_summary_json(const TrackSetup& setup, const ControllerRun& run);

/// Stages CONTROLLER_DIR/tracking.csv and CONTROLLER_DIR/summary.json (`prefix` "" or "linear/").
Status stage_run_files(OutputDir& dir, const std::string& prefix, const TrackSetup& setup, const ControllerRun& run);

/// tracking.png / tracking.svg: the path to scale, errors, v and omega against time.
plot::Figure track_figure(const TrackSetup& setup, const ControllerRun& run);
/// paper_figures.png / .svg: the six panels of the planned-trajectories paper's figures, y(x), x(t), y(t),
/// v(t), omega(t), phi(t), each with the reference overlaid.
plot::Figure paper_figure(const TrackSetup& setup, const ControllerRun& run);

/// synchronization.png / .svg (plot_sync.cpp): e_1, e_2, epsilon, the torques and the observers' errors over the
/// first 2 s of a synchronization run (run.wheels must be set).
plot::Figure synchronization_figure(const TrackSetup& setup, const ControllerRun& run);

/// comparison.md and comparison.csv: one row per run.
std::string comparison_markdown(const TrackSetup& setup, const std::vector<ControllerRun>& runs);
/// `servo`: the dynamic plant's columns peak_drive_input (V or N m) and saturated_fraction too.
std::string comparison_csv(const std::vector<ControllerRun>& runs, bool servo = false);
/// comparison.png / comparison.svg: every true path over the reference, e_y and e_theta against time.
plot::Figure compare_figure(const TrackSetup& setup, const std::vector<ControllerRun>& runs);

}  // namespace huygens
