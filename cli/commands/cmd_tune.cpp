// `huygens tune`: scenario -> the reference as `huygens track` plans it -> the controller's gains searched by
// tune_gains (tracking/tuning.hpp: Subplex over the bounded gains, a stated cost over seeded start offsets,
// rejected gains) -> a held-out check on other offsets -> gains.yaml and tune_report.json (docs/cli.md),
// committed together.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "figures/plot_blocks.hpp"
#include "huygens/model/format_number.hpp"
#include "huygens/scenario/gains_file.hpp"
#include "huygens/tracking/tuning.hpp"
#include "report/summary_json.hpp"
#include "run/track_run.hpp"

namespace huygens {
namespace {

constexpr int kExitOk = 0;
constexpr int kExitSearchFailed = 4;
constexpr std::uint64_t kHeldOutSeedOffset = 1000;  // held-out offsets: seed + this

const char* const kAlgorithmReason =
    "Subplex (NLopt LN_SBPLX, Rowan 1990) is derivative-free and bounded, and copes with a cost that is computed by "
    "simulation (piecewise smooth, with small jumps from sampling and encoder quantisation) and flat at the rejection "
    "penalty where gains clip a command; BOBYQA's quadratic models assume a smooth cost";
const char* const kCostDefinition =
    "mean over the start offsets of J = rms(e_y) / 1 cm + rms(e_theta) / 0.05 rad + final distance to the end pose / "
    "1 cm; gains whose run diverges, clips a command or whose true motion fails the checker cost 1e6 "
    "(tracking/include/huygens/tracking/tuning.hpp)";

using summary::Json;
using summary::number;

Status check_options(const TuneCommandOptions& o) {
  if (o.evaluations < 1) {
    return Status::BadInput("tune: --evaluations " + std::to_string(o.evaluations) + " must be >= 1");
  }
  if (o.offsets < 0) return Status::BadInput("tune: --offsets " + std::to_string(o.offsets) + " must be >= 0");
  if (!(std::isfinite(o.time_budget_s) && o.time_budget_s > 0.0)) {
    return Status::BadInput("tune: --time-budget " + format_csv_number(o.time_budget_s) + " s must be positive");
  }
  if (o.controller.empty()) {
    return Status::BadInput("tune: --controller is required (" + controller_names_text(false) + ")");
  }
  return Status::Ok();
}

Json gains_json(const GainVector& g) {
  Json j = Json::object();
  for (std::size_t i = 0; i < g.names.size(); ++i) j[g.names[i]] = number(g.values[i]);
  return j;
}

Json cost_json(const CostBreakdown& c) {
  Json j = {{"cost", number(c.cost)}, {"runs", c.runs}, {"rejected", c.rejected}};
  if (c.rejected > 0) j["rejection"] = c.rejection;
  return j;
}

struct HeldOut {
  std::uint64_t seed = 0;
  int offsets = 0;
  CostBreakdown start, tuned;
};

std::string report_json(const TuneCommandOptions& o, const TrackSetup& setup, const TuneReport& r, int tuning_offsets,
                        const HeldOut& held) {
  Json j = {
      {"status", r.status.ok() ? "ok" : "failed"},
      {"message", r.status.message},
      {"scenario", setup.scenario_file},
      {"controller", o.controller},
      {"algorithm", "sbplx"},
      {"algorithm_reason", kAlgorithmReason},
      {"cost_definition", kCostDefinition},
      {"tuning_offsets",
       {{"seed", o.seed}, {"seeded", o.offsets}, {"count", tuning_offsets}, {"includes_scenario_start_offset", true}}},
      {"max_evaluations", o.evaluations},
      {"evaluations", r.evaluations},
      {"time_budget_s", number(o.time_budget_s)},
      {"seconds", number(r.seconds)},
      {"outcome", to_string(r.outcome)},
      {"hit_deadline", r.hit_deadline},
      {"termination", r.termination},
      {"initial_cost", number(r.initial_cost)},
      {"best_cost", number(r.best_cost)},
      {"improved", r.best_cost < r.initial_cost},
      {"initial_gains", gains_json(r.initial)},
      {"best_gains", gains_json(r.best)}};
  j["held_out"] = {{"seed", held.seed},
                   {"offsets", held.offsets},
                   {"initial_gains", cost_json(held.start)},
                   {"best_gains", cost_json(held.tuned)},
                   {"improved", held.tuned.cost < held.start.cost}};
  return summary::dump(j);
}

std::string gains_header(const TuneCommandOptions& o, const TrackSetup& setup, const TuneReport& r) {
  std::ostringstream os;
  os << "huygens tune " << setup.scenario_file << " --controller " << o.controller << " --evaluations " << o.evaluations
     << " --offsets " << o.offsets << " --seed " << o.seed << "\n"
     << "cost " << format_csv_number(r.initial_cost) << " -> " << format_csv_number(r.best_cost) << " after "
     << r.evaluations << " evaluations (" << r.termination << "); tune_report.json has the details";
  return os.str();
}

}  // namespace

int run_tune(const TuneCommandOptions& o, std::ostream& out, std::ostream& err) {
  if (const Status s = check_options(o); !s.ok()) return report_failure(err, s);
  const Deadline deadline = Deadline::after(o.time_budget_s);  // wall time from here: the set-up and the search
  TrackSetup setup;
  if (const Status s = prepare_tracking("tune", o.scenario, o.flags, o.controller, &setup); !s.ok()) {
    return report_failure(err, s);
  }
  const TrackingSettings& t = setup.scenario.tracking;
  const TrackingProblem problem{setup.reference.get(), setup.scenario.robot, setup.scenario.limits, t.simulation};
  TuneOptions options;
  options.controller = o.controller;
  options.offsets = seeded_offsets(o.offsets, o.seed);
  options.offsets.push_back(t.simulation.start_offset);
  options.max_evaluations = o.evaluations;
  options.deadline = deadline;
  if (o.progress) {
    options.progress = [&err, &o](int n, double best) {
      char line[128];
      std::snprintf(line, sizeof line, "\rtune: %d/%d evaluations, best cost %.4g   ", n, o.evaluations, best);
      err << line << std::flush;
    };
  }
  const TuneReport report = tune_gains(problem, t.gains, options);
  if (o.progress) err << "\n";
  if (report.status.code == StatusCode::kBadInput) {
    return report_failure(err, Status::BadInput("tune: " + report.status.message));
  }

  HeldOut held;
  held.seed = o.seed + kHeldOutSeedOffset;
  held.offsets = o.offsets > 0 ? o.offsets : 1;
  const std::vector<Pose2> held_offsets = seeded_offsets(held.offsets, held.seed);
  // On the dynamic plant the held-out runs draw other noise too: the encoders' and the drive's from other seeds.
  TrackingProblem held_problem = problem;
  if (held_problem.simulation.plant.model == PlantModel::kDynamics) {
    held_problem.simulation.encoder.seed += kHeldOutSeedOffset;
    held_problem.simulation.plant.imperfections.seed += kHeldOutSeedOffset;
  }
  held.start = tracking_cost(held_problem, o.controller, t.gains, held_offsets);
  held.tuned = tracking_cost(held_problem, o.controller, report.gains, held_offsets);

  OutputDir dir(o.out_dir);
  Status status = dir.stage("gains.yaml", gains_file_text(o.controller, report.gains, gains_header(o, setup, report)));
  const int tuning_offsets = static_cast<int>(options.offsets.size());
  if (status.ok()) status = dir.stage("tune_report.json", report_json(o, setup, report, tuning_offsets, held));
  if (status.ok()) status = dir.commit();
  if (!status.ok()) return report_failure(err, status);

  const bool failed = !report.status.ok() || report.best_cost >= kRejectedCost;
  std::ostringstream os;
  os << "tune: " << o.scenario << ", " << o.controller << ": cost " << format_csv_number(report.initial_cost) << " -> "
     << format_csv_number(report.best_cost) << " in " << report.evaluations << " evaluations, "
     << format_fixed(report.seconds, 1) << " s (" << report.termination
     << "); held out: " << format_csv_number(held.start.cost) << " -> " << format_csv_number(held.tuned.cost) << "\n"
     << "tune: wrote " << o.out_dir << "/{gains.yaml, tune_report.json}\n";
  out << os.str();
  if (failed) {
    err << "tune: the search failed: "
        << (report.status.ok() ? "every gains tried was rejected (" + report.termination + ")" : report.status.message)
        << " (files written with the gains it returned)\n";
    return kExitSearchFailed;
  }
  return kExitOk;
}

Command add_tune_command(CLI::App& app) {
  auto o = std::make_shared<TuneCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "tune",
      "Tune a controller's gains on the scenario over seeded start offsets (NLopt Subplex); write gains.yaml and "
      "tune_report.json to OUTDIR");
  sub->add_option("scenario", o->scenario, "scenario YAML (docs/scenario.md)")->required();
  sub->add_option("-o,--out", o->out_dir, "output directory, created when the files are written")->required();
  sub->add_option("--controller", o->controller, controller_names_text(false))->required();
  sub->add_option("--evaluations", o->evaluations, "most cost evaluations, >= 1")->capture_default_str();
  sub->add_option("--offsets", o->offsets, "seeded start offsets tuned on, besides the scenario's start_offset, >= 0")
      ->capture_default_str();
  sub->add_option("--seed", o->seed, "seed of the start offsets (the held-out check uses seed + 1000)")
      ->capture_default_str();
  sub->add_option("--time-budget", o->time_budget_s, "wall-clock cap on the search [s], > 0")->capture_default_str();
  add_tracking_flags(sub, &o->flags);
  return {sub, [o] {
            o->progress = isatty(STDERR_FILENO) != 0;
            return run_tune(*o, std::cout, std::cerr);
          }};
}

}  // namespace huygens
