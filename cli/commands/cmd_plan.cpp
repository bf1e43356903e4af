// `huygens plan`: scenario -> plan_trajectory (planner/plan_trajectory.hpp: path with clothoid transitions or
// stops, or the route search; exact time-optimal speed profile; sampled trajectory; checker; optionally the
// refinement) -> trajectory.csv, summary.json, plan.png, plan.svg (docs/cli.md). Parse, call, write.
// A planned trajectory that fails the checker is an internal error (exit 4) and nothing is written. Every file is
// staged in OUTDIR and committed together, so a failure leaves nothing behind.
#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "commands/limit_flags.hpp"
#include "figures/plot_blocks.hpp"
#include "huygens/cli/commands.hpp"
#include "huygens/cli/exit_codes.hpp"
#include "huygens/cli/output.hpp"
#include "huygens/model/csv.hpp"
#include "huygens/model/format_number.hpp"
#include "huygens/scenario/scenario.hpp"
#include "run/plan_refine.hpp"
#include "run/plan_route.hpp"
#include "run/plan_run.hpp"

namespace huygens {
namespace {

/// Most rows a trajectory.csv may have (about 0.5 GB of text): beyond it --dt is too small for the path.
constexpr double kMaxRows = 5e6;

int fail(std::ostream& err, const Status& status) {
  err << status.message << "\n";
  return exit_code(status);
}

std::string str(double x) { return format_csv_number(x); }

/// Flags first (no file needed), then the scenario, each overridden by the flags of the same meaning.
Status resolve_inputs(const PlanCommandOptions& o, Scenario* scenario, PlanInputs* used) {
  if (!std::isfinite(o.dt_s) || o.dt_s <= 0.0) {
    return Status::BadInput("plan: --dt " + str(o.dt_s) + " s must be positive");
  }
  if (!o.transitions.empty() && o.transitions != "clothoid" && o.transitions != "stop") {
    return Status::BadInput("plan: --transitions '" + o.transitions + "' must be 'clothoid' or 'stop'");
  }
  for (const auto& [flag, v] : {std::pair{"--v-start", o.v_start_mps}, std::pair{"--v-end", o.v_end_mps}}) {
    if (!std::isfinite(v) || v < 0.0) {
      return Status::BadInput(std::string("plan: ") + flag + " " + str(v) + " m/s must be >= 0");
    }
  }
  const ScenarioResult loaded = load_scenario_file(o.scenario);
  if (!loaded.status.ok()) return loaded.status;
  *scenario = loaded.scenario;
  PathSpec* spec = &scenario->path;
  if (!o.transitions.empty()) {
    spec->transitions = o.transitions == "stop" ? TransitionMode::kStop : TransitionMode::kClothoid;
  }
  used->scenario_file = o.scenario;
  used->limits = loaded.scenario.limits;
  used->dt_s = o.dt_s;
  used->transitions = spec->transitions;
  used->speeds = {o.v_start_mps, o.v_end_mps};
  return apply_limit_flags(o.limit_flags, false, "plan", &used->limits);
}

/// Stages every file, then commits them together (OutputDir removes what it staged on failure).
Status write_outputs(const PlanCommandOptions& o, const PlanRun& run) {
  const PlanResult& plan = run.plan;
  OutputDir dir(o.out_dir);
  for (const char* name : {"trajectory.csv", "approximate_trajectory.csv", "warm_start.csv", "plan.png", "plan.svg"})
    dir.supersede(name);  // an earlier run's files that this one does not write (kept only when staged below)
  Status status = dir.stage(trajectory_file_name(run), write_csv_string(trajectory_to_csv(plan.trajectory)));
  if (status.ok() && plan.refinement) {
    status = dir.stage("warm_start.csv", write_csv_string(trajectory_to_csv(plan.refinement->warm_start)));
  }
  if (status.ok()) status = dir.stage("summary.json", plan_summary_json(run));
  if (status.ok() && o.plot) status = plot::stage_figure(dir, plan_figure(run), "plan");
  return status.ok() ? dir.commit() : status;
}

void print_summary(const PlanCommandOptions& o, const PlanRun& run, std::ostream& out) {
  const PlanResult& plan = run.plan;
  std::ostringstream os;
  os << "plan: " << o.scenario << ": ";
  if (plan.refined() && !plan.trajectory.samples.empty()) {  // the rows and peaks below are the refined trajectory's
    os << "refined " << plan.trajectory.samples.back().s_m << " m in " << plan.trajectory.duration()
       << " s (warm start " << plan.profile.length_m << " m in " << plan.profile.duration_s << " s), ";
  } else {
    os << plan.profile.length_m << " m in " << plan.profile.duration_s << " s, ";
  }
  os << plan.trajectory.samples.size() << " rows, " << plan.built.transitions.size() << " transitions; peak/limit:";
  for (const char* q : {"v", "a", "omega", "alpha"}) {
    if (const QuantityWorst* w = plan.report.find(q)) os << " " << q << " " << w->worst_abs / w->limit;
  }
  if (plan.route) os << "\n" << route_summary_line(*plan.route);
  os << "\nplan: wrote " << o.out_dir << "/{" << trajectory_file_name(run) << ", "
     << (plan.refinement ? "warm_start.csv, " : "") << "summary.json" << (o.plot ? ", plan.png, plan.svg}" : "}")
     << "\n";
  out << os.str();
}

/// What plan_trajectory is told besides the request: the values used (run.used) and the --refine flags.
PlanOptions plan_options(const PlanCommandOptions& o, const PlanInputs& used) {
  PlanOptions options;
  options.transitions = used.transitions;
  options.dt_s = used.dt_s;
  options.max_rows = kMaxRows;
  if (o.refine.enabled) options.refine = refine_options(o.refine);
  return options;
}

/// A plan without a trajectory to write: one line naming the item (the report too for an internal error).
int fail_plan(const PlanCommandOptions& o, const Scenario& scenario, const PlanRun& run, std::ostream& err) {
  const PlanResult& plan = run.plan;
  switch (plan.stage) {
    case PlanStage::kRoute:
      return fail(err, {plan.status.code, scenario.source + ": " + plan.status.message});
    case PlanStage::kPath:
      return fail(err, {plan.status.code, o.scenario + ": " + plan.status.message});
    case PlanStage::kProfile:
      return fail(err, {plan.status.code, "plan: " + plan.status.message});
    case PlanStage::kSample:  // too many rows: in the flag's words
      return fail(err, Status::BadInput("plan: --dt " + str(o.dt_s) + " s gives more than " + str(kMaxRows) +
                                        " rows: the trajectory is too long to sample at that spacing (" +
                                        dominant_limit(plan.profile, run.used.limits) + ")"));
    case PlanStage::kCheck:
      err << "plan: internal error: the planned trajectory fails the checker; nothing written\n"
          << format_check_report(plan.report, run.used.limits);
      return exit_code(plan.status);
    case PlanStage::kOptions:
    case PlanStage::kRefine:  // a refinement that fails keeps the planned trajectory: not here
      break;
  }
  return fail(err, plan.status);
}

}  // namespace

int run_plan(const PlanCommandOptions& options, std::ostream& out, std::ostream& err) {
  if (options.refine.enabled) {
    if (const Status s = validate_refine_flags(options); !s.ok()) return fail(err, s);
  }
  PlanRun run;
  Scenario scenario;
  if (const Status s = resolve_inputs(options, &scenario, &run.used); !s.ok()) return fail(err, s);
  if (const Status s = require_route_planner(scenario, "plan"); !s.ok()) return fail(err, s);
  run.plan = plan_trajectory(plan_request(scenario, run.used.limits, run.used.speeds), plan_options(options, run.used));
  const PlanResult& plan = run.plan;
  if (!plan.has_trajectory()) return fail_plan(options, scenario, run, err);
  if (const Status s = write_outputs(options, run); !s.ok()) return fail(err, s);
  print_summary(options, run, out);
  if (plan.outcome == PlanOutcome::kPlannedApproximateRoute) {  // its files are written, then this is the exit
    return fail(err, {plan.status.code, scenario.source + ": " + plan.status.message});
  }
  if (plan.refinement) out << refine_summary_line(*plan.refinement) << "\n";
  if (plan.outcome == PlanOutcome::kPlannedRefineFellBack) return fail(err, plan.status);
  return exit_code(ExitCode::kOk);
}

Command add_plan_command(CLI::App& app) {
  auto o = std::make_shared<PlanCommandOptions>();
  CLI::App* sub = app.add_subcommand("plan",
                                     "Plan the time-optimal trajectory of a scenario; write trajectory.csv, "
                                     "summary.json, plan.png and plan.svg to OUTDIR");
  sub->add_option("scenario", o->scenario, "scenario YAML (docs/scenario.md)")->required();
  sub->add_option("-o,--out", o->out_dir, "output directory, created when the files are written")->required();
  sub->add_option("--dt", o->dt_s, "row spacing [s], > 0; rows are also written at every switch")
      ->capture_default_str();
  sub->add_option("--transitions", o->transitions, "clothoid or stop (overrides the scenario)");
  add_limit_flags(sub, &o->limit_flags);
  sub->add_option("--v-start", o->v_start_mps, "speed at the start [m/s]")->capture_default_str();
  sub->add_option("--v-end", o->v_end_mps, "speed at the end [m/s]")->capture_default_str();
  sub->add_flag_callback(
      "--no-plot", [o] { o->plot = false; }, "do not write plan.png and plan.svg");
  CLI::Option* refine =
      sub->add_flag("--refine", o->refine.enabled, "refine into a minimum-time trajectory with Ipopt (docs/cli.md)");
  // Without --refine they would be silently ignored: CLI11 refuses them ("... requires --refine", exit 2).
  sub->add_option("--refine-intervals", o->refine.intervals, "transcription intervals, >= 2")
      ->capture_default_str()
      ->needs(refine);
  sub->add_option("--refine-hessian", o->refine.hessian, "exact or lbfgs")->capture_default_str()->needs(refine);
  sub->add_option("--refine-time-budget", o->refine.time_budget_s, "refinement wall-clock time budget [s]")
      ->capture_default_str()
      ->needs(refine);
  return {sub, [o] { return run_plan(*o, std::cout, std::cerr); }};
}

}  // namespace huygens
