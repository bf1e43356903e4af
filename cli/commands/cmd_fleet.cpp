// `huygens fleet`: scenario with a `fleet:` block -> coordinated path following of the robots in closed-loop
// simulation (tracking/fleet.hpp) -> robot_<id>.csv, coordination.csv, summary.json, fleet.png, fleet.svg
// (docs/cli.md, docs/fleet.md). A run that diverged is written too and exits 4.
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "figures/plot_blocks.hpp"
#include "huygens/cli/commands.hpp"
#include "huygens/cli/exit_codes.hpp"
#include "huygens/cli/output.hpp"
#include "huygens/model/csv.hpp"
#include "run/fleet_run.hpp"

namespace huygens {
namespace {

constexpr int kExitOk = 0;

int fail(std::ostream& err, const Status& s) {
  err << s.message << "\n";
  return exit_code(s);
}

}  // namespace

int run_fleet(const FleetCommandOptions& o, std::ostream& out, std::ostream& err) {
  if (o.delay_s && !(*o.delay_s >= 0.0 && std::isfinite(*o.delay_s))) {
    return fail(err, Status::BadInput("fleet: --delay " + format_csv_number(*o.delay_s) + " s must be >= 0"));
  }
  if (o.duration_s && !(*o.duration_s > 0.0 && std::isfinite(*o.duration_s))) {
    return fail(err, Status::BadInput("fleet: --duration " + format_csv_number(*o.duration_s) + " s must be positive"));
  }
  ScenarioResult loaded = load_scenario_file(o.scenario);
  if (!loaded.status.ok()) return fail(err, loaded.status);
  if (!loaded.scenario.fleet) return fail(err, Status::BadInput(o.scenario + ": no fleet: block (docs/scenario.md)"));
  FleetOptions options = *loaded.scenario.fleet;
  if (o.delay_s) options.channel.delay_s = *o.delay_s;
  if (o.duration_s) {
    options.metrics_from_s *= *o.duration_s / options.duration_s;  // the same share of the run
    options.duration_s = *o.duration_s;
  }
  const FleetResult r = simulate_fleet(options);
  if (r.status.code == StatusCode::kBadInput) return fail(err, Status::BadInput("fleet: " + r.status.message));

  OutputDir dir(o.out_dir);
  for (const char* name : {"fleet.png", "fleet.svg"}) dir.supersede(name);  // an earlier run's figure, unless redrawn
  Status status = Status::Ok();
  for (std::size_t i = 0; i < options.robots.size() && status.ok(); ++i) {
    status = dir.stage("robot_" + std::to_string(i + 1) + ".csv", fleet_robot_csv(r, static_cast<int>(i)));
  }
  if (status.ok()) status = dir.stage("coordination.csv", fleet_coordination_csv(options, r));
  if (status.ok()) status = dir.stage("summary.json", summary::dump(fleet_summary(o.scenario, options, r)));
  if (status.ok() && o.plot) status = plot::stage_figure(dir, fleet_figure(o.scenario, options, r), "fleet");
  if (status.ok()) status = dir.commit();
  if (!status.ok()) return fail(err, status);

  // A metric whose window holds no sample is absent (NaN, null in summary.json): said in words, not "nan".
  const auto rms_text = [](double rms, const char* unit) {
    std::ostringstream t;
    if (std::isnan(rms)) {
      t << "none (no sample in its window)";
    } else {
      t << rms << unit;
    }
    return t.str();
  };
  std::ostringstream os;
  os << "fleet: " << o.scenario << ": " << options.robots.size() << " robots, " << options.edges.size() << " edges, "
     << (r.diverged ? "diverged" : "ok") << " at t = " << r.end_time_s << " s\n";
  for (std::size_t i = 0; i < r.robots.size(); ++i) {
    const FleetRobotMetrics& m = r.robots[i];
    os << "  robot " << i + 1 << ": final distance to target " << m.final_position_error_m << " m, RMS "
       << rms_text(m.rms_position_error_m, " m") << " (from " << options.metrics_from_s << " s), theta_hat "
       << m.final_theta_hat << "\n";
  }
  for (const FleetEdgeMetrics& e : r.edges) {
    os << "  edge " << e.i + 1 << "-" << e.j + 1 << ": final coordination error " << e.final_error << ", RMS "
       << rms_text(e.rms_error, "") << "\n";
  }
  os << "fleet: wrote " << o.out_dir << "/{robot_1.." << options.robots.size() << ".csv, coordination.csv, summary.json"
     << (o.plot ? ", fleet.png, fleet.svg}" : "}") << "\n";
  out << os.str();
  if (r.diverged) {
    err << "fleet: " << r.status.message << " (files written)\n";
    return exit_code(r.status);
  }
  return kExitOk;
}

Command add_fleet_command(CLI::App& app) {
  auto o = std::make_shared<FleetCommandOptions>();
  CLI::App* sub =
      app.add_subcommand("fleet",
                         "Coordinated path following of a group of robots (docs/fleet.md); write robot_<id>.csv, "
                         "coordination.csv, summary.json, fleet.png and fleet.svg to OUTDIR");
  sub->add_option("scenario", o->scenario, "scenario YAML with a fleet: block (docs/scenario.md)")->required();
  sub->add_option("-o,--out", o->out_dir, "output directory, created when the files are written")->required();
  sub->add_option("--delay", o->delay_s, "communication delay tau [s], overrides fleet.communication.delay");
  sub->add_option("--duration", o->duration_s, "simulated time [s], overrides fleet.duration");
  sub->add_flag_callback(
      "--no-plot", [o] { o->plot = false; }, "do not write fleet.png and fleet.svg");
  return {sub, [o] { return run_fleet(*o, std::cout, std::cerr); }};
}

}  // namespace huygens
