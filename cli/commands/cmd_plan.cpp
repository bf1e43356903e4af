// `huygens plan`: scenario -> path (clothoid transitions or stops) -> exact time-optimal speed profile ->
// sampled trajectory -> checker -> trajectory.csv, summary.json, plan.png, plan.svg (docs/cli.md).
// The checker must pass: a planned trajectory that fails it is an internal error (exit 4) and nothing
// is written. Every file is staged in OUTDIR and committed together, so a failure leaves nothing behind.
#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "huygens/cli/commands.hpp"
#include "huygens/cli/exit_codes.hpp"
#include "huygens/cli/output.hpp"
#include "huygens/scenario/scenario.hpp"
#include "huygens/model/csv.hpp"
#include "huygens/planner/trajectory_sampler.hpp"
#include "commands/limit_flags.hpp"
#include "run/plan_refine.hpp"
#include "run/plan_route.hpp"
#include "run/plan_run.hpp"
#include "figures/plot_blocks.hpp"

namespace huygens {
namespace {

constexpr int kExitOk = 0;
constexpr int kExitInternal = 4;      // the planner produced a trajectory that fails the checker
constexpr int kExitNotConverged = 4;  // --refine: the refinement failed; the warm start is written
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
Status write_outputs(const PlanCommandOptions& o, const PlanRun& run, const PlanRefinement* refinement) {
  OutputDir dir(o.out_dir);
  for (const char* name : {"trajectory.csv", "approximate_trajectory.csv", "warm_start.csv", "plan.png", "plan.svg"})
    dir.supersede(name);  // an earlier run's files that this one does not write (kept only when staged below)
  Status status = dir.stage(trajectory_file_name(run), write_csv_string(trajectory_to_csv(run.trajectory)));
  if (status.ok() && refinement) {
    status = dir.stage("warm_start.csv", write_csv_string(trajectory_to_csv(refinement->warm_start)));
  }
  if (status.ok())
    status = dir.stage("summary.json", refinement ? refined_summary_json(run, *refinement) : plan_summary_json(run));
  if (status.ok() && o.plot) status = plot::stage_figure(dir, plan_figure(run), "plan");
  return status.ok() ? dir.commit() : status;
}

void print_summary(const PlanCommandOptions& o, const PlanRun& run, bool refined, std::ostream& out) {
  std::ostringstream os;
  os << "plan: " << o.scenario << ": ";
  if (run.refined && !run.trajectory.samples.empty()) {  // the rows and peaks below are the refined trajectory's
    os << "refined " << run.trajectory.samples.back().s_m << " m in " << run.trajectory.duration() << " s (warm start "
       << run.profile.length_m << " m in " << run.profile.duration_s << " s), ";
  } else {
    os << run.profile.length_m << " m in " << run.profile.duration_s << " s, ";
  }
  os << run.trajectory.samples.size() << " rows, " << run.built.transitions.size() << " transitions; peak/limit:";
  for (const char* q : {"v", "a", "omega", "alpha"}) {
    if (const QuantityWorst* w = run.report.find(q)) os << " " << q << " " << w->worst_abs / w->limit;
  }
  if (run.route) os << "\n" << route_summary_line(*run.route);
  os << "\nplan: wrote " << o.out_dir << "/{" << trajectory_file_name(run) << ", "
     << (refined ? "warm_start.csv, " : "") << "summary.json" << (o.plot ? ", plan.png, plan.svg}" : "}") << "\n";
  out << os.str();
}

}  // namespace

int run_plan(const PlanCommandOptions& options, std::ostream& out, std::ostream& err) {
  PlanRun run;
  Scenario scenario;
  if (options.refine.enabled) {
    if (const Status s = validate_refine_flags(options); !s.ok()) return fail(err, s);
  }
  if (const Status s = resolve_inputs(options, &scenario, &run.used); !s.ok()) return fail(err, s);
  Status route_status;  // a route search without an exact route: its files are written, then this is the exit
  if (scenario.route) {
    route_status = plan_route_run(scenario, &run);
    const bool approximate = route_status.code == StatusCode::kNoSolution && run.route->result.approximate;
    if (!route_status.ok() && !approximate) return fail(err, route_status);
  } else {
    run.built = build_path(scenario.path, run.used.limits);
    if (!run.built.status.ok()) {
      return fail(err, Status{run.built.status.code, options.scenario + ": " + run.built.status.message});
    }
  }
  run.profile = compute_speed_profile(run.built.path, run.used.limits, run.used.speeds);
  if (!run.profile.status.ok())
    return fail(err, Status{run.profile.status.code, "plan: " + run.profile.status.message});
  if (run.profile.duration_s / options.dt_s > kMaxRows) {
    return fail(err, Status::BadInput("plan: --dt " + str(options.dt_s) + " s gives more than " + str(kMaxRows) +
                                      " rows over " + str(run.profile.duration_s) + " s"));
  }
  run.trajectory = sample_trajectory(run.built.path, run.profile, {options.dt_s});
  run.report = check_trajectory(run.trajectory, run.used.limits);
  if (!run.report.ok) {
    err << "plan: internal error: the planned trajectory fails the checker; nothing written\n"
        << format_check_report(run.report, run.used.limits);
    return kExitInternal;
  }
  std::optional<PlanRefinement> refinement;  // not of an approximate route: it does not reach the goal
  if (options.refine.enabled && route_status.ok()) refinement = refine_plan(options.refine, &run);
  if (const Status s = write_outputs(options, run, refinement ? &*refinement : nullptr); !s.ok()) return fail(err, s);
  print_summary(options, run, refinement.has_value(), out);
  if (!route_status.ok()) return fail(err, route_status);
  if (refinement) {
    out << refine_summary_line(*refinement) << "\n";
    if (!refinement->refined && !refinement->no_gain) {
      err << refinement->reason << "\n";
      return kExitNotConverged;
    }
  }
  return kExitOk;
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
  sub->add_flag("--refine", o->refine.enabled, "refine into a minimum-time trajectory with Ipopt (docs/cli.md)");
  sub->add_option("--refine-intervals", o->refine.intervals, "transcription intervals, >= 2")->capture_default_str();
  sub->add_option("--refine-hessian", o->refine.hessian, "exact or lbfgs")->capture_default_str();
  sub->add_option("--refine-time-budget", o->refine.time_budget_s, "Ipopt CPU time budget [s]")->capture_default_str();
  return {sub, [o] { return run_plan(*o, std::cout, std::cerr); }};
}

}  // namespace huygens
