// The scenario parser: the whole schema of docs/scenario.md, one place. Every error is one line
// "FILE:LINE:COL: message" naming the key or segment and the value as written in the file.
#include "huygens/scenario/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <vector>

#include "huygens/model/format_number.hpp"
#include "huygens/model/input_text.hpp"
#include "huygens/planner/lane_change.hpp"
#include "scenario_fleet.hpp"
#include "scenario_map.hpp"
#include "scenario_robot.hpp"
#include "scenario_tracking.hpp"
#include "schema_tables.hpp"
#include "yaml_schema.hpp"

namespace huygens {
namespace {

using schema::check_keys;
using schema::check_table_keys;
using schema::fail;
using schema::key_node;
using schema::Number;
using schema::read_angle;
using schema::read_fields;
using schema::read_number;
using schema::require;
using schema::require_key;
using schema::yaml_reason;

constexpr const char* kTopLevel = "the scenario";

Limits read_limits(const YAML::Node& root) {
  const YAML::Node limits = require_key(root, "limits", kTopLevel);
  check_table_keys(limits, schema::limits_table(), key_node(root, "limits"));
  Limits l;
  read_fields(limits, schema::limits_table(), &l);
  return l;
}

Pose2 read_start(const YAML::Node& root) {
  const YAML::Node start = root["start"];
  if (!start) return {};
  check_table_keys(start, schema::start_table(), key_node(root, "start"));
  Pose2 p;
  read_fields(start, schema::start_table(), &p);
  return p;
}

TransitionMode read_transitions(const YAML::Node& root) {
  const YAML::Node node = root["transitions"];
  if (!node) return TransitionMode::kClothoid;
  const std::string text = node.IsScalar() ? node.Scalar() : "";
  if (text == "clothoid") return TransitionMode::kClothoid;
  if (text == "stop") return TransitionMode::kStop;
  fail(node, "transitions '" + excerpt(text) + "' must be 'clothoid' or 'stop'");
}

}  // namespace

/// One entry of `path:`, a single-key map such as `- arc: {radius: 1, angle_deg: 90}`; `index` is 1-based.
SegmentSpec read_segment(const YAML::Node& item, int index) {
  const std::string at = "segment " + std::to_string(index);
  if (!item.IsMap() || item.size() != 1) {
    fail(item, at + ": a segment is one entry such as '- line: {length: 1.0}', got " +
                   (item.IsMap() ? std::to_string(item.size()) + " keys" : schema::kind_of(item)));
  }
  const YAML::Node type_node = item.begin()->first;
  const YAML::Node body = item.begin()->second;
  const std::string type = type_node.Scalar();
  const std::string context = at + " (" + type + ")";
  SegmentSpec seg;
  schema::Keys types;
  for (const schema::SegmentTable& s : schema::segment_tables()) {
    types.emplace_back(s.name);
    if (type != s.name) continue;
    check_table_keys(body, s.table, type_node, context);
    seg.type = s.type;
    read_fields(body, s.table, &seg, context);
    if (seg.type == SegmentType::kLaneChange) {
      // The builder's bound (planner/lane_change.hpp), said here at the offset rather than later without a place.
      const Number offset = read_number(body, "offset", context, "m");
      require(std::abs(offset.value) < lane_change_max_ratio() * seg.length_m, offset, context,
              "must be smaller in magnitude than " + format_number(lane_change_max_ratio(), 4) + " x length " +
                  schema::text_of(body["length"]) + " m (a larger shift drives sideways)");
    }
    return seg;
  }
  fail(type_node,
       at + ": unknown segment type '" + excerpt(type) + "'" + schema::suggestion(type, types, "segment types"));
}

namespace {

std::vector<SegmentSpec> read_path(const YAML::Node& root) {
  if (!root["path"])
    fail(root, std::string(kTopLevel) + ": missing required key 'path' (or goal and map: a route search)");
  const YAML::Node path = root["path"];
  if (!path.IsSequence()) fail(key_node(root, "path"), "path must be a list of segments, got " + schema::kind_of(path));
  if (path.size() == 0) fail(path, "path is empty: give at least one segment");
  std::vector<SegmentSpec> segments;
  int index = 0;
  for (const YAML::Node& item : path) segments.push_back(read_segment(item, ++index));
  return segments;
}

Scenario read_scenario(const YAML::Node& root, const std::string& source) {
  if (!root.IsMap()) {
    fail(root,
         "a scenario is a map with keys robot, limits, start, transitions, path (or goal, map, planner), reference, "
         "tracking; got " +
             schema::kind_of(root));
  }
  check_keys(
      root,
      {"robot", "limits", "start", "transitions", "path", "goal", "map", "planner", "reference", "tracking", "fleet"},
      kTopLevel, root);
  Scenario s;
  s.source = source;
  s.robot = read_robot(root);
  s.limits = read_limits(root);
  s.path.start = read_start(root);
  s.path.transitions = read_transitions(root);
  s.route = read_route_scenario(root);
  // A route search replaces `path`; a fleet's robots have their own paths.
  if (!s.route && (!root["fleet"] || root["path"])) s.path.segments = read_path(root);
  s.time_law = read_time_law(root);
  s.tracking = read_tracking(root, s.limits, s.robot, source);
  if (root["fleet"]) s.fleet = read_fleet(root, s);
  return s;
}

/// Runs `read` on the parsed YAML text; a schema or YAML error becomes "FILE:LINE:COL: message".
Status parse_yaml(const std::string& yaml_text, const std::string& source_name,
                  const std::function<void(const YAML::Node&)>& read) {
  try {
    read(YAML::Load(yaml_text));
  } catch (const schema::SchemaError& e) {
    return Status::BadInput(schema::location(source_name, e.mark) + e.message);
  } catch (const YAML::Exception& e) {
    return Status::BadInput(schema::location(source_name, e.mark) + "invalid YAML: " + yaml_reason(e));
  }
  return Status::Ok();
}

}  // namespace

ScenarioResult parse_scenario(const std::string& yaml_text, const std::string& source_name) {
  ScenarioResult result;
  result.status = parse_yaml(yaml_text, source_name,
                             [&](const YAML::Node& root) { result.scenario = read_scenario(root, source_name); });
  return result;
}

RobotFileResult parse_robot_file(const std::string& yaml_text, const std::string& source_name) {
  RobotFileResult result;
  result.status = parse_yaml(yaml_text, source_name, [&](const YAML::Node& root) {
    if (!root.IsMap()) fail(root, "a robot file is a map with the one key robot; got " + schema::kind_of(root));
    check_keys(root, {"robot"}, "the robot file", root);
    require_key(root, "robot", "the robot file");
    result.robot = read_robot(root);
  });
  return result;
}

ScenarioResult load_scenario_file(const std::string& path) {
  ScenarioResult result;
  std::string text;
  result.status = read_input_file(path, &text);
  return result.status.ok() ? parse_scenario(text, path) : result;
}

RobotFileResult load_robot_file(const std::string& path) {
  RobotFileResult result;
  std::string text;
  result.status = read_input_file(path, &text);
  return result.status.ok() ? parse_robot_file(text, path) : result;
}

}  // namespace huygens
