#include "scenario_tracking.hpp"

#include <cmath>
#include <string>

#include "huygens/scenario/controller_names.hpp"
#include "yaml_schema.hpp"

namespace huygens {
namespace {

using schema::check_keys;
using schema::fail;
using schema::key_node;
using schema::read_number;

Limits read_reference_limits(const YAML::Node& t, const Limits& limits) {
  const YAML::Node node = t["reference_limits"];
  if (!node) return limits.scaled(0.5);
  const std::string ctx = "tracking.reference_limits";
  check_keys(node, {"v_max", "a_max", "omega_max", "alpha_max"}, ctx, key_node(t, "reference_limits"));
  const Limits half = limits.scaled(0.5);
  return {schema::read_positive(node, "v_max", ctx, "m/s", half.v_max_mps),
          schema::read_positive(node, "a_max", ctx, "m/s^2", half.a_max_mps2),
          schema::read_positive(node, "omega_max", ctx, "rad/s", half.omega_max_radps),
          schema::read_positive(node, "alpha_max", ctx, "rad/s^2", half.alpha_max_radps2)};
}

EncoderOptions read_encoder(const YAML::Node& t) {
  EncoderOptions e;
  const YAML::Node node = t["encoder"];
  if (!node) return e;
  const std::string ctx = "tracking.encoder";
  check_keys(node, {"counts_per_rev", "noise_std", "seed"}, ctx, key_node(t, "encoder"));
  const schema::Number cpr = read_number(node, "counts_per_rev", ctx, "counts", e.counts_per_rev);
  schema::require(cpr.value >= 0.0 && cpr.value == std::floor(cpr.value) && cpr.value < 1e9, cpr, ctx,
                  "must be a whole number >= 1 (0: exact angles, synchronization controller only)");
  e.counts_per_rev = static_cast<int>(cpr.value);
  const schema::Number noise = read_number(node, "noise_std", ctx, "rad", e.noise_std_rad);
  schema::require(noise.value >= 0.0, noise, ctx, "must be >= 0");
  e.noise_std_rad = noise.value;
  const schema::Number seed = read_number(node, "seed", ctx, "", 1.0);
  schema::require(seed.value >= 0.0 && seed.value == std::floor(seed.value) && seed.value < 9e15, seed, ctx,
                  "must be a whole number >= 0");
  e.seed = static_cast<std::uint64_t>(seed.value);
  return e;
}

Pose2 read_offset(const YAML::Node& t) {
  const YAML::Node node = t["start_offset"];
  if (!node) return {};
  const std::string ctx = "tracking.start_offset";
  check_keys(node, {"x", "y", "theta", "theta_deg"}, ctx, key_node(t, "start_offset"));
  return {read_number(node, "x", ctx, "m", 0.0).value, read_number(node, "y", ctx, "m", 0.0).value,
          schema::read_angle(node, "theta", ctx, 0.0).value};
}

// Reads each gain that is present into its field.
template <typename Gains>
void read_gains(const YAML::Node& gains, const std::string& prefix, const char* name, const GainFields<Gains>& fields,
                Gains* out) {
  const YAML::Node node = gains[name];
  if (!node) return;
  const std::string ctx = prefix + "." + name;
  schema::Keys keys;
  for (const auto& f : fields) keys.push_back(f.name);
  check_keys(node, keys, ctx, key_node(gains, name));
  for (const auto& f : fields) {
    const schema::Number n = read_number(node, f.name, ctx, "", out->*(f.field));
    schema::require(n.value >= 0.0, n, ctx, "must be >= 0");
    out->*(f.field) = n.value;
  }
  std::string why;
  if (!out->IsValid(&why)) fail(key_node(gains, name), ctx + ": " + why);
}

}  // namespace

void read_gains_block(const YAML::Node& gains, const std::string& context, const YAML::Node& owner,
                      ControllerGains* out, SynchronizationOptions* sync) {
  schema::Keys keys{"linear", "pure_pursuit", "bang_bang"};
  if (sync) keys.push_back(kSynchronizationController);
  check_keys(gains, keys, context, owner);
  if (sync) read_synchronization_gains(gains, context, sync);
  read_gains(gains, context, "linear", linear_gain_fields(), &out->linear);
  read_gains(gains, context, "pure_pursuit", pure_pursuit_gain_fields(), &out->pure_pursuit);
  read_gains(gains, context, "bang_bang", bang_bang_gain_fields(), &out->bang_bang);
}

TrackingSettings read_tracking(const YAML::Node& root, const Limits& limits) {
  TrackingSettings s;
  s.reference_limits = limits.scaled(0.5);
  const YAML::Node t = root["tracking"];
  if (!t) return s;
  const std::string ctx = "tracking";
  check_keys(t,
             {"controller", "sample_time", "reference_limits", "encoder", "start_offset", "settle_time", "gains",
              "initial_wheel_error"},
             ctx, key_node(root, "tracking"));
  if (const YAML::Node c = t["controller"]) {
    const std::string name = c.IsScalar() ? c.Scalar() : "";
    if (const Status known = check_controller_name(name, "tracking.controller", true); !known.ok())
      fail(c, known.message);
    s.controller = name;
  }
  s.simulation.sample_time_s = schema::read_positive(t, "sample_time", ctx, "s", s.simulation.sample_time_s);
  const schema::Number settle = read_number(t, "settle_time", ctx, "s", s.simulation.settle_time_s);
  schema::require(settle.value >= 0.0, settle, ctx, "must be >= 0");
  s.simulation.settle_time_s = settle.value;
  s.reference_limits = read_reference_limits(t, limits);
  s.simulation.encoder = read_encoder(t);
  if (s.simulation.encoder.counts_per_rev == 0 && s.controller != kSynchronizationController) {
    fail(t["encoder"]["counts_per_rev"],
         "tracking.encoder: counts_per_rev 0 (exact angles) needs tracking.controller synchronization");
  }
  s.simulation.start_offset = read_offset(t);
  if (const YAML::Node gains = t["gains"]) {
    read_gains_block(gains, "tracking.gains", key_node(t, "gains"), &s.gains, &s.synchronization);
  }
  read_initial_wheel_error(t, s.initial_wheel_error_rad);
  return s;
}

}  // namespace huygens
