#pragma once
// The field tables of the scenario schema's blocks (private to scenario/src; field_table.hpp says what a row is).
// robot.dynamics has its parameter tables in model/dynamics_params.hpp and tracking.gains.NAME the controllers' gain
// tables (tracking/controller_registry.hpp): they are used as they are, not repeated here.
#include "field_table.hpp"
#include "huygens/scenario/scenario.hpp"

namespace huygens::schema {

const Table<RobotSpec>& robot_table();
const Table<EncoderSpec>& encoder_table();
const Table<Limits>& limits_table();
/// The segment types of `path` (and of a fleet robot's `segments`), each with its keys: block "path.TYPE".
struct SegmentTable {
  const char* name;  ///< "line", "arc", "lane_change", "turn"
  SegmentType type;
  Table<SegmentSpec> table;
};
const std::vector<SegmentTable>& segment_tables();
const Table<Limits>& reference_limits_table();
const Table<Pose2>& start_table();  ///< also tracking.start_offset, fleet.robots[i].start / path_start (as context)
const Table<Pose2>& goal_table();
const Table<Pose2>& start_offset_table();
const Table<ObstacleMap>& map_table();
const Table<RoutePlannerOptions>& planner_table();
const Table<TimeLawSpec>& time_law_table();
const Table<TrackingSettings>& tracking_table();
const Table<TrackingSettings>& initial_wheel_error_table();
const Table<ServoOptions>& servo_table();
const Table<SimulationOptions>& plant_table();  ///< tracking.plant
const Table<SimulationOptions>& radius_error_table();
const Table<SimulationOptions>& input_noise_table();
const Table<FleetOptions>& fleet_table();
const Table<FleetRobotSpec>& fleet_robot_table();
/// A fleet robot's path entries with keys (`segments` is a list of `path` segments): block
/// "fleet.robots[i].path.TYPE".
struct FleetPathTable {
  const char* name;  ///< "line", "sinusoid", "tanh", "circle"
  FleetPathType type;
  Table<FleetPath> table;
};
const std::vector<FleetPathTable>& fleet_path_tables();
const Table<FleetOptions>& fleet_gains_table();
const Table<LeaderSpeed>& fleet_leader_table();
const Table<LeaderSpeed>& fleet_leader_w_table();
const Table<FleetOptions>& fleet_formation_table();
const Table<FleetOptions>& fleet_noise_table();
const Table<FleetOptions>& fleet_friction_table();
const Table<FleetOptions>& fleet_communication_table();
const Table<FleetOptions>& fleet_divergence_table();

}  // namespace huygens::schema
