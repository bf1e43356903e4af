#pragma once
// The scenario file: one parser owns the whole schema; docs/scenario.md is its single reference.
#include <optional>
#include <string>
#include <vector>

#include "huygens/model/diff_drive.hpp"
#include "huygens/model/encoder.hpp"
#include "huygens/model/limits.hpp"
#include "huygens/model/plant.hpp"
#include "huygens/model/status.hpp"
#include "huygens/planner/obstacle_map.hpp"
#include "huygens/planner/path_spec.hpp"
#include "huygens/planner/route_planner.hpp"
#include "huygens/tracking/controller_registry.hpp"
#include "huygens/tracking/controllers.hpp"
#include "huygens/tracking/fleet.hpp"
#include "huygens/tracking/simulator.hpp"
#include "huygens/tracking/synchronization.hpp"

namespace huygens {

/// The `tracking:` block (docs/scenario.md): which controller, its gains, and the simulation set-up.
struct TrackingSettings {
  std::string controller = "linear";  ///< a row of the controller registry (synchronization: track only)
  ControllerGains gains;              ///< tracking.gains.{linear, pure_pursuit, bang_bang}
  /// tracking.gains.synchronization (the model's inertia and viscous fields are set from robot.dynamics when the
  /// run is prepared, not here).
  SynchronizationOptions synchronization;
  double initial_wheel_error_rad[2] = {0.0, 0.0};  ///< tracking.initial_wheel_error {left, right}
  Limits reference_limits;                         ///< the reference is planned under these (default: half of `limits`)
  SimulationOptions simulation;  ///< sample_time, start_offset, settle_time; encoder from robot.encoder (or default)
  /// Where the dynamic plant's model came from: tracking.plant.robot_file's path, or "robot.dynamics"; "" kinematic.
  std::string plant_source;
};

/// The kinematic controllers (`compare` runs each; `tracking.controller` and `--controller` also accept
/// kSynchronizationController): the kinematic rows of the registry (tracking/controller_registry.hpp).
inline const std::vector<std::string>& kTrackingControllers = controller_names(ControllerLevel::kKinematic);

/// The `robot:` block (docs/scenario.md): the geometry (a DiffDriveGeometry, so that it passes wherever one is
/// asked for) and, when `robot.dynamics` is given, the plant (model/plant.hpp) that `simulate-log` drives.
struct RobotSpec : DiffDriveGeometry {
  std::optional<RobotDynamics> dynamics;
  std::optional<double> footprint_radius_m;  ///< `robot.footprint_radius` [m]; absent: half the track width
  /// `robot.encoder` {counts_per_rev, noise_std, seed}: the wheel encoders that `track`, `compare`, `tune` simulate,
  /// `simulate-log` logs through and `identify` models; absent: each command's default (docs/scenario.md).
  std::optional<EncoderSpec> encoder;

  /// The radius of the disc that holds the robot [m]: `footprint_radius`, or half the track width.
  double footprint_radius() const { return footprint_radius_m ? *footprint_radius_m : 0.5 * track_width_m; }
};

/// `goal`, `map` and `planner` (docs/scenario.md, "Route search"): the route is searched instead of given as `path`.
struct RouteScenario {
  Pose2 goal;
  ObstacleMap map;
  RoutePlannerOptions planner;  ///< name, iterations, time_budget, seed (the rest keeps its defaults)
};

/// `reference.time_law`: s(t) = sum_k coefficients[k] t^k [m] along the path, replacing the time-optimal profile
/// (synchronization controller only).
struct TimeLawSpec {
  std::vector<double> coefficients;
  double duration_s = 0.0;  ///< 0: the first rest point of s(t)
};

struct Scenario {
  std::string source;                   ///< file the scenario was read from (for messages)
  RobotSpec robot;                      ///< `robot:` block
  Limits limits;                        ///< `limits:` block (hard actuator limits)
  PathSpec path;                        ///< `start:`, `path:` and `transitions:` (no segments when `route` is set)
  std::optional<RouteScenario> route;   ///< `goal`, `map`, `planner`: exclusive with `path`
  TrackingSettings tracking;            ///< `tracking:` block
  std::optional<TimeLawSpec> time_law;  ///< `reference.time_law`
  std::optional<FleetOptions> fleet;    ///< `fleet:` block (huygens fleet; `path` is then optional)
};

struct ScenarioResult {
  Status status;  ///< kBadInput with "FILE:LINE:COL: message" on any schema or value error
  Scenario scenario;
};

/// Reads and validates a scenario file. Never throws; every error names file, line/column (or segment
/// index) and the offending value.
ScenarioResult load_scenario_file(const std::string& path);

/// Same, from YAML text (`source_name` is used in messages in place of a file name).
ScenarioResult parse_scenario(const std::string& yaml_text, const std::string& source_name);

struct RobotFileResult {
  Status status;  ///< kBadInput with "FILE:LINE:COL: message", as for scenarios
  RobotSpec robot;
};

/// Reads a robot file: a YAML map with the one key `robot`, in the scenario's `robot:` format (the same parser).
RobotFileResult load_robot_file(const std::string& path);
RobotFileResult parse_robot_file(const std::string& yaml_text, const std::string& source_name);

/// The robot file of `robot` (numbers in full precision, shortest round trip), each of `comment_lines` first as a
/// "# " line. load_robot_file reads it back to the same values.
std::string robot_yaml(const RobotSpec& robot, const std::vector<std::string>& comment_lines = {});

}  // namespace huygens
