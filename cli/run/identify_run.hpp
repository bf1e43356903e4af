#pragma once
// The pieces of `huygens identify` (cmd_identify.cpp): what was read and used, the report.json text
// (identify_report.cpp) and the figure (plot_identify.cpp).
#include <string>

#include "huygens/cli/identify_commands.hpp"
#include "huygens/estimation/angle_lattice.hpp"
#include "huygens/estimation/identify.hpp"
#include "huygens/plot/plot.hpp"
#include "huygens/scenario/scenario.hpp"
#include "report/summary_json.hpp"

namespace huygens {

struct IdentifyRun {
  IdentifyCommandOptions command;  ///< the flags as given
  RobotSpec robot;                 ///< the --robot file (its geometry is used)
  WheelLog log;
  IdentifyOptions options;  ///< what identify() was given
  /// The angle lattice looked for when neither --counts-per-rev nor robot.encoder gave a resolution
  /// (angle_lattice.hpp); `lattice_searched` false when one was given.
  bool lattice_searched = false;
  AngleLattice lattice;
  IdentifyReport report;
};

/// report.json: status, each parameter (estimate, std, identifiable, equation-error value) under its robot.yaml
/// key, the held-out NRMSE, the solver summary and the values used (docs/cli.md).
std::string identify_report_json(const IdentifyRun& run);

/// report.json's "checks": the refusal (or "none"), the input hold used, the excitation measures per wheel and the
/// thresholds (estimation/identify_checks.hpp).
summary::Json identify_checks_json(const IdentifyReport& report);

/// robot.yaml: the --robot geometry with the estimated dynamics; comment lines say where it comes from and which
/// parameters are not identifiable from the log.
std::string identified_robot_yaml(const IdentifyRun& run);

/// The robot.yaml keys of the parameters not identifiable from the log ("b1, a1"); empty when every one is.
std::string not_identifiable_keys(const IdentifyReport& report);

/// `huygens identify FILE.json` (a WPILib SysId log; identify_sysid.cpp): the voltage model, exit 0, 2 or 4.
int run_identify_sysid(const IdentifyCommandOptions& options, std::ostream& out, std::ostream& err);

/// Measured vs simulated wheel speeds on the held-out part, residuals below, the estimates as text.
plot::Figure identify_figure(const IdentifyRun& run);

}  // namespace huygens
