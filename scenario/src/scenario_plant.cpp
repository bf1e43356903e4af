// `tracking.estimator` and `tracking.plant` (docs/scenario.md): the estimator every controller gets and the plant
// the closed loop drives (model/drive_plant.hpp).
#include <cmath>
#include <filesystem>
#include <limits>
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
double read_relative_error(const YAML::Node& map, const std::string& key, const std::string& ctx) {
  const schema::Number n = read_number(map, key, ctx, "", 0.0);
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
  check_keys(plant,
             {"model", "robot_file", "servo", "radius_error", "track_width_error", "latency", "traction_mu",
              "input_noise", "saturated_fraction_max"},
             ctx, key_node(t, "plant"));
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
    check_keys(r, {"left", "right"}, rc, key_node(plant, "radius_error"));
    e.radius_error_left = read_relative_error(r, "left", rc);
    e.radius_error_right = read_relative_error(r, "right", rc);
  }
  e.track_width_error = read_relative_error(plant, "track_width_error", ctx);
  e.latency_s = read_non_negative(plant, "latency", ctx, "s", 0.0);
  e.traction_mu = schema::read_positive(plant, "traction_mu", ctx, "", std::numeric_limits<double>::infinity());
  if (const YAML::Node n = plant["input_noise"]) {
    const std::string nc = ctx + ".input_noise";
    check_keys(n, {"std", "seed"}, nc, key_node(plant, "input_noise"));
    e.input_noise_std = read_non_negative(n, "std", nc, "", 0.0);
    const schema::Number seed = read_number(n, "seed", nc, "", 1.0);
    schema::require(seed.value >= 0.0 && seed.value == std::floor(seed.value) && seed.value < 1.8e19, seed, nc,
                    "must be a whole number >= 0");
    e.seed = static_cast<std::uint64_t>(seed.value);
  }
  const schema::Number frac = read_number(plant, "saturated_fraction_max", ctx, "", 0.5);
  schema::require(frac.value >= 0.0 && frac.value <= 1.0, frac, ctx, "must lie in [0, 1]");
  s->simulation.saturated_fraction_max = frac.value;
}

}  // namespace huygens
