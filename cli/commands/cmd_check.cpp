// `huygens check`: verifies a trajectory or tracking file against hard limits with the checker library
// (huygens/model/trajectory_check.hpp). The limits come from --scenario, overridden flag by flag.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <string>

#include "commands/limit_flags.hpp"
#include "huygens/cli/commands.hpp"
#include "huygens/cli/exit_codes.hpp"
#include "huygens/model/csv.hpp"
#include "huygens/model/trajectory_check.hpp"
#include "huygens/scenario/scenario.hpp"

namespace huygens {
namespace {

/// The limits to check against: the scenario's, then every flag given. Bad input -> message.
Status resolve_limits(const CheckCommandOptions& o, Limits* limits) {
  if (!o.scenario.empty()) {
    const ScenarioResult loaded = load_scenario_file(o.scenario);
    if (!loaded.status.ok()) return loaded.status;
    *limits = loaded.scenario.limits;
  }
  return apply_limit_flags(o.limit_flags, o.scenario.empty(), "check", limits);
}

}  // namespace

int run_check(const CheckCommandOptions& options, std::ostream& out, std::ostream& err) {
  Limits limits;
  Status status = resolve_limits(options, &limits);
  CsvTable table;
  if (status.ok()) status = read_csv(options.trajectory_csv, &table);
  Trajectory trajectory;
  TrajectoryCsvColumns present;
  if (status.ok()) status = trajectory_from_csv(table, &trajectory, options.trajectory_csv, &present);
  if (!status.ok()) {
    err << status.message << "\n";
    return exit_code(ExitCode::kBadInput);  // whatever the kind: the file or the limits cannot be used
  }

  CheckOptions check;
  check.check_arc_length = present.has_s;
  check.check_curvature = present.has_kappa;
  check.row_base = 2;  // sample 0 is on line 2 of the file, after the header
  const CheckReport report = check_trajectory(trajectory, limits, check);
  out << format_check_report(report, limits);
  return exit_code(report.ok ? ExitCode::kOk : ExitCode::kViolation);
}

Command add_check_command(CLI::App& app) {
  auto options = std::make_shared<CheckCommandOptions>();
  CLI::App* sub = app.add_subcommand("check",
                                     "Verify a trajectory or tracking CSV file against hard limits "
                                     "(exit 0 ok, 1 violation, 2 bad input)");
  sub->add_option("file", options->trajectory_csv, "trajectory CSV (columns t,x,y,theta,v,omega,a,alpha by name)")
      ->required();
  sub->add_option("--scenario", options->scenario, "scenario YAML whose limits to use");
  add_limit_flags(sub, &options->limit_flags);
  return {sub, [options] { return run_check(*options, std::cout, std::cerr); }};
}

}  // namespace huygens
