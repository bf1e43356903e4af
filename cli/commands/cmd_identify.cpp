// `huygens identify`: wheel log + robot geometry -> equation-error guess -> output-error fit (Ceres) -> covariance
// -> held-out simulation (estimation/identify.hpp) -> robot.yaml, report.json, identify.png, identify.svg
// (docs/cli.md). Files are staged and committed together; a fit that did not converge writes report.json and the
// figure (what the solver returned) but no robot.yaml, and exits 4.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <iostream>
#include <memory>
#include <variant>

#include "figures/plot_blocks.hpp"
#include "huygens/cli/exit_codes.hpp"
#include "huygens/cli/output.hpp"
#include "huygens/estimation/sysid_fit.hpp"
#include "huygens/model/csv.hpp"
#include "run/identify_run.hpp"

namespace huygens {
namespace {

constexpr int kExitOk = 0;

Status bad_flag(const std::string& flag, double x, const std::string& what) {
  return Status::BadInput("identify: " + flag + " " + format_csv_number(x) + " " + what);
}

/// Flags first, then the robot file, then the log (one line naming row and column on a bad one); the log is read
/// within `deadline` (--time-budget from the command's start).
Status resolve(const IdentifyCommandOptions& c, const Deadline& deadline, IdentifyRun* run) {
  run->command = c;
  IdentifyOptions& o = run->options;
  if (!parse_dynamics_model(c.model.empty() ? "wheels" : c.model, &o.model)) {
    return Status::BadInput("identify: --model '" + c.model + "' must be 'wheels', 'unicycle' or 'voltage'");
  }
  EncoderSpec flag;
  flag.counts_per_rev = c.counts_per_rev;
  if (std::string why; !flag.IsValid(&why)) return Status::BadInput("identify: --counts-per-rev: " + why);
  if (!(c.motor_constant_Nm_per_A >= 0.0 && std::isfinite(c.motor_constant_Nm_per_A))) {
    return bad_flag("--motor-constant", c.motor_constant_Nm_per_A, "N m/A must be >= 0");
  }
  if (c.max_iterations < 1) return bad_flag("--max-iterations", c.max_iterations, "must be >= 1");
  if (!(c.time_budget_s > 0.0 && std::isfinite(c.time_budget_s))) {
    return bad_flag("--time-budget", c.time_budget_s, "s must be positive");
  }
  if (!(c.segment_length_s >= 0.0 && std::isfinite(c.segment_length_s))) {
    return bad_flag("--segment-length", c.segment_length_s, "s must be >= 0 (0: automatic)");
  }
  o.max_iterations = c.max_iterations;
  o.deadline = deadline;
  o.segment_length_s = c.segment_length_s;
  const RobotFileResult robot = load_robot_file(c.robot);
  if (!robot.status.ok()) return robot.status;
  run->robot = robot.robot;
  o.geometry = robot.robot;
  std::visit(overloaded{[&](const VoltageDynamics&) {   // volts in: the smoothing and substeps of the SysId logs
                          const SysIdFitOptions sysid;  // (sysid_fit.hpp)
                          o.coulomb_width_radps = sysid.coulomb_width_mps / o.geometry.wheel_radius_m;
                          o.substeps = sysid.substeps;
                          if (!(o.segment_length_s > 0.0))  // automatic: torque models only
                            o.segment_length_s = sysid.segment_length_s;
                        },
                        [](const auto&) {}},
             make_dynamics(o.model));
  // The residual model's encoder: the robot file's robot.encoder, --counts-per-rev over its resolution.
  EncoderSpec encoder = robot.robot.encoder.value_or(EncoderSpec{0.0});
  if (c.counts_per_rev > 0.0) encoder.counts_per_rev = c.counts_per_rev;
  run->command.counts_per_rev = encoder.counts_per_rev;
  if (encoder.noise_std_rad > 0.0) {  // quantisation (uniform, q^2 / 12) and the reading noise, independent
    const double q = encoder.resolution_rad();
    o.angle_noise_rad = std::sqrt(q * q / 12.0 + encoder.noise_std_rad * encoder.noise_std_rad);
  }
  WheelLogReadOptions read;
  read.counts_per_rev = encoder.counts_per_rev;
  read.motor_constant_Nm_per_A = c.motor_constant_Nm_per_A;
  read.min_rows = parameter_names(o.model).size();
  read.deadline = deadline;
  return read_wheel_log(c.log_csv, read, &run->log);
}

Status write_outputs(const IdentifyRun& run) {
  OutputDir dir(run.command.out_dir);
  for (const char* name : {"robot.yaml", "identify.png", "identify.svg"}) dir.supersede(name);  // unless rewritten
  Status status = Status::Ok();
  if (run.report.status.ok()) status = dir.stage("robot.yaml", identified_robot_yaml(run));
  if (status.ok()) status = dir.stage("report.json", identify_report_json(run));
  if (status.ok() && run.command.plot) status = plot::stage_figure(dir, identify_figure(run), "identify");
  return status.ok() ? dir.commit() : status;
}

void print_summary(const IdentifyRun& run, std::ostream& out) {
  const IdentifyReport& r = run.report;
  const std::string flagged = not_identifiable_keys(r);
  const bool deadline = r.solver.termination == IdentifyTermination::kDeadline;
  out << "identify: " << run.command.log_csv << " (" << run.log.size() << " rows), " << to_string(model_of(r.estimate))
      << ": " << (deadline && r.solver.detail != "DEADLINE" ? "deadline (Ceres " + r.solver.detail + ")" : r.solver.detail)
      << " after " << r.solver.iterations
      << " iterations, " << r.solver.time_s << " s; ";
  if (r.held_out.t_s.empty())
    out << "no held-out fit";
  else
    out << "held-out speed NRMSE " << r.held_out.nrmse_speed_left << " / " << r.held_out.nrmse_speed_right;
  out << (flagged.empty() ? "" : "; not identifiable: " + flagged) << "\n"
      << "identify: wrote " << run.command.out_dir << "/{" << (r.status.ok() ? "robot.yaml, " : "") << "report.json"
      << (run.command.plot ? ", identify.png, identify.svg}" : "}") << "\n";
}

/// A SysId log: the name ends in ".json", in any case (".JSON" too).
bool has_json_extension(const std::string& path) {
  const std::string json = ".json";
  if (path.size() < json.size()) return false;
  return std::equal(json.begin(), json.end(), path.end() - static_cast<std::ptrdiff_t>(json.size()),
                    [](char a, char b) { return a == std::tolower(static_cast<unsigned char>(b)); });
}

}  // namespace

int run_identify(const IdentifyCommandOptions& options, std::ostream& out, std::ostream& err) {
  // The budget counts from here: reading, fitting and the covariance (cancelled only by time; figures and files
  // are written after it).
  const Deadline deadline = Deadline::after(options.time_budget_s > 0.0 ? options.time_budget_s : 0.0);
  IdentifyRun run;
  const auto fail = [&](const Status& s) {
    err << s.message << "\n";
    return exit_code(s);
  };
  const std::string& path = options.log_csv;
  if (has_json_extension(path)) return run_identify_sysid(options, out, err);
  if (!options.reference.empty()) return fail(Status::BadInput("identify: --reference is for SysId .json logs only"));
  if (options.input_delay_s != 0.0)
    return fail(Status::BadInput("identify: --input-delay is for SysId .json logs only"));
  if (options.skip_onset_s != 0.0) return fail(Status::BadInput("identify: --skip-onset is for SysId .json logs only"));
  if (options.robot.empty()) return fail(Status::BadInput("identify: --robot ROBOT.yaml is required for a CSV log"));
  if (const Status s = resolve(options, deadline, &run); !s.ok()) return fail(s);
  if (options.progress) {
    err << "identify: fitting " << parameter_names(run.options.model).size() << " parameters to " << run.log.size()
        << " rows (" << run.log.t_s.back() - run.log.t_s.front() << " s of log)...\n";
  }
  run.report = identify(run.log, run.options);
  if (run.report.status.code == StatusCode::kBadInput) return fail(run.report.status);
  if (options.progress) err << "identify: solved in " << run.report.solver.time_s << " s\n";
  if (const Status s = write_outputs(run); !s.ok()) return fail(s);
  print_summary(run, out);
  if (!run.report.status.ok())
    return fail(Status{run.report.status.code, run.report.status.message + " (report.json written, no robot.yaml)"});
  return kExitOk;
}

Command add_identify_command(CLI::App& app) {
  auto o = std::make_shared<IdentifyCommandOptions>();
  CLI::App* sub = app.add_subcommand("identify",
                                     "Identify wheel inertias and friction from a wheel log; write "
                                     "robot.yaml, report.json, identify.png and identify.svg to OUTDIR");
  sub->add_option("log", o->log_csv,
                  "wheel log CSV: t, phi_* or ticks_*, tau_* or current_* (docs/identification.md), "
                  "or a WPILib SysId drivetrain log FILE.json (docs/real_logs.md)")
      ->required();
  sub->add_option("--robot", o->robot,
                  "robot file giving wheel_radius and track_width (docs/scenario.md); required "
                  "for a CSV log");
  sub->add_option("--reference", o->reference,
                  "SysId log only: robot file with model: voltage (e.g. SysId's gains) "
                  "simulated on the same tests");
  sub->add_option("-o,--out", o->out_dir, "output directory, created when the files are written")->required();
  sub->add_option("--model", o->model,
                  "wheels (default for a CSV log), unicycle or voltage (inputs in V); a SysId log is always voltage")
      ->capture_default_str();
  sub->add_option("--counts-per-rev", o->counts_per_rev,
                  "encoder counts per revolution (needed for ticks_* columns; overrides the robot file's "
                  "robot.encoder.counts_per_rev)");
  sub->add_option("--motor-constant", o->motor_constant_Nm_per_A, "k_t [N m/A] (needed for current_* columns)");
  sub->add_option("--max-iterations", o->max_iterations, "output-error solver iterations")->capture_default_str();
  sub->add_option("--time-budget", o->time_budget_s,
                  "wall-clock budget of reading, fitting and the covariance [s]; when it expires the report holds "
                  "what was reached (exit 4)")
      ->capture_default_str();
  sub->add_option("--input-delay", o->input_delay_s,
                  "SysId log only: dead time between the logged voltage and "
                  "the motor [s], >= 0")
      ->capture_default_str();
  sub->add_option("--skip-onset", o->skip_onset_s,
                  "SysId log only: the fit leaves out the first S seconds after "
                  "each step test's step, in [0, 1) (docs/real_logs.md)")
      ->capture_default_str();
  sub->add_option("--segment-length", o->segment_length_s,
                  "multiple-shooting segment length [s]; 0: automatic, "
                  "from the log's encoder resolution and motion")
      ->capture_default_str();
  sub->add_flag_callback(
      "--no-plot", [o] { o->plot = false; }, "do not write identify.png and identify.svg");
  o->progress = ::isatty(STDERR_FILENO) != 0;
  return {sub, [o] { return run_identify(*o, std::cout, std::cerr); }};
}

}  // namespace huygens
