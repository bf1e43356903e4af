// `robot.dynamics` with `model: voltage` (issue 10, docs/scenario.md): V = kS sgn(v) + kV v + kA a per side, read
// with the block's wheel radius, written back at full precision, and every bad value rejected naming file, line,
// column, key and value.
#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "huygens/scenario/scenario.hpp"

namespace huygens {
namespace {

std::string voltage(const std::string& ka_left = "0.3", const std::string& extra = "") {
  return "robot:\n  wheel_radius: 0.0762\n  track_width: 0.66\n  dynamics:\n    model: voltage\n"
         "    kA_left: " +
         ka_left +
         "\n    kV_left: 2.48\n    kS_left: 0.71\n"
         "    kA_right: 0.31\n    kV_right: 2.5\n    kS_right: 0.7\n" +
         extra;
}

void expect_bad(const std::string& yaml, std::initializer_list<std::string> parts) {
  const RobotFileResult r = parse_robot_file(yaml, "bad.yaml");
  ASSERT_EQ(r.status.code, StatusCode::kBadInput) << yaml;
  EXPECT_EQ(r.status.message.find('\n'), std::string::npos) << r.status.message;
  for (const std::string& part : parts) EXPECT_NE(r.status.message.find(part), std::string::npos) << r.status.message;
}

TEST(RobotFileVoltage, ReadsTheVoltageModelWithTheBlocksWheelRadius) {
  const RobotFileResult r = parse_robot_file(voltage("0.3", "    voltage_limit: 12\n"), "good.yaml");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_TRUE(r.robot.dynamics.has_value());
  EXPECT_EQ(model_of(*r.robot.dynamics), DynamicsModel::kVoltage);
  const VoltageDynamics& d = std::get<VoltageDynamics>(*r.robot.dynamics);
  EXPECT_DOUBLE_EQ(d.left.kA_Vs2pm, 0.3);
  EXPECT_DOUBLE_EQ(d.right.kS_V, 0.7);
  EXPECT_DOUBLE_EQ(d.wheel_radius_m, 0.0762);
  EXPECT_DOUBLE_EQ(d.voltage_limit_V, 12.0);  // the input limit, in V for this model
  EXPECT_DOUBLE_EQ(input_limit(*r.robot.dynamics), 12.0);
  // Per wheel angle it is eq. (6) with H = kA r, b = kV r, c = kS (voltage_dynamics.hpp).
  const WheelParams w = d.as_wheel_params(d.left);
  EXPECT_DOUBLE_EQ(w.inertia_kgm2, 0.3 * 0.0762);
  EXPECT_DOUBLE_EQ(w.viscous_Nms, 2.48 * 0.0762);
  EXPECT_DOUBLE_EQ(w.coulomb_Nm, 0.71);
  const RobotFileResult again = parse_robot_file(robot_yaml(r.robot), "again.yaml");
  ASSERT_TRUE(again.status.ok()) << again.status.message;
  EXPECT_EQ(std::get<VoltageDynamics>(*again.robot.dynamics).right.kV_Vspm, 2.5);
  EXPECT_EQ(std::get<VoltageDynamics>(*again.robot.dynamics).voltage_limit_V, 12.0);
}

TEST(RobotFileVoltage, RejectsBadValuesAndKeys) {
  expect_bad(voltage("0"), {"bad.yaml:6:", "kA_left 0 V s^2/m must be positive"});
  expect_bad(voltage("-0.3"), {"kA_left -0.3 V s^2/m must be positive"});
  std::string y = voltage();
  expect_bad(y.replace(y.find("kS_right: 0.7"), 13, "kS_right: -1"), {"kS_right -1 V must be >= 0"});
  expect_bad(voltage("0.3", "    torque_limit: 12\n"), {"unknown key 'torque_limit'"});
  expect_bad(voltage("0.3", "    voltage_limit: -1\n"), {"voltage_limit"});
  expect_bad("robot:\n  dynamics: {model: voltage, kA_left: 0.3}\n", {"missing required key"});
}

}  // namespace
}  // namespace huygens
