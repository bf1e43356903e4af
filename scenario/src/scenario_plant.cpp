// `tracking.estimator` and `tracking.plant` (docs/scenario.md): the estimator every controller gets and the plant
// the closed loop drives (model/drive_plant.hpp).
#include <cmath>
#include <filesystem>
#include <string>

#include "scenario_tracking.hpp"
#include "schema_tables.hpp"
#include "yaml_schema.hpp"

namespace huygens {
namespace {

using schema::check_keys;
using schema::fail;
using schema::key_node;
using schema::read_number;

/// A relative error (true = nominal (1 + e)), > -1.
double read_relative_error(const YAML::Node& map, const std::string& key, const std::string& ctx, double fallback) {
  const schema::Number n = read_number(map, key, ctx, "", fallback);
  schema::require(n.value > -1.0, n, ctx, "must be > -1 (true = nominal (1 + error))");
  return n.value;
}

double read_non_negative(const YAML::Node& map, const std::string& key, const std::string& ctx, const std::string& unit,
                         double fallback) {
  const schema::Number n = read_number(map, key, ctx, unit, fallback);
  schema::require(n.value >= 0.0, n, ctx, "must be >= 0");
  return n.value;
}

/// The dynamics of `plant.robot_file` (relative to the scenario's folder), or of robot.dynamics.
RobotDynamics plant_dynamics(const YAML::Node& plant, const RobotSpec& robot, const std::string& source,
                             std::string* plant_source) {
  if (const YAML::Node file = plant["robot_file"]) {
    const std::string name = file.IsScalar() ? file.Scalar() : "";
    if (name.empty()) fail(file, "tracking.plant.robot_file must be a file name");
    const std::filesystem::path path = std::filesystem::path(source).parent_path() / name;
    const RobotFileResult loaded = load_robot_file(path.string());
    if (!loaded.status.ok()) fail(file, "tracking.plant.robot_file: " + loaded.status.message);
    if (!loaded.robot.dynamics) fail(file, "tracking.plant.robot_file " + path.string() + " has no robot.dynamics");
    *plant_source = path.string();
    return *loaded.robot.dynamics;
  }
  if (!robot.dynamics)
    fail(plant["model"], "tracking.plant.model dynamics needs robot.dynamics or tracking.plant.robot_file");
  *plant_source = "robot.dynamics";
  return *robot.dynamics;
}

}  // namespace

void read_plant(const YAML::Node& t, const RobotSpec& robot, const std::string& source, TrackingSettings* s) {
  if (const YAML::Node e = t["estimator"]) {
    if (!e.IsScalar() || !parse_estimator(e.Scalar(), &s->simulation.estimator))
      fail(e, "tracking.estimator must be odometry or banded; got " + schema::kind_of(e));
  }
  const YAML::Node plant = t["plant"];
  if (!plant) return;
  const std::string ctx = "tracking.plant";
  schema::check_table_keys(plant, schema::plant_table(), key_node(t, "plant"));
  PlantOptions& p = s->simulation.plant;
  if (const YAML::Node m = plant["model"]) {
    if (!m.IsScalar() || !parse_plant_model(m.Scalar(), &p.model))
      fail(m, "tracking.plant.model must be kinematic or dynamics; got " + schema::kind_of(m));
  }
  if (p.model == PlantModel::kKinematic) {
    check_keys(plant, {"model"}, ctx + " (model kinematic: the ideal plant takes no other key)", key_node(t, "plant"));
    return;
  }
  p.dynamics = plant_dynamics(plant, robot, source, &s->plant_source);
  if (const YAML::Node servo = plant["servo"]) {
    const std::string sc = ctx + ".servo";
    schema::check_table_keys(servo, schema::servo_table(), key_node(plant, "servo"));
    schema::read_fields(servo, schema::servo_table(), &p.servo);                // rate
    if (servo["kp"]) p.servo.kp = read_non_negative(servo, "kp", sc, "", 0.0);  // absent: derived (NaN)
    if (servo["ki"]) p.servo.ki = read_non_negative(servo, "ki", sc, "", 0.0);
  }
  PlantImperfections& e = p.imperfections;
  if (const YAML::Node r = plant["radius_error"]) {
    const std::string rc = ctx + ".radius_error";
    schema::check_table_keys(r, schema::radius_error_table(), key_node(plant, "radius_error"));
    e.radius_error_left = read_relative_error(r, "left", rc, e.radius_error_left);
    e.radius_error_right = read_relative_error(r, "right", rc, e.radius_error_right);
  }
  e.track_width_error = read_relative_error(plant, "track_width_error", ctx, e.track_width_error);
  schema::read_fields(plant, schema::plant_table(), &s->simulation);  // latency, traction_mu
  if (const YAML::Node n = plant["input_noise"]) {
    const std::string nc = ctx + ".input_noise";
    schema::check_table_keys(n, schema::input_noise_table(), key_node(plant, "input_noise"));
    schema::read_fields(n, schema::input_noise_table(), &s->simulation);  // std
    const schema::Number seed = read_number(n, "seed", nc, "", static_cast<double>(e.seed));
    schema::require(seed.value >= 0.0 && seed.value == std::floor(seed.value) && seed.value < 1.8e19, seed, nc,
                    "must be a whole number >= 0");
    e.seed = static_cast<std::uint64_t>(seed.value);
  }
  const schema::Number frac =
      read_number(plant, "saturated_fraction_max", ctx, "", s->simulation.saturated_fraction_max);
  schema::require(frac.value >= 0.0 && frac.value <= 1.0, frac, ctx, "must lie in [0, 1]");
  s->simulation.saturated_fraction_max = frac.value;
}

}  // namespace huygens
