#include "scenario_robot.hpp"

#include <cmath>
#include <limits>

#include "huygens/model/csv.hpp"
#include "yaml_schema.hpp"

namespace huygens {
namespace {

using schema::check_keys;
using schema::fail;
using schema::key_node;
using schema::read_number;

constexpr const char* kContext = "robot.dynamics";

/// What the bound requires, for messages.
const char* bound_text(DynamicsBound bound) {
  switch (bound) {
    case DynamicsBound::kPositive:
      return "must be positive";
    case DynamicsBound::kNonNegative:
      return "must be >= 0";
    case DynamicsBound::kFinite:
      return "must be finite";
  }
  return "";
}

bool within(DynamicsBound bound, double x) {
  return bound == DynamicsBound::kPositive ? x > 0.0 : bound == DynamicsBound::kNonNegative ? x >= 0.0 : true;
}

RobotDynamics read_dynamics(const YAML::Node& robot, const DiffDriveGeometry& geometry) {
  const YAML::Node node = robot["dynamics"];
  const YAML::Node owner = key_node(robot, "dynamics");
  if (!node.IsMap()) fail(owner, std::string(kContext) + " must be a map, got " + schema::kind_of(node));
  const YAML::Node model_node = schema::require_key(node, "model", kContext);
  const std::string model_text = model_node.IsScalar() ? model_node.Scalar() : "";
  RobotDynamics d;
  if (!parse_dynamics_model(model_text, &d.model)) {
    fail(model_node, std::string(kContext) + ": unknown model '" + excerpt(model_text) + "'" +
                         schema::suggestion(model_text, {"wheels", "unicycle", "voltage"}, "models"));
  }
  const std::vector<DynamicsKey>& keys = dynamics_keys(d.model);
  const bool volts = d.model == DynamicsModel::kVoltage;  // its input limit is in V (voltage_dynamics.hpp)
  const char* limit_key = volts ? "voltage_limit" : "torque_limit";
  schema::Keys allowed{"model", limit_key};
  for (const DynamicsKey& k : keys) allowed.push_back(k.key);
  check_keys(node, allowed, std::string(kContext) + " (" + model_text + ")", owner);
  for (const DynamicsKey& k : keys) {
    const schema::Number n = read_number(node, k.key, kContext, k.unit);
    schema::require(within(k.bound, n.value), n, kContext, bound_text(k.bound));
    *k.field(&d) = n.value;
  }
  const double no_limit = std::numeric_limits<double>::infinity();
  double limit = no_limit;
  if (node[limit_key]) limit = schema::read_positive(node, limit_key, kContext, volts ? "V" : "N m");
  d.wheels.torque_limit_Nm = d.unicycle.torque_limit_Nm = d.voltage.voltage_limit_V = limit;
  d.voltage.wheel_radius_m = geometry.wheel_radius_m;
  d.unicycle.wheel_radius_m = geometry.wheel_radius_m;
  d.unicycle.half_track_m = 0.5 * geometry.track_width_m;
  if (d.model == DynamicsModel::kUnicycle) {
    const schema::Number m12 = read_number(node, "m12", kContext, "kg m^2");
    schema::require(std::abs(m12.value) < d.unicycle.m11_kgm2, m12, kContext,
                    "must satisfy |m12| < m11 = " + schema::text_of(node["m11"]) + " (M positive definite)");
  }
  std::string why;
  if (!d.IsValid(&why)) fail(owner, std::string(kContext) + ": " + why);  // a bound the table does not name
  return d;
}

}  // namespace

const std::vector<DynamicsKey>& dynamics_keys(DynamicsModel model) {
  using B = DynamicsBound;
  using D = RobotDynamics;
  static const std::vector<DynamicsKey> wheels = {
      {"H_left", "kg m^2", "left.inertia_kgm2", B::kPositive, [](D* d) { return &d->wheels.left.inertia_kgm2; }},
      {"viscous_left", "N m s", "left.viscous_Nms", B::kNonNegative, [](D* d) { return &d->wheels.left.viscous_Nms; }},
      {"coulomb_left", "N m", "left.coulomb_Nm", B::kNonNegative, [](D* d) { return &d->wheels.left.coulomb_Nm; }},
      {"H_right", "kg m^2", "right.inertia_kgm2", B::kPositive, [](D* d) { return &d->wheels.right.inertia_kgm2; }},
      {"viscous_right", "N m s", "right.viscous_Nms", B::kNonNegative,
       [](D* d) { return &d->wheels.right.viscous_Nms; }},
      {"coulomb_right", "N m", "right.coulomb_Nm", B::kNonNegative, [](D* d) { return &d->wheels.right.coulomb_Nm; }},
  };
  static const std::vector<DynamicsKey> unicycle = {
      {"m11", "kg m^2", "m11_kgm2", B::kPositive, [](D* d) { return &d->unicycle.m11_kgm2; }},
      {"m12", "kg m^2", "m12_kgm2", B::kFinite, [](D* d) { return &d->unicycle.m12_kgm2; }},
      {"c", "kg m^2", "coriolis_kgm2", B::kFinite, [](D* d) { return &d->unicycle.coriolis_kgm2; }},
      {"d11", "N m s", "d11_Nms", B::kNonNegative, [](D* d) { return &d->unicycle.d11_Nms; }},
      {"d22", "N m s", "d22_Nms", B::kNonNegative, [](D* d) { return &d->unicycle.d22_Nms; }},
      {"a1", "N", "a1_N", B::kNonNegative, [](D* d) { return &d->unicycle.friction.a1_N; }},
      {"b1", "N s/m", "b1_Nspm", B::kNonNegative, [](D* d) { return &d->unicycle.friction.b1_Nspm; }},
      {"a2", "N m", "a2_Nm", B::kNonNegative, [](D* d) { return &d->unicycle.friction.a2_Nm; }},
      {"b2", "N m s", "b2_Nms", B::kNonNegative, [](D* d) { return &d->unicycle.friction.b2_Nms; }},
  };
  static const std::vector<DynamicsKey> voltage = {
      // issue 10, V = kS sgn(v) + kV v + kA a per side, in parameter_names() order
      {"kA_left", "V s^2/m", "left.kA_Vs2pm", B::kPositive, [](D* d) { return &d->voltage.left.kA_Vs2pm; }},
      {"kV_left", "V s/m", "left.kV_Vspm", B::kPositive, [](D* d) { return &d->voltage.left.kV_Vspm; }},
      {"kS_left", "V", "left.kS_V", B::kNonNegative, [](D* d) { return &d->voltage.left.kS_V; }},
      {"kA_right", "V s^2/m", "right.kA_Vs2pm", B::kPositive, [](D* d) { return &d->voltage.right.kA_Vs2pm; }},
      {"kV_right", "V s/m", "right.kV_Vspm", B::kPositive, [](D* d) { return &d->voltage.right.kV_Vspm; }},
      {"kS_right", "V", "right.kS_V", B::kNonNegative, [](D* d) { return &d->voltage.right.kS_V; }},
  };
  if (model == DynamicsModel::kVoltage) return voltage;
  return model == DynamicsModel::kWheels ? wheels : unicycle;
}

RobotSpec read_robot(const YAML::Node& root) {
  RobotSpec spec;
  const DiffDriveGeometry defaults;
  const YAML::Node robot = root["robot"];
  if (!robot) return spec;
  check_keys(robot, {"wheel_radius", "track_width", "footprint_radius", "dynamics"}, "robot", key_node(root, "robot"));
  spec.wheel_radius_m = schema::read_positive(robot, "wheel_radius", "robot", "m", defaults.wheel_radius_m);
  spec.track_width_m = schema::read_positive(robot, "track_width", "robot", "m", defaults.track_width_m);
  if (robot["footprint_radius"]) {
    const schema::Number r = read_number(robot, "footprint_radius", "robot", "m");
    schema::require(r.value >= 0.0, r, "robot", "must be >= 0");
    spec.footprint_radius_m = r.value;
  }
  if (robot["dynamics"]) spec.dynamics = read_dynamics(robot, spec);
  return spec;
}

std::string robot_yaml(const RobotSpec& robot, const std::vector<std::string>& comment_lines) {
  std::string text;
  for (const std::string& line : comment_lines) text += "# " + line + "\n";
  const auto number = [](double x) { return format_csv_number(x); };
  text += "robot:\n  wheel_radius: " + number(robot.wheel_radius_m) +
          "\n  track_width: " + number(robot.track_width_m) + "\n";
  if (robot.footprint_radius_m) text += "  footprint_radius: " + number(*robot.footprint_radius_m) + "\n";
  if (!robot.dynamics) return text;
  RobotDynamics d = *robot.dynamics;
  text += std::string("  dynamics:\n    model: ") + to_string(d.model) + "\n";
  for (const DynamicsKey& k : dynamics_keys(d.model)) {
    text += std::string("    ") + k.key + ": " + number(*k.field(&d)) + "  # " + k.unit + "\n";
  }
  if (std::isfinite(d.torque_limit_Nm())) {
    text += d.model == DynamicsModel::kVoltage ? "    voltage_limit: " + number(d.torque_limit_Nm()) + "  # V\n"
                                               : "    torque_limit: " + number(d.torque_limit_Nm()) + "  # N m\n";
  }
  return text;
}

}  // namespace huygens
