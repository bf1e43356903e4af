#pragma once
// The subcommands of `huygens`. Each lives in its own cli/commands/cmd_NAME.cpp with two functions:
//   run_NAME(options, out, err) -> exit code: the command itself, callable from tests without a process;
//   add_NAME_command(app)       -> Command:   declares the subcommand and its flags on the CLI11 app.
// main.cpp lists the add_*_command functions and runs the one the user chose. A later subcommand
// (tune, fleet) adds one pair here and one line there; simulate-log, excite and identify are declared in
// huygens/cli/identify_commands.hpp.
// Exit codes (docs/design.md): 0 ok, 1 violation, 2 bad input, 3 no solution, 4 not converged.
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "huygens/config.hpp"

namespace CLI {
class App;
}

namespace huygens {

/// The default of every command's `plot` option: figures are written when this build has them
/// (HUYGENS_WITH_PLOTS, huygens/config.hpp); without them a command writes no PNG or SVG file.
inline constexpr bool kFigures = HUYGENS_HAS_PLOTS;

/// A declared subcommand: `app` is set once CLI11 parsed it; `run` then does the work and returns the exit code.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// `--v-max X --a-max X --omega-max X --alpha-max X`: each given flag overrides the scenario's limit of
/// the same name (cli/commands/limit_flags.hpp declares and applies them).
struct LimitFlags {
  std::optional<double> v_max_mps;
  std::optional<double> a_max_mps2;
  std::optional<double> omega_max_radps;
  std::optional<double> alpha_max_radps2;
};

/// `huygens check FILE.csv (--scenario S.yaml | --v-max X --a-max X --omega-max X --alpha-max X)`.
struct CheckCommandOptions {
  std::string trajectory_csv;  ///< trajectory or tracking file, columns matched by name
  std::string scenario;        ///< optional scenario file supplying the limits
  LimitFlags limit_flags;      ///< all four required without a scenario
};

/// Prints the worst value of each quantity against its limit with its time, then "OK" or one
/// "VIOLATION: ..." line per failed condition to `out`; errors (one line) to `err`.
/// Returns 0 when within limits, 1 on a violation, 2 on bad input.
int run_check(const CheckCommandOptions& options, std::ostream& out, std::ostream& err);
Command add_check_command(CLI::App& app);

/// `--refine [--refine-intervals N] [--refine-hessian exact|lbfgs] [--refine-time-budget S]` of `plan`
/// (cli/run/plan_refine.hpp): minimum-time refinement of the planned trajectory with Ipopt.
struct RefineFlags {
  bool enabled = false;           ///< --refine
  int intervals = 100;            ///< transcription intervals N, >= 2
  std::string hessian = "exact";  ///< exact or lbfgs
  double time_budget_s = 10.0;    ///< the refinement's wall-clock budget [s], > 0
};

/// `huygens plan SCENARIO.yaml -o OUTDIR [--dt S] [--transitions clothoid|stop] [limit flags]
/// [--v-start X --v-end X] [--no-plot]`: docs/cli.md.
struct PlanCommandOptions {
  std::string scenario;      ///< scenario file (docs/scenario.md)
  std::string out_dir;       ///< created only when the files are about to be written
  double dt_s = 0.01;        ///< regular row spacing [s], > 0
  std::string transitions;   ///< "clothoid" or "stop"; empty: the scenario's
  LimitFlags limit_flags;    ///< override the scenario's limits
  double v_start_mps = 0.0;  ///< speed at the start [m/s], >= 0
  double v_end_mps = 0.0;    ///< speed at the end [m/s], >= 0
  bool plot = kFigures;      ///< write plan.png and plan.svg
  RefineFlags refine;        ///< --refine and its settings
};

/// Plans the scenario and writes OUTDIR/{trajectory.csv, summary.json, plan.png, plan.svg}, all or none.
/// Prints a short summary to `out`; errors (one line) to `err`. Returns 0 on success, 2 on bad input,
/// 3 when the profile has no solution (start/end speeds), 4 when the planned trajectory fails the
/// checker (an internal error: the report goes to `err` and nothing is written).
int run_plan(const PlanCommandOptions& options, std::ostream& out, std::ostream& err);
Command add_plan_command(CLI::App& app);

/// `--sample-time X --counts-per-rev N --gains FILE...` of `track`, `compare` and `tune`: each given flag
/// overrides the scenario's `tracking.sample_time` / `robot.encoder.counts_per_rev` / `tracking.gains`
/// (gains files, huygens/scenario/gains_file.hpp, read in order: each gain a file gives replaces the one before).
struct TrackingFlags {
  std::optional<double> sample_time_s;   ///< > 0
  std::optional<double> counts_per_rev;  ///< EncoderSpec's rule (read as a number so that 1.5 gets a clear message)
  std::vector<std::string> gains_files;  ///< gains.yaml files, as `huygens tune` writes (--gains, repeatable)
};

/// What `track` and `compare` both take: `SCENARIO.yaml -o OUTDIR [--sample-time X] [--counts-per-rev N]
/// [--no-plot]` (docs/cli.md).
struct TrackingCommandOptions {
  std::string scenario;  ///< scenario file (docs/scenario.md)
  std::string out_dir;   ///< created only when the files are about to be written
  TrackingFlags flags;
  bool plot = kFigures;  ///< write the figure (PNG and SVG)
};

/// `huygens track ... [--controller linear|pure_pursuit|bang_bang]`.
struct TrackCommandOptions : TrackingCommandOptions {
  std::string controller;      ///< empty: the scenario's tracking.controller
  bool paper_figures = false;  ///< also write paper_figures.png/.svg: y(x), x(t), y(t), v(t), omega(t), phi(t)
};

/// Plans the reference under the scenario's reference limits, runs the controller in closed loop and
/// writes OUTDIR/{tracking.csv, summary.json, tracking.png, tracking.svg}, all or none. Returns 0 on
/// success, 2 on bad input (nothing written), 3 when the reference has no solution (nothing written),
/// 4 when the run diverged (files written, summary status "diverged"), 1 when the true motion fails the
/// checker (a bug: files written, summary status "violation", the report on `err`).
int run_track(const TrackCommandOptions& options, std::ostream& out, std::ostream& err);
Command add_track_command(CLI::App& app);

/// `huygens compare SCENARIO.yaml -o OUTDIR [--sample-time X] [--counts-per-rev N] [--no-plot]`.
using CompareCommandOptions = TrackingCommandOptions;

/// Runs every controller on the same reference and writes OUTDIR/{comparison.md, comparison.csv,
/// comparison.png, comparison.svg} and OUTDIR/CONTROLLER/{tracking.csv, summary.json}, all or none.
/// A controller that diverges is a row with status "diverged". Returns 0, 2 (bad input), 3 (no
/// reference), or 1 when some run's true motion fails the checker (a bug; files written).
int run_compare(const CompareCommandOptions& options, std::ostream& out, std::ostream& err);
Command add_compare_command(CLI::App& app);

/// `huygens tune SCENARIO.yaml --controller NAME -o OUTDIR [--evaluations N] [--offsets N] [--seed S]
/// [--time-budget S] [--sample-time X] [--counts-per-rev N] [--gains FILE]`: docs/cli.md.
struct TuneCommandOptions {
  std::string scenario;          ///< scenario file (docs/scenario.md)
  std::string out_dir;           ///< created only when the files are about to be written
  std::string controller;        ///< linear, pure_pursuit or bang_bang (required)
  TrackingFlags flags;           ///< as for track; --gains is the start of the search
  int evaluations = 150;         ///< most cost evaluations, >= 1
  int offsets = 6;               ///< seeded start offsets tuned on (plus the scenario's start_offset), >= 0
  std::uint64_t seed = 1;        ///< of the tuning offsets; the held-out set uses seed + 1000
  double time_budget_s = 300.0;  ///< wall-clock cap on the search [s], > 0
  bool progress = false;         ///< one updating line on `err` (set when stderr is a terminal)
};

/// Plans the reference as `track` does, tunes the controller's gains (tracking/tuning.hpp) and writes
/// OUTDIR/{gains.yaml, tune_report.json}, all or none. Returns 0, 2 (bad input, nothing written), 3 (no
/// reference, nothing written) or 4 when the search failed (files written with what it returned).
int run_tune(const TuneCommandOptions& options, std::ostream& out, std::ostream& err);
Command add_tune_command(CLI::App& app);

/// `huygens fleet SCENARIO.yaml -o OUTDIR [--delay S] [--duration S] [--no-plot]`: docs/cli.md, docs/fleet.md.
struct FleetCommandOptions {
  std::string scenario;              ///< scenario file with a `fleet:` block (docs/scenario.md)
  std::string out_dir;               ///< created only when the files are about to be written
  std::optional<double> delay_s;     ///< overrides fleet.communication.delay, >= 0
  std::optional<double> duration_s;  ///< overrides fleet.duration, > 0
  bool plot = kFigures;              ///< write fleet.png and fleet.svg
};

/// Simulates the fleet and writes OUTDIR/{robot_<id>.csv..., coordination.csv, summary.json, fleet.png, fleet.svg},
/// all or none. Returns 0, 2 (bad input, nothing written) or 4 when the run diverged (files written, summary
/// status "diverged").
int run_fleet(const FleetCommandOptions& options, std::ostream& out, std::ostream& err);
Command add_fleet_command(CLI::App& app);

/// `huygens node robot|track ...` and `huygens launch track ...` (cmd_node.cpp, cmd_launch.cpp; docs/ros2.md):
/// with HUYGENS_WITH_DDS only, else they print one line and exit 2.
Command add_node_command(CLI::App& app);
Command add_launch_command(CLI::App& app);

}  // namespace huygens
