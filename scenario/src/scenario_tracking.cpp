#include "scenario_tracking.hpp"

#include <cmath>
#include <string>

#include "huygens/scenario/controller_names.hpp"
#include "schema_tables.hpp"
#include "yaml_schema.hpp"

namespace huygens {
namespace {

using schema::check_keys;
using schema::fail;
using schema::key_node;
using schema::read_number;

Limits read_reference_limits(const YAML::Node& t, const Limits& limits) {
  const YAML::Node node = t["reference_limits"];
  Limits l = limits.scaled(0.5);
  if (!node) return l;
  schema::check_table_keys(node, schema::reference_limits_table(), key_node(t, "reference_limits"));
  schema::read_fields(node, schema::reference_limits_table(), &l);
  return l;
}

Pose2 read_offset(const YAML::Node& t) {
  const YAML::Node node = t["start_offset"];
  if (!node) return {};
  schema::check_table_keys(node, schema::start_offset_table(), key_node(t, "start_offset"));
  Pose2 p;
  schema::read_fields(node, schema::start_offset_table(), &p);
  return p;
}

// Reads each gain of `row` that is present in gains[row.name] into its slot, then checks the row's gains.
void read_gains(const YAML::Node& gains, const std::string& prefix, const ControllerRow& row, ControllerGains* out) {
  const YAML::Node node = gains[row.name];
  if (!node) return;
  const std::string ctx = prefix + "." + row.name;
  const std::vector<GainSlot> slots = row.gains(*out);
  schema::Keys keys;
  for (const GainSlot& slot : slots) keys.push_back(slot.name);
  check_keys(node, keys, ctx, key_node(gains, row.name));
  for (const GainSlot& slot : slots) {
    const schema::Number n = read_number(node, slot.name, ctx, "", *slot.value);
    schema::require(n.value >= 0.0, n, ctx, "must be >= 0");
    *slot.value = n.value;
  }
  std::string why;
  if (!row.valid(*out, &why)) fail(key_node(gains, row.name), ctx + ": " + why);
}

}  // namespace

void read_gains_block(const YAML::Node& gains, const std::string& context, const YAML::Node& owner,
                      ControllerGains* out, SynchronizationOptions* sync) {
  schema::Keys keys;
  for (const ControllerRow& row : controller_registry()) {
    if (row.gains || sync) keys.emplace_back(row.name);
  }
  check_keys(gains, keys, context, owner);
  if (sync) read_synchronization_gains(gains, context, sync);
  for (const ControllerRow& row : controller_registry()) {
    if (row.gains) read_gains(gains, context, row, out);
  }
}

TrackingSettings read_tracking(const YAML::Node& root, const Limits& limits, const RobotSpec& robot,
                               const std::string& source) {
  TrackingSettings s;
  if (robot.encoder) s.simulation.encoder = *robot.encoder;
  s.reference_limits = limits.scaled(0.5);
  const YAML::Node t = root["tracking"];
  if (!t) return s;
  const std::string ctx = "tracking";
  schema::check_table_keys(t, schema::tracking_table(), key_node(root, "tracking"));
  if (const YAML::Node c = t["controller"]) {
    const std::string name = c.IsScalar() ? c.Scalar() : "";
    if (const Status known = check_controller_name(name, "tracking.controller", true); !known.ok())
      fail(c, known.message);
    s.controller = name;
  }
  schema::read_fields(t, schema::tracking_table(), &s);  // sample_time, settle_time
  s.reference_limits = read_reference_limits(t, limits);
  if (t["encoder"]) {
    fail(key_node(t, "encoder"),
         "tracking.encoder has moved to robot.encoder {counts_per_rev, noise_std, seed} (docs/scenario.md)");
  }
  s.simulation.start_offset = read_offset(t);
  if (const YAML::Node gains = t["gains"]) {
    read_gains_block(gains, "tracking.gains", key_node(t, "gains"), &s.gains, &s.synchronization);
  }
  read_initial_wheel_error(t, &s);
  read_plant(t, robot, source, &s);
  return s;
}

}  // namespace huygens
