// The set-up and the runs of `huygens track` and `huygens compare` (track_run.hpp).
#include "run/track_run.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <ostream>
#include <utility>

#include "huygens/cli/exit_codes.hpp"
#include "huygens/model/format_number.hpp"
#include "huygens/planner/speed_profile.hpp"
#include "huygens/scenario/controller_names.hpp"
#include "huygens/scenario/gains_file.hpp"
#include "run/plan_route.hpp"

namespace huygens {
namespace {

/// Most samples a run may have (about 250 MB in memory, 500 MB of tracking.csv): beyond it the sample
/// time is too small for the reference.
constexpr double kMaxSamples = 1e6;

std::string str(double x) { return format_csv_number(x); }

/// The flags alone, before any file is read.
Status check_flags(const std::string& command, const TrackingFlags& flags, const std::string& controller) {
  if (const auto& t = flags.sample_time_s; t && !(std::isfinite(*t) && *t > 0.0)) {
    return Status::BadInput(command + ": --sample-time " + str(*t) + " s must be positive");
  }
  if (const auto& n = flags.counts_per_rev) {
    EncoderSpec encoder;
    encoder.counts_per_rev = *n;
    if (std::string why; !encoder.IsValid(&why)) return Status::BadInput(command + ": --counts-per-rev: " + why);
  }
  return controller.empty() ? Status::Ok()
                            : check_controller_name(controller, command + ": --controller", command == "track");
}

void apply_flags(const TrackingFlags& flags, const std::string& controller, TrackingSettings* t) {
  if (flags.sample_time_s) t->simulation.sample_time_s = *flags.sample_time_s;
  if (flags.counts_per_rev) t->simulation.encoder.counts_per_rev = *flags.counts_per_rev;
  if (!controller.empty()) t->controller = controller;
}

}  // namespace

CLI::App* add_tracking_subcommand(CLI::App& app, const std::string& name, const std::string& description,
                                  const std::string& figure, TrackingCommandOptions* o) {
  CLI::App* sub = app.add_subcommand(name, description);
  sub->add_option("scenario", o->scenario, "scenario YAML (docs/scenario.md)")->required();
  sub->add_option("-o,--out", o->out_dir, "output directory, created when the files are written")->required();
  add_tracking_flags(sub, &o->flags);
  sub->add_flag_callback(
      "--no-plot", [o] { o->plot = false; }, "do not write " + figure + ".png and " + figure + ".svg");
  return sub;
}

void add_tracking_flags(CLI::App* sub, TrackingFlags* flags) {
  sub->add_option_function<double>(
      "--sample-time", [flags](const double& x) { flags->sample_time_s = x; },
      "controller sample time [s], > 0 (overrides tracking.sample_time)");
  sub->add_option_function<double>(
      "--counts-per-rev", [flags](const double& x) { flags->counts_per_rev = x; },
      "encoder resolution [counts/rev], a whole number >= 0, 0: exact angles (overrides robot.encoder.counts_per_rev)");
  sub->add_option("--gains", flags->gains_files,
                  "gains file, as `huygens tune` writes (each gain it gives overrides tracking.gains); repeatable, "
                  "read in order")
      ->allow_extra_args(false);
}

int report_failure(std::ostream& err, const Status& status) {
  err << status.message << "\n";
  return exit_code(status);
}

Status prepare_tracking(const std::string& command, const std::string& scenario_file, const TrackingFlags& flags,
                        const std::string& controller, TrackSetup* setup) {
  if (Status s = check_flags(command, flags, controller); !s.ok()) return s;
  ScenarioResult loaded = load_scenario_file(scenario_file);
  if (!loaded.status.ok()) return loaded.status;
  setup->scenario_file = scenario_file;
  setup->scenario = std::move(loaded.scenario);
  TrackingSettings& t = setup->scenario.tracking;
  apply_flags(flags, controller, &t);
  for (const std::string& file : flags.gains_files) {
    if (Status s = load_gains_file(file, &t.gains); !s.ok()) return s;
  }
  const bool synchronization = command == "track" && t.controller == kSynchronizationController;
  if (!synchronization) {
    if (std::string why; !t.simulation.IsValid(&why)) return Status::BadInput(command + ": tracking: " + why);
  }

  if (setup->scenario.route) {  // the searched route, as huygens plan finds it, but under the reference limits
    if (Status s = require_route_planner(setup->scenario, command); !s.ok()) return s;
    PlanRun route;
    route.used.limits = t.reference_limits;
    route.used.transitions = setup->scenario.path.transitions;
    if (Status s = plan_route_run(setup->scenario, &route); !s.ok()) return {s.code, command + ": " + s.message};
    setup->built = std::move(route.plan.built);
  } else {
    setup->built = build_path(setup->scenario.path, t.reference_limits);
    if (!setup->built.status.ok())
      return {setup->built.status.code, scenario_file + ": " + setup->built.status.message};
  }
  if (synchronization) {
    if (Status s = prepare_synchronization(command, setup); !s.ok()) return s;
  }
  if (const auto& law = setup->scenario.time_law) {
    TimeLawResult made = make_time_law(setup->built.path, law->coefficients, law->duration_s);
    if (!made.status.ok()) return Status::BadInput(scenario_file + ": reference.time_law: " + made.status.message);
    setup->reference = std::move(made.motion);
  } else {
    ProfileResult profile = compute_speed_profile(setup->built.path, t.reference_limits);
    if (!profile.status.ok()) return {profile.status.code, command + ": reference: " + profile.status.message};
    setup->reference = std::make_shared<PlannedMotion>(setup->built.path, std::move(profile));
  }
  return check_sample_count(command, setup->reference->duration(), t.simulation.settle_time_s,
                            t.simulation.sample_time_s);
}

Status check_sample_count(const std::string& command, double reference_s, double settle_s, double sample_time_s) {
  const double simulated_s = reference_s + settle_s;
  if (simulated_s / sample_time_s <= kMaxSamples) return Status::Ok();
  const std::string cause =
      settle_s > reference_s
          ? "tracking.settle_time " + str(settle_s) + " s (after a reference of " + format_number(reference_s, 6) + " s) gives"
          : "the reference's " + format_number(reference_s, 6) + " s (and a settling time of " + str(settle_s) + " s) give";
  return Status::BadInput(command + ": " + cause + " more than " + str(kMaxSamples) + " samples at the sample time " +
                          str(sample_time_s) + " s");
}

const char* ControllerRun::status_name() const {
  if (result.saturated) return "saturated";  // a not-converged run whose servo saturated (dynamic plant)
  if (diverged()) return "diverged";         // whatever else is violated: never reads as a violation only
  return report.ok ? "ok" : "violation";
}

std::string ControllerRun::message() const {
  if (!diverged() && !report.ok) {
    const std::string first = report.violations.empty() ? "" : ": " + report.violations.front();
    const char* what =
        wheels ? ": the true motion exceeds the scenario's limits (" : ": the true motion fails the checker (";
    return controller + what + std::to_string(report.violation_count) + " violations)" + first;
  }
  return result.status.message;
}

ControllerRun run_controller(const TrackSetup& setup, const std::string& controller) {
  const Scenario& sc = setup.scenario;
  if (controller == kSynchronizationController) return run_synchronization(setup);
  ControllerRun run;
  run.controller = controller;
  const std::unique_ptr<KinematicController> law = make_controller(controller, sc.tracking.gains);
  if (!law) {  // names are checked before; this would be a controller missing from make_controller
    run.result.status = check_controller_name(controller, "controller");
    if (run.result.status.ok()) run.result.status = Status::BadInput("controller '" + controller + "' has no factory");
    return run;
  }
  run.result = simulate_tracking(*setup.reference, sc.robot, sc.limits, *law, sc.tracking.simulation);
  // The kinematic plant's motion is within the limits by construction (a violation is a bug); a dynamic plant is a
  // physical robot, whose motion the limits do not bound (its servo's saturation is reported instead).
  if (sc.tracking.simulation.plant.model == PlantModel::kKinematic)
    run.report = check_trajectory(run.result.truth(), sc.limits, truth_check_options(kCsvLineOfFirstRow));
  return run;
}

CsvTable tracking_table(const SimulationResult& result) {
  using Field = double (*)(const TrackingSample&);
  static const std::pair<const char*, Field> kColumns[] = {
      {"t", [](const TrackingSample& s) { return s.t_s; }},
      {"x", [](const TrackingSample& s) { return s.truth.x_m; }},
      {"y", [](const TrackingSample& s) { return s.truth.y_m; }},
      {"theta", [](const TrackingSample& s) { return s.truth.theta_rad; }},
      {"v", [](const TrackingSample& s) { return s.v_mps; }},
      {"omega", [](const TrackingSample& s) { return s.omega_radps; }},
      {"a", [](const TrackingSample& s) { return s.a_mps2; }},
      {"alpha", [](const TrackingSample& s) { return s.alpha_radps2; }},
      {"x_ref", [](const TrackingSample& s) { return s.target.pose.x_m; }},
      {"y_ref", [](const TrackingSample& s) { return s.target.pose.y_m; }},
      {"theta_ref", [](const TrackingSample& s) { return s.target.pose.theta_rad; }},
      {"v_ref", [](const TrackingSample& s) { return s.target.v_mps; }},
      {"omega_ref", [](const TrackingSample& s) { return s.target.omega_radps; }},
      {"e_x", [](const TrackingSample& s) { return s.errors.e_x_m; }},
      {"e_y", [](const TrackingSample& s) { return s.errors.e_y_m; }},
      {"e_theta", [](const TrackingSample& s) { return s.errors.e_theta_rad; }},
      {"x_est", [](const TrackingSample& s) { return s.estimate.x_m; }},
      {"y_est", [](const TrackingSample& s) { return s.estimate.y_m; }},
      {"theta_est", [](const TrackingSample& s) { return s.estimate.theta_rad; }},
      {"v_cmd", [](const TrackingSample& s) { return s.command.v_mps; }},
      {"omega_cmd", [](const TrackingSample& s) { return s.command.omega_radps; }},
      {"phi_left", [](const TrackingSample& s) { return s.phi_left_rad; }},
      {"phi_right", [](const TrackingSample& s) { return s.phi_right_rad; }},
  };
  CsvTable table;
  for (const auto& [name, field] : kColumns) {
    std::vector<double> values;
    values.reserve(result.samples.size());
    for (const TrackingSample& s : result.samples) values.push_back(field(s));
    table.add_column(name, std::move(values));
  }
  return table;
}

Status stage_run_files(OutputDir& dir, const std::string& prefix, const TrackSetup& setup, const ControllerRun& run) {
  CsvTable table = tracking_table(run.result);
  if (run.wheels) add_synchronization_columns(*run.wheels, &table);
  const Status status = dir.stage(prefix + "tracking.csv", write_csv_string(table));
  return status.ok() ? dir.stage(prefix + "summary.json", track_summary_json(setup, run)) : status;
}

}  // namespace huygens
