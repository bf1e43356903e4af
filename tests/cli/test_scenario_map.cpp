// The route-search keys of the scenario parser (`goal`, `map`, `planner`, `robot.footprint_radius`): a good file's
// values and defaults, and one test per kind of bad value, each asserting kBadInput with FILE:LINE:COL and the item.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <string>

#include "huygens/scenario/scenario.hpp"

namespace huygens {
namespace {

const std::string kLimits = "limits: {v_max: 0.2, a_max: 0.2, omega_max: 0.7, alpha_max: 0.7}\n";  // line 1
const std::string kGoal = "goal: {x: 4, y: 1, theta_deg: 90}\n";                                   // line 2

void expect_bad(const std::string& yaml, std::initializer_list<std::string> parts) {
  const ScenarioResult r = parse_scenario(yaml, "bad.yaml");
  ASSERT_EQ(r.status.code, StatusCode::kBadInput) << yaml;
  EXPECT_EQ(r.status.message.find('\n'), std::string::npos) << r.status.message;
  for (const std::string& part : parts) EXPECT_NE(r.status.message.find(part), std::string::npos) << r.status.message;
}

/// Limits, goal, then `map:` at line 3 with the given body lines (from line 4).
std::string with_map(const std::string& body) { return kLimits + kGoal + "map:\n" + body; }

TEST(ScenarioMap, ParsesGoalMapPlannerAndFootprint) {
  const std::string yaml =
      "robot: {track_width: 0.4, footprint_radius: 0.25}\n" + kLimits + kGoal +
      "start: {x: 0.5, y: 0.5}\n"
      "map:\n"
      "  bounds: [0, 0, 6, 3]\n"
      "  clearance: 0.05\n"
      "  obstacles:\n"
      "    - {x: 2, y: 1.5, r: 0.4}\n"
      "    - [[3, 0], [3.5, 0], [3.5, 2], [3, 2]]\n"
      "    - {x: 5, y: 2.5, r: 0.2}\n"
      "planner: {name: rrt_connect, iterations: 500, time_budget: 0.5, seed: 7, tangent_route: false}\n";
  const ScenarioResult r = parse_scenario(yaml, "good.yaml");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const Scenario& s = r.scenario;
  ASSERT_TRUE(s.route.has_value());
  EXPECT_TRUE(s.path.segments.empty());
  EXPECT_EQ(s.route->goal.x_m, 4.0);
  EXPECT_EQ(s.route->goal.y_m, 1.0);
  EXPECT_NEAR(s.route->goal.theta_rad, M_PI / 2, 1e-15);
  const ObstacleMap& m = s.route->map;
  EXPECT_EQ(m.x_min_m, 0.0);
  EXPECT_EQ(m.y_min_m, 0.0);
  EXPECT_EQ(m.x_max_m, 6.0);
  EXPECT_EQ(m.y_max_m, 3.0);
  EXPECT_EQ(m.clearance_m, 0.05);
  ASSERT_EQ(m.circles.size(), 2u);
  EXPECT_EQ(m.circles[1].x_m, 5.0);
  EXPECT_EQ(m.circles[1].radius_m, 0.2);
  ASSERT_EQ(m.polygons.size(), 1u);
  ASSERT_EQ(m.polygons[0].vertices.size(), 4u);
  EXPECT_EQ(m.polygons[0].vertices[2].x_m, 3.5);
  EXPECT_EQ(m.polygons[0].vertices[2].y_m, 2.0);
  EXPECT_EQ(s.route->planner.name, "rrt_connect");
  EXPECT_EQ(s.route->planner.iterations, 500);
  EXPECT_EQ(s.route->planner.time_budget_s, 0.5);
  EXPECT_EQ(s.route->planner.seed, 7u);
  EXPECT_FALSE(s.route->planner.tangent_route);
  EXPECT_EQ(s.robot.footprint_radius(), 0.25);
  EXPECT_EQ(s.path.start.x_m, 0.5);
}

TEST(ScenarioMap, AppliesDefaults) {
  const ScenarioResult r = parse_scenario(with_map("  bounds: [0, 0, 5, 5]\n"), "min.yaml");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const RoutePlannerOptions defaults;
  ASSERT_TRUE(r.scenario.route.has_value());
  EXPECT_TRUE(r.scenario.route->map.circles.empty());
  EXPECT_TRUE(r.scenario.route->map.polygons.empty());
  EXPECT_EQ(r.scenario.route->map.clearance_m, 0.0);
  EXPECT_EQ(r.scenario.route->planner.name, defaults.name);
  EXPECT_EQ(r.scenario.route->planner.iterations, defaults.iterations);
  EXPECT_EQ(r.scenario.route->planner.seed, defaults.seed);
  EXPECT_TRUE(r.scenario.route->planner.tangent_route);
  EXPECT_EQ(r.scenario.robot.footprint_radius(), 0.5 * r.scenario.robot.track_width_m);
}

TEST(ScenarioMap, ReadsTheShippedMaps) {
  for (const char* name : {"examples/map_office.yaml", "examples/map_circles.yaml", "examples/map_narrow.yaml"}) {
    const ScenarioResult r = load_scenario_file(std::string(HUYGENS_SOURCE_DIR) + "/" + name);
    ASSERT_TRUE(r.status.ok()) << name << ": " << r.status.message;
    EXPECT_TRUE(r.scenario.route.has_value()) << name;
  }
}

TEST(ScenarioMapBadInput, PathAndGoalAreExclusive) {
  expect_bad(with_map("  bounds: [0, 0, 5, 5]\n") + "path:\n  - line: {length: 1}\n",
             {"bad.yaml:5:1:", "give either path or goal and map"});
}

TEST(ScenarioMapBadInput, GoalNeedsMapAndMapNeedsGoal) {
  expect_bad(kLimits + kGoal, {"bad.yaml:", "missing required key 'map'"});
  expect_bad(kLimits + "map: {bounds: [0, 0, 5, 5]}\n", {"bad.yaml:", "missing required key 'goal'"});
  expect_bad(kLimits + "planner: {seed: 1}\npath:\n  - line: {length: 1}\n",
             {"bad.yaml:2:1:", "planner is only allowed with goal and map"});
}

TEST(ScenarioMapBadInput, Goal) {
  expect_bad(kLimits + "goal: {x: 1}\nmap: {bounds: [0, 0, 5, 5]}\n",
             {"bad.yaml:2:", "goal: missing required key 'y'"});
  expect_bad(kLimits + "goal: {x: 1, y: 2}\nmap: {bounds: [0, 0, 5, 5]}\n",
             {"bad.yaml:2:", "goal: missing required key 'theta' (or 'theta_deg')"});
  expect_bad(kLimits + "goal: {x: .nan, y: 2, theta: 0}\nmap: {bounds: [0, 0, 5, 5]}\n",
             {"bad.yaml:2:11:", "goal: x .nan must be a finite number"});
  expect_bad(kLimits + "goal: {x: 1, y: 2, theta: 0, z: 1}\nmap: {bounds: [0, 0, 5, 5]}\n",
             {"bad.yaml:2:30:", "unknown key 'z' in goal"});
}

TEST(ScenarioMapBadInput, Bounds) {
  expect_bad(with_map("  obstacles: []\n"), {"bad.yaml:", "map: missing required key 'bounds'"});
  expect_bad(with_map("  bounds: [0, 0, 5]\n"), {"bad.yaml:4:11:", "map.bounds must be a list", "got 3 numbers"});
  expect_bad(with_map("  bounds: [0, 0, x, 5]\n"), {"bad.yaml:4:18:", "map.bounds: x_max must be a number, got 'x'"});
  expect_bad(with_map("  bounds: [0, 0, .inf, 5]\n"), {"bad.yaml:4:18:", "x_max '.inf' must be a finite number"});
  expect_bad(with_map("  bounds: [3, 0, 2, 5]\n"), {"bad.yaml:4:18:", "x_max 2 m must be greater than x_min 3 m"});
  expect_bad(with_map("  bounds: [0, 5, 2, 5]\n"), {"bad.yaml:4:21:", "y_max 5 m must be greater than y_min 5 m"});
  expect_bad(with_map("  bounds: {x: 1}\n"), {"bad.yaml:4:11:", "map.bounds must be a list", "got a map"});
}

TEST(ScenarioMapBadInput, ClearanceAndUnknownKeys) {
  expect_bad(with_map("  bounds: [0, 0, 5, 5]\n  clearance: -0.1\n"),
             {"bad.yaml:5:14:", "map: clearance -0.1 m must be >= 0"});
  expect_bad(with_map("  bounds: [0, 0, 5, 5]\n  clearence: 0.1\n"),
             {"bad.yaml:5:3:", "unknown key 'clearence' in map; did you mean 'clearance'?"});
  expect_bad(with_map("  bounds: [0, 0, 5, 5]\n  obstacles: {x: 1}\n"),
             {"bad.yaml:5:3:", "map.obstacles must be a list"});
}

TEST(ScenarioMapBadInput, Circles) {
  const std::string b = "  bounds: [0, 0, 5, 5]\n  obstacles:\n";  // obstacles from line 6
  expect_bad(with_map(b + "    - {x: 1, y: 1, r: 0}\n"),
             {"bad.yaml:6:23:", "map.obstacles[0] (circle): r 0 m must be positive"});
  expect_bad(with_map(b + "    - {x: 1, y: 1, r: 1}\n    - {x: 1, y: 1, r: -2}\n"),
             {"bad.yaml:7:23:", "map.obstacles[1] (circle): r -2 m must be positive"});
  expect_bad(with_map(b + "    - {x: 1, y: 1, radius: 1}\n"),
             {"bad.yaml:6:20:", "unknown key 'radius' in map.obstacles[0] (circle)"});
  expect_bad(with_map(b + "    - {x: 1, r: 1}\n"),
             {"bad.yaml:6:", "map.obstacles[0] (circle): missing required key 'y'"});
  expect_bad(with_map(b + "    - 3\n"), {"bad.yaml:6:7:", "map.obstacles[0] must be a circle {x, y, r} or a polygon"});
}

TEST(ScenarioMapBadInput, Polygons) {
  const std::string b = "  bounds: [0, 0, 5, 5]\n  obstacles:\n";
  expect_bad(with_map(b + "    - [[0, 0], [1, 0]]\n"),
             {"bad.yaml:6:7:", "map.obstacles[0] (polygon): 2 vertices, at least 3"});
  expect_bad(with_map(b + "    - [[0, 0], [1, 0], [1]]\n"),
             {"bad.yaml:6:24:", "map.obstacles[0] (polygon): vertex 2 must be a pair [x, y] [m], got a list"});
  expect_bad(with_map(b + "    - [[0, 0], [1, 0], [1, y]]\n"),
             {"bad.yaml:6:28:", "vertex 2 y must be a number, got 'y'"});
  expect_bad(with_map(b + "    - {x: 1, y: 1, r: 1}\n    - [[0, 0], [1, 1], [1, 0], [0, 1]]\n"),
             {"bad.yaml:7:7:", "map.obstacles[1] (polygon): edges 0 and 2 intersect"});
  expect_bad(with_map(b + "    - [[0, 0], [1, 1], [2, 2]]\n"),
             {"bad.yaml:6:7:", "map.obstacles[0] (polygon): zero area"});
}

TEST(ScenarioMapBadInput, Planner) {
  const std::string b = with_map("  bounds: [0, 0, 5, 5]\n");  // planner at line 5
  expect_bad(b + "planner: {name: rrt}\n", {"bad.yaml:5:17:", "planner: unknown name 'rrt'", "rrt_star"});
  expect_bad(b + "planner: {iterations: 0}\n",
             {"bad.yaml:5:23:", "planner: iterations 0 must be a whole number in [1,"});
  expect_bad(b + "planner: {iterations: 10.5}\n", {"bad.yaml:5:23:", "iterations 10.5 must be a whole number"});
  expect_bad(b + "planner: {seed: -1}\n",
             {"bad.yaml:5:17:", "planner: seed -1 must be a whole number in [0, 4294967295]"});
  expect_bad(b + "planner: {time_budget: 0}\n", {"bad.yaml:5:24:", "planner: time_budget 0 s must be positive"});
  expect_bad(b + "planner: {tangent_route: yes}\n",
             {"bad.yaml:5:26:", "planner: tangent_route 'yes' must be true or false"});
  expect_bad(b + "planner: {tangent_route: [1]}\n",
             {"bad.yaml:5:26:", "planner: tangent_route a list must be true or false"});
  expect_bad(b + "planner: {iteration: 10}\n",
             {"bad.yaml:5:11:", "unknown key 'iteration' in planner; did you mean 'iterations'?"});
}

TEST(ScenarioMapBadInput, FootprintRadius) {
  expect_bad("robot: {footprint_radius: -0.1}\n" + kLimits + "path:\n  - line: {length: 1}\n",
             {"bad.yaml:1:27:", "robot: footprint_radius -0.1 m must be >= 0"});
  expect_bad("robot: {footprint_radius: .nan}\n" + kLimits + "path:\n  - line: {length: 1}\n",
             {"bad.yaml:1:27:", "robot: footprint_radius .nan must be a finite number"});
}

}  // namespace
}  // namespace huygens
