#pragma once
// The identification subcommands of `huygens` (docs/cli.md, docs/identification.md): simulate-log, excite,
// identify. Same pattern as commands.hpp: run_NAME(options, out, err) -> exit code, add_NAME_command(app).
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

#include "huygens/cli/commands.hpp"

namespace huygens {

/// The excitation flags shared by `simulate-log` and `excite` (defaults: estimation/synthetic_log.hpp).
struct ExcitationFlags {
  std::string kind = "multisine";  ///< multisine | steps
  double duration_s = 60.0;        ///< > 0
  double rate_hz = 100.0;          ///< > 0
  double amplitude_Nm = 0.6;       ///< >= 0
  std::uint64_t seed = 1;          ///< excitation and, for simulate-log, jitter and noise
};

/// `huygens simulate-log ROBOT.yaml -o LOG.csv [excitation flags] [--counts-per-rev N] [--jitter S]
/// [--torque-noise X] [--ticks] [--robot-out ROBOT_OUT.yaml]`.
struct SimulateLogCommandOptions {
  std::string robot;  ///< robot file with `robot.dynamics` (docs/scenario.md)
  std::string out_csv;
  ExcitationFlags excitation;
  std::optional<double> counts_per_rev;  ///< overrides robot.encoder.counts_per_rev (default 4096); 0: exact angles
  std::string robot_out;                 ///< when set: the robot file with robot.encoder as logged
  double jitter_s = 1e-3;                ///< timestamps k / rate + U(-jitter, jitter)
  double torque_noise_Nm = 0.01;         ///< sigma of the logged torque's noise
  bool ticks = false;                    ///< write ticks_left,ticks_right instead of phi_left,phi_right
  std::string bag_dir;                   ///< when set: the log also as a rosbag2 JointState bag (sqlite3) there
};

/// Simulates the robot's dynamics under the excitation and writes the log (atomically). 0 or 2 (bad input).
int run_simulate_log(const SimulateLogCommandOptions& options, std::ostream& out, std::ostream& err);
Command add_simulate_log_command(CLI::App& app);

/// `huygens excite -o EXCITATION.csv [excitation flags]`.
struct ExciteCommandOptions {
  std::string out_csv;
  ExcitationFlags excitation;
};

/// Writes t,tau_left,tau_right on the uniform grid k / rate. 0 or 2.
int run_excite(const ExciteCommandOptions& options, std::ostream& out, std::ostream& err);
Command add_excite_command(CLI::App& app);

/// `huygens identify LOG.csv|BAG_DIR --robot ROBOT.yaml -o OUTDIR [--model wheels|unicycle] [--counts-per-rev N]
/// [--motor-constant K] [--input-hold zoh|foh] [--joint-states TOPIC --left-joint NAME --right-joint NAME
/// --receive-time] [--max-iterations N] [--time-budget S] [--no-plot]`.
struct IdentifyCommandOptions {
  std::string log_csv;
  std::string robot;           ///< geometry (its dynamics, if any, are not used); optional for a SysId .json log
  std::string reference;       ///< SysId .json log only: a robot file (model: voltage) simulated beside ours
  double input_delay_s = 0.0;  ///< SysId .json log only: dead time of the voltages for our model [s]
  double skip_onset_s = 0.0;   ///< SysId .json log only: the fit leaves out this long after each step [s]
  std::string out_dir;
  std::string model;  ///< --model; empty: wheels for a CSV log, voltage for a SysId log
  /// > 0: overrides the robot file's robot.encoder.counts_per_rev (0: the robot file's, if any); needed for ticks_*
  /// columns; sets the encoder resolution q of the residual model. After resolve(): the value used.
  double counts_per_rev = 0.0;
  double motor_constant_Nm_per_A = 0.0;  ///< needed for current_* columns; a bag's effort is then a current
  /// --input-hold zoh|foh; empty: the log format's default (SysId voltages and tau_* columns zoh, current_*
  /// columns and a bag's effort foh). After resolve(): the value used.
  std::string input_hold;
  std::string joint_states = "/joint_states";  ///< rosbag2 folder: the sensor_msgs/JointState topic
  std::string left_joint, right_joint;         ///< rosbag2 folder: joint names (both or neither)
  bool receive_time = false;                   ///< rosbag2 folder: time from the receive time, not the header stamp
  int max_iterations = 100;
  double time_budget_s = 30.0;
  double segment_length_s = 0.0;  ///< multiple-shooting segment length [s]; 0: automatic (identification.md, "Segment
                                  ///< length"; a SysId log keeps 1 s)
  bool plot = kFigures;           ///< write identify.png and identify.svg
  bool progress = false;          ///< a line on `err` before and after the fit (set when stderr is a terminal)
};

/// Identifies the model and writes OUTDIR/{robot.yaml, report.json, identify.png, identify.svg}. Returns 0, 2 on
/// bad input (nothing written), 4 when the fit did not converge (report.json and the plot written, no robot.yaml).
int run_identify(const IdentifyCommandOptions& options, std::ostream& out, std::ostream& err);
Command add_identify_command(CLI::App& app);

}  // namespace huygens
