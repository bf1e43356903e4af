// The `robot:` block with `robot.dynamics` (docs/scenario.md), read by scenarios and robot files through the same
// parser: good files of both models, the writer's full-precision round trip, and one test per kind of bad value,
// each expecting kBadInput with the file, line and column, the key and the value.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <string>

#include "huygens/scenario/scenario.hpp"

namespace huygens {
namespace {

const std::string kWheels =
    "robot:\n"
    "  wheel_radius: 0.05\n"
    "  track_width: 0.4\n"
    "  dynamics: {model: wheels, H_left: 0.5, H_right: 0.52, viscous_left: 0.05, viscous_right: 0.06,\n"
    "             coulomb_left: 0.1, coulomb_right: 0.12}\n";

/// A unicycle robot file with `overrides` replacing the default line of each key ("m12: -0.4").
std::string unicycle(const std::string& m12 = "-0.01455", const std::string& extra = "") {
  return "robot:\n  wheel_radius: 0.15\n  track_width: 1.5\n  dynamics:\n    model: unicycle\n    m11: 0.37955\n"
         "    m12: " +
         m12 +
         "\n    c: 0.135\n    d11: 0.2\n    d22: 0.22\n    a1: 0.05\n    b1: 0.01\n"
         "    a2: 0.25\n    b2: 0.3\n" +
         extra;
}

/// Parses `yaml` as "bad.yaml" and expects kBadInput, one line, with every one of `parts` in the message.
void expect_bad(const std::string& yaml, std::initializer_list<std::string> parts) {
  const RobotFileResult r = parse_robot_file(yaml, "bad.yaml");
  ASSERT_EQ(r.status.code, StatusCode::kBadInput) << yaml;
  EXPECT_EQ(r.status.message.find('\n'), std::string::npos) << r.status.message;
  for (const std::string& part : parts) EXPECT_NE(r.status.message.find(part), std::string::npos) << r.status.message;
}

TEST(RobotFile, ReadsWheelDynamics) {
  const RobotFileResult r = parse_robot_file(kWheels, "good.yaml");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_TRUE(r.robot.dynamics.has_value());
  const RobotDynamics& d = *r.robot.dynamics;
  EXPECT_EQ(d.model, DynamicsModel::kWheels);
  EXPECT_EQ(d.wheels.left.inertia_kgm2, 0.5);
  EXPECT_EQ(d.wheels.right.inertia_kgm2, 0.52);
  EXPECT_EQ(d.wheels.left.viscous_Nms, 0.05);
  EXPECT_EQ(d.wheels.right.coulomb_Nm, 0.12);
  EXPECT_TRUE(std::isinf(d.torque_limit_Nm()));
  EXPECT_EQ(r.robot.wheel_radius_m, 0.05);
}

TEST(RobotFile, ReadsUnicycleDynamicsWithTheBlocksGeometry) {
  const RobotFileResult r = parse_robot_file(unicycle("-0.01455", "    torque_limit: 2\n"), "good.yaml");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const UnicycleDynamics& u = r.robot.dynamics->unicycle;
  EXPECT_EQ(u.m12_kgm2, -0.01455);
  EXPECT_EQ(u.friction.b2_Nms, 0.3);
  EXPECT_EQ(u.wheel_radius_m, 0.15);
  EXPECT_EQ(u.half_track_m, 0.75);  // b is half the track width
  EXPECT_EQ(r.robot.dynamics->torque_limit_Nm(), 2.0);
}

TEST(RobotFile, WriterRoundTripsAtFullPrecision) {
  RobotSpec robot;
  robot.wheel_radius_m = 0.1 / 3.0;
  RobotDynamics d;
  d.model = DynamicsModel::kUnicycle;
  d.unicycle = table1_unicycle();
  d.unicycle.wheel_radius_m = robot.wheel_radius_m;
  d.unicycle.half_track_m = 0.5 * robot.track_width_m;
  d.unicycle.m12_kgm2 = -1.0 / 7.0 * 0.1;
  robot.dynamics = d;
  robot.encoder = EncoderSpec{1024.0, 0.1 / 3.0 * 1e-3, 9};
  const std::string text = robot_yaml(robot, {"a comment line"});
  const RobotFileResult r = parse_robot_file(text, "written.yaml");
  ASSERT_TRUE(r.status.ok()) << r.status.message << "\n" << text;
  EXPECT_EQ(text.rfind("# a comment line\n", 0), 0u);
  EXPECT_EQ(r.robot.wheel_radius_m, robot.wheel_radius_m);
  const UnicycleDynamics& u = r.robot.dynamics->unicycle;
  EXPECT_EQ(u.m11_kgm2, d.unicycle.m11_kgm2);
  EXPECT_EQ(u.m12_kgm2, d.unicycle.m12_kgm2);
  EXPECT_EQ(u.coriolis_kgm2, d.unicycle.coriolis_kgm2);
  EXPECT_EQ(u.friction.a1_N, d.unicycle.friction.a1_N);
  EXPECT_EQ(u.half_track_m, d.unicycle.half_track_m);
  ASSERT_TRUE(r.robot.encoder.has_value()) << text;
  EXPECT_EQ(r.robot.encoder->counts_per_rev, 1024.0);
  EXPECT_EQ(r.robot.encoder->noise_std_rad, robot.encoder->noise_std_rad);
  EXPECT_EQ(r.robot.encoder->seed, 9u);
}

TEST(RobotFile, ScenariosAcceptTheSameBlock) {
  const ScenarioResult r = parse_scenario(kWheels +
                                              "limits: {v_max: 0.2, a_max: 0.2, omega_max: 0.7, alpha_max: 0.7}\n"
                                              "path:\n  - line: {length: 1}\n",
                                          "scenario.yaml");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_TRUE(r.scenario.robot.dynamics.has_value());
  EXPECT_EQ(r.scenario.robot.dynamics->wheels.right.inertia_kgm2, 0.52);
  const ScenarioResult bad = parse_scenario(
      "robot: {dynamics: {model: wheel}}\nlimits: {v_max: 1, a_max: 1, omega_max: 1, alpha_max: 1}\n"
      "path:\n  - line: {length: 1}\n",
      "bad.yaml");
  EXPECT_NE(bad.status.message.find("bad.yaml:1:27: robot.dynamics: unknown model 'wheel'; did you mean 'wheels'?"),
            std::string::npos)
      << bad.status.message;
}

TEST(RobotFile, RejectsAnUnknownModel) {
  expect_bad("robot:\n  dynamics: {model: bicycle, H_left: 1}\n", {"bad.yaml:2:21:", "unknown model 'bicycle'"});
}

TEST(RobotFile, RejectsNegativeFriction) {
  std::string yaml = kWheels;
  yaml.replace(yaml.find("viscous_right: 0.06"), 19, "viscous_right: -0.06");
  expect_bad(yaml, {"bad.yaml:4:", "robot.dynamics: viscous_right -0.06 N m s must be >= 0"});
  expect_bad(unicycle("-0.01455", "").replace(unicycle().find("a2: 0.25"), 8, "a2: -1"), {"a2 -1 N m must be >= 0"});
}

TEST(RobotFile, RejectsAMassMatrixThatIsNotPositiveDefinite) {
  expect_bad(unicycle("0.5"), {"bad.yaml:7:10:", "m12 0.5 kg m^2 must satisfy |m12| < m11 = 0.37955"});
  expect_bad(unicycle("-0.37955"), {"m12 -0.37955 kg m^2 must satisfy |m12| < m11"});
}

TEST(RobotFile, RejectsANonPositiveInertia) {
  std::string yaml = kWheels;
  yaml.replace(yaml.find("H_left: 0.5"), 11, "H_left: 0");
  expect_bad(yaml, {"bad.yaml:4:", "H_left 0 kg m^2 must be positive"});
  yaml.replace(yaml.find("H_left: 0"), 9, "H_left: -0.5");
  expect_bad(yaml, {"H_left -0.5 kg m^2 must be positive"});
}

TEST(RobotFile, RejectsMissingUnknownAndMisplacedKeys) {
  expect_bad("robot:\n  dynamics: {model: wheels, H_left: 0.5}\n", {"missing required key"});
  expect_bad(
      "robot:\n  dynamics: {model: unicycle, m11: 1, m12: 0, c: 0, d11: 0, d22: 0, a1: 0, b1: 0, a2: 0, "
      "b2: 0, H_left: 1}\n",
      {"unknown key 'H_left'"});
  expect_bad(
      "robot:\n  dynamics: {model: wheels, H_left: 0.5, H_right: 0.5, viscous_left: 0, viscous_right: 0, "
      "coulomb_left: 0, coulomb_right: 0, torque_limit: 0}\n",
      {"torque_limit 0 N m must be positive"});
  expect_bad("robot: {wheel_radius: 0.1}\nlimits: {}\n", {"bad.yaml:2:1:", "unknown key 'limits' in the robot file"});
  expect_bad("robot:\n  dynamics: 3\n", {"robot.dynamics must be a map"});
}

}  // namespace
}  // namespace huygens
