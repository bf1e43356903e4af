#pragma once
// The scenario file: one parser owns the whole schema; docs/scenario.md is its single reference.
#include <string>

#include "huygens/model/diff_drive.hpp"
#include "huygens/model/limits.hpp"
#include "huygens/model/status.hpp"
#include "huygens/planner/path_spec.hpp"
#include "huygens/tracking/controllers.hpp"
#include "huygens/tracking/simulator.hpp"

namespace huygens {

/// The `tracking:` block (docs/scenario.md): which controller, its gains, and the simulation set-up.
struct TrackingSettings {
  std::string controller = "linear";   ///< linear | pure_pursuit | bang_bang
  ControllerGains gains;                ///< tracking.gains.{linear, pure_pursuit, bang_bang}
  Limits reference_limits;              ///< the reference is planned under these (default: half of `limits`)
  SimulationOptions simulation;         ///< sample_time, start_offset, encoder, settle_time
};

/// Controllers `tracking.controller` (and `--controller`) accept.
inline constexpr auto& kTrackingControllers = kControllerNames;

struct Scenario {
  std::string source;          ///< file the scenario was read from (for messages)
  DiffDriveGeometry robot;     ///< `robot:` block
  Limits limits;               ///< `limits:` block (hard actuator limits)
  PathSpec path;               ///< `start:`, `path:` and `transitions:`
  TrackingSettings tracking;   ///< `tracking:` block
};

struct ScenarioResult {
  Status status;     ///< kBadInput with "FILE:LINE:COL: message" on any schema or value error
  Scenario scenario;
};

/// Reads and validates a scenario file. Never throws; every error names file, line/column (or segment
/// index) and the offending value.
ScenarioResult load_scenario_file(const std::string& path);

/// Same, from YAML text (`source_name` is used in messages in place of a file name).
ScenarioResult parse_scenario(const std::string& yaml_text, const std::string& source_name);

}  // namespace huygens
