// `huygens track`: scenario -> reference path and exact time-optimal profile under the reference limits
// -> closed-loop simulation of one controller within the actuator limits -> checker on the true motion
// -> tracking.csv, summary.json, tracking.png, tracking.svg, and with --paper-figures paper_figures.png and
// paper_figures.svg (docs/cli.md). A run that diverged is written too (the files show what happened) and
// exits 4, whatever else it violated. Files are staged and committed together. `--controller synchronization` runs the
// torque-level wheel synchronization controller instead (track_sync.cpp); its body motion exceeding the scenario's
// limits exits 1 when the run did not diverge.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "figures/plot_tracking.hpp"
#include "huygens/cli/commands.hpp"
#include "run/track_run.hpp"

namespace huygens {
namespace {

constexpr int kExitOk = 0;
constexpr int kExitViolation = 1;  // the true motion fails the checker: a bug of the simulator or a controller
constexpr int kExitDiverged = 4;

void print_summary(const TrackCommandOptions& o, const TrackSetup& setup, const ControllerRun& run, std::ostream& out) {
  const TrackingMetrics& m = run.result.metrics;
  std::ostringstream os;
  os << "track: " << o.scenario << ", " << run.controller << ": " << run.status_name() << "; lateral error RMS "
     << kMm * m.rms_lateral_m << " mm, max " << kMm * m.max_lateral_m << " mm; max heading error "
     << kDeg * m.max_heading_rad << " deg; settled at " << value_text(3, m.settling_time_s) << " s, completed at "
     << value_text(3, m.completion_time_s) << " s (reference " << setup.reference_duration() << " s); final distance "
     << kMm * m.final_position_error_m << " mm; " << m.clipped_commands << " clipped commands\n"
     << "track: wrote " << o.out_dir << "/{tracking.csv, summary.json" << (o.plot ? ", tracking.png, tracking.svg" : "")
     << (o.plot && run.wheels ? ", synchronization.png, synchronization.svg" : "")
     << (o.paper_figures ? ", paper_figures.png, paper_figures.svg}" : "}") << "\n";
  out << os.str();
}

}  // namespace

int run_track(const TrackCommandOptions& options, std::ostream& out, std::ostream& err) {
  TrackSetup setup;
  if (const Status s = prepare_tracking("track", options.scenario, options.flags, options.controller, &setup);
      !s.ok()) {
    return report_failure(err, s);
  }
  const ControllerRun run = run_controller(setup, setup.scenario.tracking.controller);
  if (run.result.status.code == StatusCode::kBadInput) {
    return report_failure(err, Status::BadInput("track: " + run.result.status.message));
  }
  OutputDir dir(options.out_dir);
  for (const char* name : {"tracking.png", "tracking.svg", "synchronization.png", "synchronization.svg",
                           "paper_figures.png", "paper_figures.svg"})
    dir.supersede(name);  // an earlier run's figures, unless redrawn
  Status status = stage_run_files(dir, "", setup, run);
  if (status.ok() && options.plot) status = plot::stage_figure(dir, track_figure(setup, run), "tracking");
  if (status.ok() && options.plot && run.wheels) {
    status = plot::stage_figure(dir, synchronization_figure(setup, run), "synchronization");
  }
  if (status.ok() && options.paper_figures) {
    status = plot::stage_figure(dir, paper_figure(setup, run), "paper_figures");
  }
  if (status.ok()) status = dir.commit();
  if (!status.ok()) return report_failure(err, status);
  print_summary(options, setup, run, out);
  if (run.diverged()) {
    err << "track: " << run.result.status.message << " (files written)\n";
    if (!run.report.ok) err << "track: the motion before it diverged also exceeds the scenario's limits\n";
    return kExitDiverged;
  }
  if (!run.report.ok) {
    err << (run.wheels ? "track: the synchronization run's true motion exceeds the scenario's limits (the torque-level "
                         "plant is not bounded by them; files written)\n"
                       : "track: internal error: the true motion fails the checker (files written)\n")
        << format_check_report(run.report, setup.scenario.limits);
    return kExitViolation;
  }
  return kExitOk;
}

Command add_track_command(CLI::App& app) {
  auto o = std::make_shared<TrackCommandOptions>();
  const char* what =
      "Track the scenario's reference with one controller in closed-loop simulation; write "
      "tracking.csv, summary.json, tracking.png and tracking.svg to OUTDIR";
  CLI::App* sub = add_tracking_subcommand(app, "track", what, "tracking", o.get());
  sub->add_option("--controller", o->controller,
                  controller_names_text(true) + " (" + kSynchronizationController +
                      ": the torque-level wheel synchronization controller, docs/synchronization.md; overrides "
                      "tracking.controller)");
  sub->add_flag("--paper-figures", o->paper_figures,
                "also write paper_figures.png and paper_figures.svg: y(x), x(t), y(t), v(t), ω(t), φ(t) with the "
                "reference, as the planned-trajectories paper plots them");
  return {sub, [o] { return run_track(*o, std::cout, std::cerr); }};
}

}  // namespace huygens
