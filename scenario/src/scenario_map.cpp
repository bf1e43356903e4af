// `goal`, `map` and `planner`: the route-search part of the scenario schema (docs/scenario.md, "Route search").
// Obstacles are numbered in file order in messages (map.obstacles[0] is the first entry of the list).
#include "scenario_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "schema_tables.hpp"
#include "yaml_schema.hpp"

namespace huygens {
namespace {

using schema::check_keys;
using schema::fail;
using schema::key_node;
using schema::read_number;

constexpr double kMaxIterations = 1e8;     ///< planner.iterations at most (memory: one tree vertex per iteration)
constexpr double kMaxSeed = 4294967295.0;  ///< planner.seed fits 32 bits

std::string schema_integer(double x) { return std::to_string(static_cast<long long>(x)); }

Pose2 read_goal(const YAML::Node& root) {
  const YAML::Node goal = schema::require_key(root, "goal", "the scenario (with map)");
  schema::check_table_keys(goal, schema::goal_table(), key_node(root, "goal"));
  Pose2 p;
  schema::read_fields(goal, schema::goal_table(), &p);
  return p;
}

/// A finite number that is an element of a list (`what` names it in messages).
double list_number(const YAML::Node& node, const std::string& what) {
  double value = 0.0;
  if (!schema::decode_number(node, &value)) fail(node, what + " must be a number, got " + schema::kind_of(node));
  if (!std::isfinite(value)) fail(node, what + " '" + schema::text_of(node) + "' must be a finite number");
  return value;
}

void read_bounds(const YAML::Node& map_node, ObstacleMap* map) {
  const YAML::Node bounds = schema::require_key(map_node, "bounds", "map");
  if (!bounds.IsSequence() || bounds.size() != 4) {
    fail(bounds.IsDefined() && !bounds.IsNull() ? bounds : key_node(map_node, "bounds"),
         "map.bounds must be a list [x_min, y_min, x_max, y_max] of 4 numbers [m], got " +
             (bounds.IsSequence() ? std::to_string(bounds.size()) + " numbers" : schema::kind_of(bounds)));
  }
  double b[4];
  const char* names[4] = {"x_min", "y_min", "x_max", "y_max"};
  for (std::size_t i = 0; i < 4; ++i) b[i] = list_number(bounds[i], std::string("map.bounds: ") + names[i]);
  if (!(b[0] < b[2]))
    fail(bounds[2], "map.bounds: x_max " + schema::text_of(bounds[2]) + " m must be greater than x_min " +
                        schema::text_of(bounds[0]) + " m");
  if (!(b[1] < b[3]))
    fail(bounds[3], "map.bounds: y_max " + schema::text_of(bounds[3]) + " m must be greater than y_min " +
                        schema::text_of(bounds[1]) + " m");
  map->x_min_m = b[0];
  map->y_min_m = b[1];
  map->x_max_m = b[2];
  map->y_max_m = b[3];
}

CircleObstacle read_circle(const YAML::Node& item, const std::string& name) {
  check_keys(item, {"x", "y", "r"}, name, item);
  CircleObstacle c;
  c.x_m = read_number(item, "x", name, "m").value;
  c.y_m = read_number(item, "y", name, "m").value;
  c.radius_m = schema::read_positive(item, "r", name, "m");
  return c;
}

PolygonObstacle read_polygon(const YAML::Node& item, const std::string& name) {
  PolygonObstacle poly;
  if (item.size() < 3) fail(item, name + ": " + std::to_string(item.size()) + " vertices, at least 3 needed");
  for (std::size_t i = 0; i < item.size(); ++i) {
    const YAML::Node v = item[i];
    const std::string vertex = name + ": vertex " + std::to_string(i);
    if (!v.IsSequence() || v.size() != 2) fail(v, vertex + " must be a pair [x, y] [m], got " + schema::kind_of(v));
    poly.vertices.push_back({list_number(v[0], vertex + " x"), list_number(v[1], vertex + " y")});
  }
  // Simplicity and area: the library's check, on a map that holds this polygon alone (its message names the
  // polygon by the library's index, replaced here by the file's).
  ObstacleMap alone;
  alone.x_min_m = alone.y_min_m = -std::numeric_limits<double>::max();
  alone.x_max_m = alone.y_max_m = std::numeric_limits<double>::max();
  alone.polygons.push_back(poly);
  const Status status = validate_obstacle_map(alone);
  if (!status.ok()) {
    const std::size_t colon = status.message.find(": ");
    fail(item, name + ": " + (colon == std::string::npos ? status.message : status.message.substr(colon + 2)));
  }
  return poly;
}

ObstacleMap read_map(const YAML::Node& root) {
  const YAML::Node node = schema::require_key(root, "map", "the scenario (with goal)");
  schema::check_table_keys(node, schema::map_table(), key_node(root, "map"));
  ObstacleMap map;
  read_bounds(node, &map);
  schema::read_fields(node, schema::map_table(), &map);
  const YAML::Node obstacles = node["obstacles"];
  if (!obstacles) return map;
  if (!obstacles.IsSequence()) {
    fail(key_node(node, "obstacles"),
         "map.obstacles must be a list of circles {x, y, r} and polygons [[x, y], ...], got " +
             schema::kind_of(obstacles));
  }
  std::vector<int> polygon_source;  // the map holds circles first: keep each obstacle's place in the file for messages
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const YAML::Node item = obstacles[i];
    const std::string name = "map.obstacles[" + std::to_string(i) + "]";
    if (item.IsMap()) {
      map.circles.push_back(read_circle(item, name + " (circle)"));
      map.source_index.push_back(static_cast<int>(i));
    } else if (item.IsSequence()) {
      map.polygons.push_back(read_polygon(item, name + " (polygon)"));
      polygon_source.push_back(static_cast<int>(i));
    } else {
      fail(item, name + " must be a circle {x, y, r} or a polygon [[x, y], ...], got " + schema::kind_of(item));
    }
  }
  map.source_index.insert(map.source_index.end(), polygon_source.begin(), polygon_source.end());
  return map;
}

RoutePlannerOptions read_planner(const YAML::Node& root) {
  RoutePlannerOptions o;
  const YAML::Node node = root["planner"];
  if (!node) return o;
  schema::check_table_keys(node, schema::planner_table(), key_node(root, "planner"));
  if (const YAML::Node name = node["name"]) {
    const std::string text = name.IsScalar() ? name.Scalar() : "";
    schema::Keys known(std::begin(kRoutePlannerNames), std::end(kRoutePlannerNames));
    if (std::find(known.begin(), known.end(), text) == known.end()) {
      fail(name, "planner: unknown name '" + (text.empty() ? schema::kind_of(name) : excerpt(text)) + "'" +
                     schema::suggestion(text, known, "planners"));
    }
    o.name = text;
  }
  const auto whole = [&](const char* key, double low, double high, double fallback) {
    const schema::Number n = read_number(node, key, "planner", "", fallback);
    if (!(n.value == std::floor(n.value) && n.value >= low && n.value <= high)) {
      fail(n.node, std::string("planner: ") + key + " " + schema::text_of(n.node) + " must be a whole number in [" +
                       schema_integer(low) + ", " + schema_integer(high) + "]");
    }
    return n.value;
  };
  o.iterations = static_cast<int>(whole("iterations", 1, kMaxIterations, o.iterations));
  o.seed = static_cast<std::uint32_t>(whole("seed", 0, kMaxSeed, o.seed));
  schema::read_fields(node, schema::planner_table(), &o);  // time_budget
  if (const YAML::Node flag = node["tangent_route"]) {
    const std::string text = flag.IsScalar() ? flag.Scalar() : "";
    if (text != "true" && text != "false") {
      fail(flag, "planner: tangent_route " + (text.empty() ? schema::kind_of(flag) : "'" + excerpt(text) + "'") +
                     " must be true or false");
    }
    o.tangent_route = text == "true";
  }
  return o;
}

}  // namespace

std::optional<RouteScenario> read_route_scenario(const YAML::Node& root) {
  if (!root["goal"] && !root["map"]) {
    if (root["planner"]) fail(key_node(root, "planner"), "planner is only allowed with goal and map (route search)");
    return std::nullopt;
  }
  if (root["path"]) {
    fail(key_node(root, "path"), "give either path or goal and map (route search), not both");
  }
  RouteScenario route;
  route.goal = read_goal(root);
  route.map = read_map(root);
  route.planner = read_planner(root);
  return route;
}

}  // namespace huygens
