#include "scenario_robot.hpp"

#include <cmath>
#include <type_traits>
#include <variant>

#include "huygens/model/csv.hpp"
#include "schema_tables.hpp"
#include "yaml_schema.hpp"

namespace huygens {
namespace {

using schema::check_keys;
using schema::fail;
using schema::key_node;
using schema::read_number;

constexpr const char* kContext = "robot.dynamics";

/// The keys of one model's table (param_table), read with their units and bounds, and its input limit.
template <typename Model>
Model read_model(const YAML::Node& node, const YAML::Node& owner, const std::string& model_text,
                 const DiffDriveGeometry& geometry) {
  const ParamTable<Model>& table = param_table<Model>();
  schema::Keys allowed{"model", table.input_limit.key};
  for (const ParamField<Model>& p : table.params) allowed.push_back(p.key);
  check_keys(node, allowed, std::string(kContext) + " (" + model_text + ")", owner);
  Model m;
  for (const ParamField<Model>& p : table.params) {
    const schema::Number n = read_number(node, p.key, kContext, p.unit);
    schema::require(within_bound(p.bound, n.value), n, kContext, bound_text(p.bound));
    p.set(&m, n.value);
  }
  const InputLimitField<Model>& limit = table.input_limit;
  if (node[limit.key]) m.*(limit.member) = schema::read_positive(node, limit.key, kContext, limit.unit);
  m.use_geometry(geometry);
  if (table.definite) {
    const ParamField<Model>&d = table.params[table.definite->diagonal], &o = table.params[table.definite->off_diagonal];
    const schema::Number off = read_number(node, o.key, kContext, o.unit);
    schema::require(std::abs(off.value) < d.get(m), off, kContext,
                    std::string("must satisfy |") + o.key + "| < " + d.key + " = " + schema::text_of(node[d.key]) +
                        " (" + table.definite->matrix + " positive definite)");
  }
  std::string why;
  if (!m.IsValid(&why)) fail(owner, std::string(kContext) + ": " + why);  // a bound the table does not name
  return m;
}

RobotDynamics read_dynamics(const YAML::Node& robot, const DiffDriveGeometry& geometry) {
  const YAML::Node node = robot["dynamics"];
  const YAML::Node owner = key_node(robot, "dynamics");
  if (!node.IsMap()) fail(owner, std::string(kContext) + " must be a map, got " + schema::kind_of(node));
  const YAML::Node model_node = schema::require_key(node, "model", kContext);
  const std::string model_text = model_node.IsScalar() ? model_node.Scalar() : "";
  DynamicsModel model;
  if (!parse_dynamics_model(model_text, &model)) {
    schema::Keys models;
    for_each_dynamics_model([&](const auto& m) { models.push_back(param_table(m).name); });
    fail(model_node, std::string(kContext) + ": unknown model '" + excerpt(model_text) + "'" +
                         schema::suggestion(model_text, models, "models"));
  }
  return std::visit(
      [&](const auto& prototype) -> RobotDynamics {
        return read_model<std::decay_t<decltype(prototype)>>(node, owner, model_text, geometry);
      },
      make_dynamics(model));
}

}  // namespace

/// `robot.encoder` {counts_per_rev, noise_std [rad], seed}, checked by EncoderSpec::IsValid (the one rule).
EncoderSpec read_encoder(const YAML::Node& robot) {
  EncoderSpec e;
  const YAML::Node node = robot["encoder"];
  const std::string ctx = "robot.encoder";
  schema::check_table_keys(node, schema::encoder_table(), key_node(robot, "encoder"));
  const schema::Number cpr = read_number(node, "counts_per_rev", ctx, "counts", e.counts_per_rev);
  e.counts_per_rev = cpr.value;
  const schema::Number noise = read_number(node, "noise_std", ctx, "rad", e.noise_std_rad);
  e.noise_std_rad = noise.value;
  if (std::string why; !e.IsValid(&why)) {
    EncoderSpec counts_only = e;
    counts_only.noise_std_rad = 0.0;
    fail(counts_only.IsValid(nullptr) ? noise.node : cpr.node, ctx + ": " + why);
  }
  const schema::Number seed = read_number(node, "seed", ctx, "", static_cast<double>(e.seed));
  schema::require(seed.value >= 0.0 && seed.value == std::floor(seed.value) && seed.value < 9e15, seed, ctx,
                  "must be a whole number >= 0");
  e.seed = static_cast<std::uint64_t>(seed.value);
  return e;
}

RobotSpec read_robot(const YAML::Node& root) {
  RobotSpec spec;
  const YAML::Node robot = root["robot"];
  if (!robot) return spec;
  schema::check_table_keys(robot, schema::robot_table(), key_node(root, "robot"));
  schema::read_fields(robot, schema::robot_table(), &spec);  // wheel_radius, track_width
  if (robot["footprint_radius"]) {
    const schema::Number r = read_number(robot, "footprint_radius", "robot", "m");
    schema::require(r.value >= 0.0, r, "robot", "must be >= 0");
    spec.footprint_radius_m = r.value;
  }
  if (robot["dynamics"]) spec.dynamics = read_dynamics(robot, spec);
  if (robot["encoder"]) spec.encoder = read_encoder(robot);
  return spec;
}

std::string robot_yaml(const RobotSpec& robot, const std::vector<std::string>& comment_lines) {
  std::string text;
  for (const std::string& line : comment_lines) text += "# " + line + "\n";
  const auto number = [](double x) { return format_csv_number(x); };
  text += "robot:\n  wheel_radius: " + number(robot.wheel_radius_m) +
          "\n  track_width: " + number(robot.track_width_m) + "\n";
  if (robot.footprint_radius_m) text += "  footprint_radius: " + number(*robot.footprint_radius_m) + "\n";
  if (const auto& e = robot.encoder) {
    text += "  encoder: {counts_per_rev: " + number(e->counts_per_rev) + ", noise_std: " + number(e->noise_std_rad) +
            ", seed: " + std::to_string(e->seed) + "}\n";
  }
  if (!robot.dynamics) return text;
  std::visit(
      [&](const auto& m) {
        const auto& table = param_table(m);
        text += std::string("  dynamics:\n    model: ") + table.name + "\n";
        for (const auto& p : table.params)
          text += std::string("    ") + p.key + ": " + number(p.get(m)) + "  # " + p.unit + "\n";
        const double limit = m.*(table.input_limit.member);
        if (std::isfinite(limit))
          text += std::string("    ") + table.input_limit.key + ": " + number(limit) + "  # " + table.input_limit.unit +
                  "\n";
      },
      *robot.dynamics);
  return text;
}

}  // namespace huygens
