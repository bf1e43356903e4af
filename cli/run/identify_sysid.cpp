// `huygens identify FILE.json`: a WPILib SysId drivetrain log (estimation/sysid_log.hpp) -> the voltage model per
// side, fitted by output error (estimation/sysid_fit.hpp) -> robot.yaml (model: voltage), report.json and a figure
// of the fast tests, each simulated with the model fitted without it and with the --reference parameters
// (docs/real_logs.md, docs/cli.md). Bad input: one line, exit 2, nothing written; a fit that did not converge:
// report.json and the figure, no robot.yaml, exit 4.
#include <cmath>
#include <iostream>
#include <variant>

#include "figures/plot_blocks.hpp"
#include "huygens/cli/exit_codes.hpp"
#include "huygens/cli/output.hpp"
#include "huygens/estimation/sysid_fit.hpp"
#include "huygens/estimation/sysid_pipeline.hpp"
#include "huygens/model/format_number.hpp"
#include "report/summary_json.hpp"
#include "run/identify_run.hpp"

namespace huygens {
namespace {

using summary::Json;
using summary::number;

struct SysIdRun {
  IdentifyCommandOptions command;
  SysIdLog log;
  std::optional<RobotSpec> robot;      ///< --robot (geometry for a linear log's track width)
  std::optional<RobotSpec> reference;  ///< --reference (model: voltage)
  SysIdFitOptions options;
  SysIdFitReport report;
  std::optional<SysIdPipelineResult> sysid;  ///< SysId's own regression on the log (linear logs)
};

Status resolve(const IdentifyCommandOptions& c, const Deadline& deadline, SysIdRun* run) {
  run->command = c;
  if (!c.model.empty() && c.model != "voltage")  // a JSON log is always the voltage model
    return Status::BadInput("identify: --model '" + c.model + "': a SysId log identifies the voltage model");
  if (c.max_iterations < 1)
    return Status::BadInput("identify: --max-iterations " + std::to_string(c.max_iterations) + " must be >= 1");
  if (!(c.time_budget_s > 0.0 && std::isfinite(c.time_budget_s)))
    return Status::BadInput("identify: --time-budget " + format_csv_number(c.time_budget_s) + " s must be positive");
  if (!(c.segment_length_s >= 0.0 && std::isfinite(c.segment_length_s)))
    return Status::BadInput("identify: --segment-length " + format_csv_number(c.segment_length_s) + " s must be >= 0");
  if (!(c.input_delay_s >= 0.0 && c.input_delay_s < 1.0))
    return Status::BadInput("identify: --input-delay " + format_csv_number(c.input_delay_s) + " s must be in [0, 1)");
  run->options.input_delay_s = c.input_delay_s;
  if (!(c.skip_onset_s >= 0.0 && c.skip_onset_s < 1.0))
    return Status::BadInput("identify: --skip-onset " + format_csv_number(c.skip_onset_s) + " s must be in [0, 1)");
  run->options.skip_onset_s = c.skip_onset_s;
  if (c.segment_length_s > 0.0) run->options.segment_length_s = c.segment_length_s;  // 0: the SysId fit's default
  run->options.max_iterations = c.max_iterations;
  run->options.deadline = deadline;
  if (!c.robot.empty()) {
    const RobotFileResult r = load_robot_file(c.robot);
    if (!r.status.ok()) return r.status;
    run->robot = r.robot;
  }
  if (!c.reference.empty()) {
    const RobotFileResult r = load_robot_file(c.reference);
    if (!r.status.ok()) return r.status;
    const VoltageDynamics* v = r.robot.dynamics ? std::get_if<VoltageDynamics>(&*r.robot.dynamics) : nullptr;
    if (!v) return Status::BadInput(c.reference + ": --reference needs robot.dynamics with model: voltage");
    run->reference = r.robot;
    run->options.reference = *v;
  }
  return read_sysid_log(c.log_csv, &run->log);
}

RobotSpec identified_robot(const SysIdRun& run, std::string* track_note) {
  RobotSpec robot;
  robot.wheel_radius_m = run.log.wheel_radius_m();
  if (run.report.track_width) {
    robot.track_width_m = run.report.track_width->track_width_m;
    *track_note = "track_width from the spin-in-place tests (effective: includes wheel scrub)";
  } else if (run.robot) {
    robot.track_width_m = run.robot->track_width_m;
    *track_note = "track_width from --robot " + run.command.robot + " (a linear log does not measure it)";
  } else {
    *track_note = "track_width is the default: a linear log does not measure it (give --robot or an angular log)";
  }
  robot.dynamics = run.report.fit.estimate;
  return robot;
}

Json test_json(const SysIdTestSimulation& s, bool reference) {
  Json j = {{"test", s.test}, {"rows", s.t_s.size()}, {"held_out_fit_converged", s.held_out_converged}};
  j["nrmse_position_held_out"] = number(s.nrmse_position_held_out);
  j["nrmse_position_all_tests"] = number(s.nrmse_position_all);
  j["nrmse_speed_held_out"] = number(s.nrmse_speed_held_out);
  j["nrmse_speed_all_tests"] = number(s.nrmse_speed_all);
  if (reference) {
    j["nrmse_position_reference"] = number(s.nrmse_position_reference);
    j["nrmse_speed_reference"] = number(s.nrmse_speed_reference);
  }
  return j;
}

std::string report_json(const SysIdRun& run) {
  const SysIdFitReport& r = run.report;
  Json j = {{"status", r.status.ok() ? "converged" : "not_converged"}, {"message", r.status.message}};
  j["model"] = "voltage";
  j["log"] = {{"file", run.command.log_csv},
              {"angular", run.log.angular},
              {"units_per_rotation_m", run.log.units_per_rotation_m},
              {"position_resolution_m", number(run.log.position_resolution_m)}};
  Json params = Json::object();
  for (const ParameterEstimate& p : r.fit.parameters)
    params[p.key] = {{"name", p.name},
                     {"unit", p.unit},
                     {"estimate", number(p.value)},
                     {"std", number(p.std)},
                     {"std_white", number(p.std_white)},
                     {"identifiable", p.identifiable},
                     {"equation_error", number(p.initial)}};
  j["parameters"] = params;
  Json flagged = Json::array();
  for (const ParameterEstimate& p : r.fit.parameters)
    if (!p.identifiable) flagged.push_back(p.key);
  j["not_identifiable"] = flagged;
  if (r.track_width) {
    const TrackWidthEstimate& t = *r.track_width;
    j["track_width"] = {
        {"estimate_m", number(t.track_width_m)},
        {"std_m", number(t.std_m)},
        {"per_test_m",
         {number(t.per_test_m[0]), number(t.per_test_m[1]), number(t.per_test_m[2]), number(t.per_test_m[3])}},
        {"sysid_formula_m", number(t.sysid_formula_m)}};
  }
  if (run.sysid) {
    const SysIdPipelineResult& p = *run.sysid;
    j["sysid_pipeline"] = p.status.ok() ? Json{{"kS_V", number(p.kS_V)},
                                               {"kV_Vspm", number(p.kV_Vspm)},
                                               {"kA_Vs2pm", number(p.kA_Vs2pm)},
                                               {"r_squared", number(p.r_squared)}}
                                        : Json{{"error", p.status.message}};
  }
  j["checks"] = identify_checks_json(r.fit);
  j["logged_speed_lag_s"] = number(r.logged_speed_lag_s);
  Json tests = Json::array();
  for (const SysIdTestSimulation& s : r.tests) tests.push_back(test_json(s, run.reference.has_value()));
  j["held_out_tests"] = tests;
  if (run.reference) {
    Json ref = Json::object();
    const VoltageDynamics& v = *run.options.reference;
    for (const ParamField<VoltageDynamics>& f : param_table(v).params) ref[f.key] = number(f.get(v));
    j["reference"] = {{"file", run.command.reference}, {"parameters", ref}};
  }
  const SolverSummary& s = r.fit.solver;
  j["solver"] = {{"iterations", s.iterations},          {"time_s", number(s.time_s)},     {"termination", s.detail},
                 {"outcome", to_string(s.termination)}, {"hit_deadline", r.hit_deadline}, {"converged", s.converged()},
                 {"segments", s.num_segments}};
  j["used"] = {{"coulomb_width_mps", run.options.coulomb_width_mps},
               {"substeps", run.options.substeps},
               {"input_delay_s", run.options.input_delay_s},
               {"skip_onset_s", run.options.skip_onset_s},
               {"segment_length_s", run.options.segment_length_s}};
  return summary::dump(j);
}

plot::Panel speed_panel(const SysIdRun& run, const SysIdTestSimulation& s, int row, bool right) {
  const std::string side = right ? "right" : "left";
  plot::Panel p = plot::time_panel({row, right ? 1 : 0}, s.test + ", " + side + " side (held out)", "speed [m/s]",
                                   s.t_s.empty() ? 1.0 : s.t_s.back(), row == 1);
  p.series.push_back({s.t_s, right ? s.speed_logged_right_mps : s.speed_logged_left_mps, plot::colour::kGrey,
                      "logged speed (controller's filter)", plot::LineStyle::kSolid, 4.0});
  p.series.push_back({s.t_s, right ? s.speed_positions_right_mps : s.speed_positions_left_mps, plot::colour::kBlack,
                      "speed of the logged positions", plot::LineStyle::kDotted, 1.5});
  p.series.push_back({s.t_s, right ? s.speed_held_out_right_mps : s.speed_held_out_left_mps, plot::colour::kBlue,
                      "huygens (fitted without this test)", plot::LineStyle::kSolid, 1.5});
  if (run.reference)
    p.series.push_back({s.t_s, right ? s.speed_reference_right_mps : s.speed_reference_left_mps, plot::colour::kOrange,
                        "reference (--reference)", plot::LineStyle::kDashed, 1.5});
  if (row == 0 && !right) p.legend = plot::LegendPlace::kTopRight;
  return p;
}

plot::Figure sysid_figure(const SysIdRun& run) {
  plot::Figure f;
  f.title = "huygens identify (SysId log): measured vs simulated speed on the step tests";
  f.rows = 3;
  f.cols = 2;
  f.width_px = 1100;
  f.height_px = 720;
  for (int i = 0; i < 2 && 2 + i < static_cast<int>(run.report.tests.size()); ++i)
    for (bool right : {false, true}) f.panels.push_back(speed_panel(run, run.report.tests[2 + i], i, right));
  plot::Panel notes;
  notes.cell = {2, 0, 1, 2};
  notes.title = "estimate (voltage model, per side)";
  std::string line, side;  // one line per side: the parameters whose names share the prefix before '.'
  for (const ParameterEstimate& e : run.report.fit.parameters) {
    const std::string prefix = e.name.substr(0, e.name.find('.'));
    if (prefix != side && !line.empty()) notes.text_lines.push_back(line), line.clear();
    side = prefix;
    line += (line.empty() ? "" : ";  ") + plot::literal(e.name) + " = " + format_number(e.value, 4) + " ± " +
            format_number(e.std, 2);
  }
  if (!line.empty()) notes.text_lines.push_back(line);
  std::string nr = "position NRMSE per test, held out";
  for (const SysIdTestSimulation& s : run.report.tests)
    nr += "  " + s.test + " " + format_number(s.nrmse_position_held_out, 3) +
          (run.reference ? " (ref. " + format_number(s.nrmse_position_reference, 3) + ")" : "");
  notes.text_lines.push_back(nr);
  notes.text_lines.push_back("log " + plot::literal(run.command.log_csv));
  f.panels.push_back(notes);
  return f;
}

}  // namespace

int run_identify_sysid(const IdentifyCommandOptions& options, std::ostream& out, std::ostream& err) {
  const Deadline deadline = Deadline::after(options.time_budget_s > 0.0 ? options.time_budget_s : 0.0);
  SysIdRun run;
  const auto fail = [&](const Status& s) {
    err << s.message << "\n";
    return exit_code(s);
  };
  if (const Status s = resolve(options, deadline, &run); !s.ok()) return fail(s);
  if (options.progress) err << "identify: fitting the voltage model to " << options.log_csv << " (5 fits)...\n";
  run.report = identify_sysid(run.log, run.options);
  if (run.report.status.code == StatusCode::kBadInput) return fail(run.report.status);
  if (!run.log.angular) run.sysid = sysid_pipeline(run.log);
  OutputDir dir(options.out_dir);
  for (const char* name : {"robot.yaml", "identify.png", "identify.svg"}) dir.supersede(name);  // unless rewritten
  std::string track_note;
  const RobotSpec robot = identified_robot(run, &track_note);
  Status s = Status::Ok();
  if (run.report.status.ok()) {
    const std::string flagged = not_identifiable_keys(run.report.fit);
    s = dir.stage("robot.yaml", robot_yaml(robot, {"huygens identify " + options.log_csv +
                                                       ": voltage model V = kS sgn(v) + kV v + kA a per side "
                                                       "(std and fit quality in report.json)",
                                                   track_note,
                                                   flagged.empty() ? "every parameter is identifiable from this log"
                                                                   : "not identifiable from this log: " + flagged}));
  }
  if (s.ok()) s = dir.stage("report.json", report_json(run));
  if (s.ok() && options.plot) s = plot::stage_figure(dir, sysid_figure(run), "identify");
  if (s.ok()) s = dir.commit();
  if (!s.ok()) return fail(s);
  const SolverSummary& solver = run.report.fit.solver;
  out << "identify: " << options.log_csv << " (SysId " << (run.log.angular ? "angular" : "linear")
      << "), voltage: " << solver.detail << " after " << solver.iterations << " iterations, " << solver.time_s << " s";
  if (!run.report.tests.empty()) {
    out << "; held-out position NRMSE";
    for (const SysIdTestSimulation& t : run.report.tests) out << " " << t.test << " " << t.nrmse_position_held_out;
  }
  if (const std::string flagged = not_identifiable_keys(run.report.fit); !flagged.empty()) {
    out << "; not identifiable: " << flagged;
  }
  if (run.sysid && run.sysid->status.ok())
    out << "\nidentify: SysId's pipeline on this log (both sides): kS " << run.sysid->kS_V << " V, kV "
        << run.sysid->kV_Vspm << " V s/m, kA " << run.sysid->kA_Vs2pm << " V s^2/m";
  out << "\nidentify: wrote " << options.out_dir << "/{" << (run.report.status.ok() ? "robot.yaml, " : "")
      << "report.json" << (options.plot ? ", identify.png, identify.svg}" : "}") << "\n";
  if (!run.report.status.ok())
    return fail(Status{run.report.status.code, run.report.status.message + " (report.json written, no robot.yaml)"});
  return 0;
}

}  // namespace huygens
