// The scenario parser: a good file's values and defaults, and one test per kind of bad input, each
// asserting kBadInput and a message with the file, the line (and column) and the offending key or value.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <string>

#include "huygens/scenario/scenario.hpp"

namespace huygens {
namespace {

constexpr double kEps = 1e-15;
// Line 1 of every bad-input document below; `path:` is line 2 and its first segment line 3.
const std::string kLimits = "limits: {v_max: 0.2, a_max: 0.2, omega_max: 0.7, alpha_max: 0.7}\n";

/// Parses `yaml` as "bad.yaml" and expects kBadInput with every one of `parts` in the message.
void expect_bad(const std::string& yaml, std::initializer_list<std::string> parts) {
  const ScenarioResult r = parse_scenario(yaml, "bad.yaml");
  ASSERT_EQ(r.status.code, StatusCode::kBadInput) << yaml;
  EXPECT_EQ(r.status.message.find('\n'), std::string::npos) << r.status.message;
  for (const std::string& part : parts) EXPECT_NE(r.status.message.find(part), std::string::npos) << r.status.message;
}

/// A scenario with the standard limits and the given `path:` entries (each one line, starting at line 3).
std::string with_path(const std::string& segments) { return kLimits + "path:\n" + segments; }

TEST(Scenario, ParsesValuesAndConvertsDegrees) {
  const std::string yaml =
      "robot: {wheel_radius: 0.06, track_width: 0.5}\n"
      "limits: {v_max: 0.2, a_max: 0.3, omega_max: 0.7, alpha_max: 0.8}\n"
      "start: {x: 1, y: -2, theta_deg: 90}\n"
      "transitions: stop\n"
      "path:\n"
      "  - line: {length: 2}\n"
      "  - arc: {radius: 1, angle_deg: -90}\n"
      "  - lane_change: {offset: -0.5, length: 2}\n"
      "  - turn: {angle: 1.5}\n";
  const ScenarioResult r = parse_scenario(yaml, "good.yaml");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const Scenario& s = r.scenario;
  EXPECT_EQ(s.source, "good.yaml");
  EXPECT_EQ(s.robot.wheel_radius_m, 0.06);
  EXPECT_EQ(s.robot.track_width_m, 0.5);
  EXPECT_EQ(s.limits.v_max_mps, 0.2);
  EXPECT_EQ(s.limits.a_max_mps2, 0.3);
  EXPECT_EQ(s.limits.omega_max_radps, 0.7);
  EXPECT_EQ(s.limits.alpha_max_radps2, 0.8);
  EXPECT_EQ(s.path.start.x_m, 1.0);
  EXPECT_EQ(s.path.start.y_m, -2.0);
  EXPECT_NEAR(s.path.start.theta_rad, M_PI / 2, kEps);
  EXPECT_EQ(s.path.transitions, TransitionMode::kStop);
  ASSERT_EQ(s.path.segments.size(), 4u);
  EXPECT_EQ(s.path.segments[0].type, SegmentType::kLine);
  EXPECT_EQ(s.path.segments[0].length_m, 2.0);
  EXPECT_EQ(s.path.segments[1].type, SegmentType::kArc);
  EXPECT_EQ(s.path.segments[1].radius_m, 1.0);
  EXPECT_NEAR(s.path.segments[1].angle_rad, -M_PI / 2, kEps);
  EXPECT_EQ(s.path.segments[2].type, SegmentType::kLaneChange);
  EXPECT_EQ(s.path.segments[2].offset_m, -0.5);
  EXPECT_EQ(s.path.segments[2].length_m, 2.0);
  EXPECT_EQ(s.path.segments[3].type, SegmentType::kTurn);
  EXPECT_EQ(s.path.segments[3].angle_rad, 1.5);
}

TEST(Scenario, AppliesDefaults) {
  const ScenarioResult r = parse_scenario(with_path("  - line: {length: 1}\n"), "min.yaml");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const DiffDriveGeometry defaults;
  EXPECT_EQ(r.scenario.robot.wheel_radius_m, defaults.wheel_radius_m);
  EXPECT_EQ(r.scenario.robot.track_width_m, defaults.track_width_m);
  EXPECT_EQ(r.scenario.path.start.x_m, 0.0);
  EXPECT_EQ(r.scenario.path.start.y_m, 0.0);
  EXPECT_EQ(r.scenario.path.start.theta_rad, 0.0);
  EXPECT_EQ(r.scenario.path.transitions, TransitionMode::kClothoid);
}

TEST(Scenario, ReadsTheBundledExamples) {
  for (const char* name : {"examples/default.yaml", "examples/reference_stop.yaml"}) {
    const ScenarioResult r = load_scenario_file(std::string(HUYGENS_SOURCE_DIR) + "/" + name);
    EXPECT_TRUE(r.status.ok()) << r.status.message;
  }
}

TEST(ScenarioBadInput, UnknownKeySuggestsNearest) {
  expect_bad(with_path("  - line: {lenght: 2}\n"),
             {"bad.yaml:3:12:", "unknown key 'lenght' in segment 1 (line); did you mean 'length'?"});
}

TEST(ScenarioBadInput, UnknownTopLevelKeyListsKnownKeys) {
  expect_bad(with_path("  - line: {length: 2}\n") + "controllers: {k: 1}\n",
             {"bad.yaml:4:1:", "unknown key 'controllers'",
              "known keys: robot, limits, start, transitions, path, goal, map, planner, reference, tracking"});
}

TEST(ScenarioBadInput, DuplicateKey) {
  expect_bad(with_path("  - line: {length: 2, length: 3}\n"), {"bad.yaml:3:23:", "duplicate key 'length'"});
}

TEST(ScenarioBadInput, MissingSegmentKey) {
  expect_bad(with_path("  - line: {length: 1}\n  - arc: {radius: 1}\n"),
             {"bad.yaml:4:", "segment 2 (arc): missing required key 'angle' (or 'angle_deg')"});
}

TEST(ScenarioBadInput, MissingLimitsBlock) {
  expect_bad("path:\n  - line: {length: 1}\n", {"bad.yaml:1:", "missing required key 'limits'"});
}

TEST(ScenarioBadInput, MissingLimit) {
  expect_bad("limits: {v_max: 0.2, a_max: 0.2, omega_max: 0.7}\npath:\n  - line: {length: 1}\n",
             {"bad.yaml:1:", "limits: missing required key 'alpha_max'"});
}

TEST(ScenarioBadInput, ZeroLength) {
  expect_bad(with_path("  - line: {length: 0}\n"), {"bad.yaml:3:20:", "segment 1 (line): length 0 m must be positive"});
}

TEST(ScenarioBadInput, NegativeRadius) {
  expect_bad(with_path("  - line: {length: 1}\n  - line: {length: 1}\n  - arc: {radius: -0.5, angle: 1}\n"),
             {"bad.yaml:5:", "segment 3 (arc): radius -0.5 m must be positive"});
}

TEST(ScenarioBadInput, NegativeLimit) {
  expect_bad("limits: {v_max: -0.2, a_max: 0.2, omega_max: 0.7, alpha_max: 0.7}\npath:\n  - line: {length: 1}\n",
             {"bad.yaml:1:17:", "limits: v_max -0.2 m/s must be positive"});
}

TEST(ScenarioBadInput, ZeroLimit) {
  expect_bad("limits: {v_max: 0.2, a_max: 0.2, omega_max: 0.7, alpha_max: 0}\npath:\n  - line: {length: 1}\n",
             {"bad.yaml:1:", "limits: alpha_max 0 rad/s^2 must be positive"});
}

TEST(ScenarioBadInput, NegativeWheelRadius) {
  expect_bad("robot: {wheel_radius: -0.05}\n" + with_path("  - line: {length: 1}\n"),
             {"bad.yaml:1:", "robot: wheel_radius -0.05 m must be positive"});
}

TEST(ScenarioBadInput, ZeroTrackWidth) {
  expect_bad("robot: {track_width: 0}\n" + with_path("  - line: {length: 1}\n"),
             {"bad.yaml:1:", "robot: track_width 0 m must be positive"});
}

TEST(ScenarioBadInput, NaNValue) {
  expect_bad(with_path("  - line: {length: .nan}\n"), {"bad.yaml:3:", "length .nan must be a finite number"});
}

TEST(ScenarioBadInput, InfiniteValue) {
  expect_bad("limits: {v_max: .inf, a_max: 0.2, omega_max: 0.7, alpha_max: 0.7}\npath:\n  - line: {length: 1}\n",
             {"bad.yaml:1:", "limits: v_max .inf must be a finite number"});
}

TEST(ScenarioBadInput, NonNumericValue) {
  expect_bad(with_path("  - line: {length: two}\n"), {"bad.yaml:3:", "segment 1 (line): length 'two' is not a number"});
}

TEST(ScenarioBadInput, ListWhereNumberExpected) {
  expect_bad(with_path("  - line: {length: [1, 2]}\n"), {"bad.yaml:3:", "length must be a number, got a list"});
}

TEST(ScenarioBadInput, BothAngleAndAngleDeg) {
  expect_bad(with_path("  - turn: {angle: 1, angle_deg: 90}\n"),
             {"bad.yaml:3:", "segment 1 (turn): give angle or angle_deg, not both"});
}

TEST(ScenarioBadInput, BothThetaAndThetaDeg) {
  expect_bad("start: {theta: 1, theta_deg: 90}\n" + with_path("  - line: {length: 1}\n"),
             {"bad.yaml:1:", "start: give theta or theta_deg, not both"});
}

TEST(ScenarioBadInput, EmptyPath) { expect_bad(kLimits + "path: []\n", {"bad.yaml:2:7:", "path is empty"}); }

TEST(ScenarioBadInput, MissingPath) { expect_bad(kLimits, {"bad.yaml:1:", "missing required key 'path'"}); }

TEST(ScenarioBadInput, UnknownSegmentType) {
  expect_bad(with_path("  - circle: {radius: 1}\n"),
             {"bad.yaml:3:5:", "segment 1: unknown segment type 'circle'", "line, arc, lane_change, turn"});
}

TEST(ScenarioBadInput, SegmentTypeTypoSuggestsNearest) {
  expect_bad(with_path("  - lane-change: {offset: 1, length: 3}\n"),
             {"bad.yaml:3:", "unknown segment type 'lane-change'; did you mean 'lane_change'?"});
}

TEST(ScenarioBadInput, SegmentWithTwoKeys) {
  expect_bad(with_path("  - line: {length: 1}\n    arc: {radius: 1, angle: 1}\n"),
             {"bad.yaml:3:", "segment 1: a segment is one entry", "got 2 keys"});
}

TEST(ScenarioBadInput, ZeroLaneChangeOffset) {
  expect_bad(with_path("  - lane_change: {offset: 0, length: 2}\n"),
             {"bad.yaml:3:", "segment 1 (lane_change): offset 0 m must be nonzero"});
}

TEST(ScenarioBadInput, LaneChangeOffsetNotBelowLength) {
  expect_bad(with_path("  - lane_change: {offset: -2.5, length: 2}\n"),
             {"bad.yaml:3:", "offset -2.5 m must be smaller in magnitude than 0.8541 x length 2 m"});
}

// The builder's bound |offset| < 0.8541 length (planner/lane_change.hpp), not |offset| < length: 1.8 of 2 m was
// accepted here and refused later without a file position.
TEST(ScenarioBadInput, LaneChangeOffsetBeyondTheBuildersRatio) {
  expect_bad(with_path("  - lane_change: {offset: 1.8, length: 2}\n"),
             {"bad.yaml:3:", "offset 1.8 m must be smaller in magnitude than 0.8541 x length 2 m"});
  EXPECT_TRUE(parse_scenario(with_path("  - lane_change: {offset: 1.7, length: 2}\n"), "ok.yaml").status.ok());
}

// The Python binding turns a dict into YAML text and names it "<dict>": the messages read as for a file.
TEST(ScenarioBadInput, TextBuiltInMemoryIsReportedAsItsSourceName) {
  const ScenarioResult r = parse_scenario(with_path("  - line: {lenght: 1}\n"), "<dict>");
  ASSERT_EQ(r.status.code, StatusCode::kBadInput);
  EXPECT_EQ(r.status.message, "<dict>:3:12: unknown key 'lenght' in segment 1 (line); did you mean 'length'?");
  const ScenarioResult broken = parse_scenario("limits: {v_max: [1}\n", "<dict>");
  EXPECT_EQ(broken.status.message.rfind("<dict>:1:", 0), 0u) << broken.status.message;
}

TEST(ScenarioBadInput, ZeroArcAngle) {
  expect_bad(with_path("  - arc: {radius: 1, angle_deg: 0}\n"),
             {"bad.yaml:3:", "segment 1 (arc): angle_deg 0 deg must be nonzero"});
}

TEST(ScenarioBadInput, ZeroTurnAngle) {
  expect_bad(with_path("  - turn: {angle: 0.0}\n"), {"bad.yaml:3:", "segment 1 (turn): angle 0.0 rad must be nonzero"});
}

TEST(ScenarioBadInput, UnknownTransitions) {
  expect_bad("transitions: smooth\n" + with_path("  - line: {length: 1}\n"),
             {"bad.yaml:1:14:", "transitions 'smooth' must be 'clothoid' or 'stop'"});
}

TEST(ScenarioBadInput, BrokenYaml) {
  expect_bad(kLimits + "path: [ {line: {length: 1}\n", {"bad.yaml:", "invalid YAML"});
}

TEST(ScenarioBadInput, NotAMap) { expect_bad("- line: 1\n", {"bad.yaml:1:1:", "a scenario is a map"}); }

TEST(ScenarioBadInput, EmptyDocument) { expect_bad("", {"bad.yaml", "a scenario is a map", "got nothing"}); }

TEST(ScenarioBadInput, FileNotFound) {
  const ScenarioResult r = load_scenario_file("no/such/scenario.yaml");
  ASSERT_EQ(r.status.code, StatusCode::kBadInput);
  EXPECT_EQ(r.status.message, "no/such/scenario.yaml: cannot open: No such file or directory");
}

}  // namespace
}  // namespace huygens
