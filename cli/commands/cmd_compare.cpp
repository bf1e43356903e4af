// `huygens compare`: every controller of kTrackingControllers on the same scenario and reference, as
// `huygens track` runs one -> comparison.md, comparison.csv, comparison.png, comparison.svg, and each
// controller's tracking.csv and summary.json in OUTDIR/CONTROLLER/ (docs/cli.md). A controller that
// diverges is a row with status "diverged", not a failure of the command. Files are committed together.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "figures/plot_blocks.hpp"
#include "huygens/cli/commands.hpp"
#include "run/track_run.hpp"

namespace huygens {
namespace {

constexpr int kExitOk = 0;
constexpr int kExitViolation = 1;  // some true motion fails the checker: a bug

Status write_outputs(const CompareCommandOptions& o, const TrackSetup& setup, const std::vector<ControllerRun>& runs) {
  OutputDir dir(o.out_dir);
  Status status = dir.stage("comparison.md", comparison_markdown(setup, runs));
  if (status.ok())
    status = dir.stage("comparison.csv",
                       comparison_csv(runs, setup.scenario.tracking.simulation.plant.model == PlantModel::kDynamics));
  if (status.ok() && o.plot) status = plot::stage_figure(dir, compare_figure(setup, runs), "comparison");
  for (const ControllerRun& run : runs) {
    if (status.ok()) status = stage_run_files(dir, run.controller + "/", setup, run);
  }
  return status.ok() ? dir.commit() : status;
}

}  // namespace

int run_compare(const CompareCommandOptions& options, std::ostream& out, std::ostream& err) {
  TrackSetup setup;
  if (const Status s = prepare_tracking("compare", options.scenario, options.flags, "", &setup); !s.ok()) {
    return report_failure(err, s);
  }
  std::vector<ControllerRun> runs;
  for (const std::string& controller : kTrackingControllers) {
    runs.push_back(run_controller(setup, controller));
    if (runs.back().result.status.code == StatusCode::kBadInput) {
      return report_failure(err, Status::BadInput("compare: " + runs.back().result.status.message));
    }
  }
  if (const Status s = write_outputs(options, setup, runs); !s.ok()) return report_failure(err, s);
  std::ostringstream os;
  os << "compare: " << options.scenario << ":";
  for (const ControllerRun& run : runs)
    os << " " << run.controller << " " << run.status_name() << (&run == &runs.back() ? "" : ",");
  os << "\ncompare: wrote " << options.out_dir << "/{comparison.md, comparison.csv"
     << (options.plot ? ", comparison.png, comparison.svg" : "") << "} and CONTROLLER/{tracking.csv, summary.json}\n";
  out << os.str();
  int code = kExitOk;
  for (const ControllerRun& run : runs) {
    if (run.report.ok) continue;
    err << "compare: internal error: " << run.controller << ": the true motion fails the checker (files written)\n"
        << format_check_report(run.report, setup.scenario.limits);
    code = kExitViolation;
  }
  return code;
}

Command add_compare_command(CLI::App& app) {
  auto o = std::make_shared<CompareCommandOptions>();
  const char* what =
      "Track the scenario's reference with every controller; write comparison.md, comparison.csv, "
      "comparison.png, comparison.svg and CONTROLLER/{tracking.csv, summary.json} to OUTDIR";
  CLI::App* sub = add_tracking_subcommand(app, "compare", what, "comparison", o.get());
  return {sub, [o] { return run_compare(*o, std::cout, std::cerr); }};
}

}  // namespace huygens
