// The `robot:` block with `robot.dynamics` (docs/scenario.md), read by scenarios and robot files through the same
// parser: good files of both models, the writer's full-precision round trip, and one test per kind of bad value,
// each expecting kBadInput with the file, line and column, the key and the value.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "huygens/model/csv.hpp"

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
  EXPECT_EQ(model_of(*r.robot.dynamics), DynamicsModel::kWheels);
  const WheelDynamics& d = std::get<WheelDynamics>(*r.robot.dynamics);
  EXPECT_EQ(d.left.inertia_kgm2, 0.5);
  EXPECT_EQ(d.right.inertia_kgm2, 0.52);
  EXPECT_EQ(d.left.viscous_Nms, 0.05);
  EXPECT_EQ(d.right.coulomb_Nm, 0.12);
  EXPECT_TRUE(std::isinf(d.torque_limit_Nm));
  EXPECT_EQ(r.robot.wheel_radius_m, 0.05);
}

TEST(RobotFile, ReadsUnicycleDynamicsWithTheBlocksGeometry) {
  const RobotFileResult r = parse_robot_file(unicycle("-0.01455", "    torque_limit: 2\n"), "good.yaml");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const UnicycleDynamics& u = std::get<UnicycleDynamics>(*r.robot.dynamics);
  EXPECT_EQ(u.m12_kgm2, -0.01455);
  EXPECT_EQ(u.friction.b2_Nms, 0.3);
  EXPECT_EQ(u.wheel_radius_m, 0.15);
  EXPECT_EQ(u.half_track_m, 0.75);  // b is half the track width
  EXPECT_EQ(u.torque_limit_Nm, 2.0);
}

TEST(RobotFile, WriterRoundTripsAtFullPrecision) {
  RobotSpec robot;
  robot.wheel_radius_m = 0.1 / 3.0;
  UnicycleDynamics d = table1_unicycle();
  d.wheel_radius_m = robot.wheel_radius_m;
  d.half_track_m = 0.5 * robot.track_width_m;
  d.m12_kgm2 = -1.0 / 7.0 * 0.1;
  robot.dynamics = d;
  robot.encoder = EncoderSpec{1024.0, 0.1 / 3.0 * 1e-3, 9};
  const std::string text = robot_yaml(robot, {"a comment line"});
  const RobotFileResult r = parse_robot_file(text, "written.yaml");
  ASSERT_TRUE(r.status.ok()) << r.status.message << "\n" << text;
  EXPECT_EQ(text.rfind("# a comment line\n", 0), 0u);
  EXPECT_EQ(r.robot.wheel_radius_m, robot.wheel_radius_m);
  const UnicycleDynamics& u = std::get<UnicycleDynamics>(*r.robot.dynamics);
  EXPECT_EQ(u.m11_kgm2, d.m11_kgm2);
  EXPECT_EQ(u.m12_kgm2, d.m12_kgm2);
  EXPECT_EQ(u.coriolis_kgm2, d.coriolis_kgm2);
  EXPECT_EQ(u.friction.a1_N, d.friction.a1_N);
  EXPECT_EQ(u.half_track_m, d.half_track_m);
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
  EXPECT_EQ(std::get<WheelDynamics>(*r.scenario.robot.dynamics).right.inertia_kgm2, 0.52);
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

/// A robot file of `model` whose parameters are `values` (table order), with `limit` as its input limit.
template <typename Model>
std::string robot_file(const Model&, const std::vector<std::string>& values, const std::string& limit = "") {
  const ParamTable<Model>& t = param_table<Model>();
  std::string yaml =
      std::string("robot:\n  wheel_radius: 0.05\n  track_width: 0.4\n  dynamics:\n    model: ") + t.name + "\n";
  for (std::size_t i = 0; i < t.params.size(); ++i)
    yaml += std::string("    ") + t.params[i].key + ": " + values[i] + "\n";
  if (!limit.empty()) yaml += std::string("    ") + t.input_limit.key + ": " + limit + "\n";
  return yaml;
}

/// Valid, distinct values in table order: 0.1 (i + 1), the definite pair's off-diagonal -0.01.
template <typename Model>
std::vector<std::string> distinct_values() {
  const ParamTable<Model>& t = param_table<Model>();
  std::vector<std::string> v;
  for (std::size_t i = 0; i < t.params.size(); ++i) v.push_back(format_csv_number(0.1 * static_cast<double>(i + 1)));
  if (t.definite) v[t.definite->off_diagonal] = "-0.01";
  return v;
}

TEST(RobotFile, EveryKeyOfEveryModelReadsBackIntoItsField) {
  for_each_dynamics_model([](const auto& model) {
    using Model = std::decay_t<decltype(model)>;
    const ParamTable<Model>& t = param_table<Model>();
    const std::vector<std::string> values = distinct_values<Model>();
    const RobotFileResult r = parse_robot_file(robot_file(model, values, "7.5"), "good.yaml");
    ASSERT_TRUE(r.status.ok()) << t.name << ": " << r.status.message;
    const Model* m = std::get_if<Model>(&*r.robot.dynamics);
    ASSERT_NE(m, nullptr) << t.name;
    for (std::size_t i = 0; i < t.params.size(); ++i)
      EXPECT_EQ(t.params[i].get(*m), std::stod(values[i])) << t.name << " " << t.params[i].key;
    EXPECT_EQ(m->*(t.input_limit.member), 7.5) << t.name;
  });
}

TEST(RobotFile, WriterRoundTripsEveryModelBitForBit) {
  for_each_dynamics_model([](auto model) {
    using Model = std::decay_t<decltype(model)>;
    const ParamTable<Model>& t = param_table<Model>();
    RobotSpec robot;
    robot.wheel_radius_m = 0.1 / 3.0;
    robot.track_width_m = 2.0 / 7.0;
    model.use_geometry(robot);
    for (std::size_t i = 0; i < t.params.size(); ++i) t.params[i].set(&model, 1.0 / (3.0 + static_cast<double>(i)));
    if (t.definite) t.params[t.definite->off_diagonal].set(&model, -0.01 / 3.0);
    model.*(t.input_limit.member) = 1.0 / 9.0;
    robot.dynamics = model;
    const std::string text = robot_yaml(robot);
    const RobotFileResult r = parse_robot_file(text, "written.yaml");
    ASSERT_TRUE(r.status.ok()) << r.status.message << "\n" << text;
    const Model& back = std::get<Model>(*r.robot.dynamics);
    for (const ParamField<Model>& p : t.params) {
      EXPECT_EQ(p.get(back), p.get(model)) << t.name << " " << p.key;
      EXPECT_NE(text.find(std::string(p.key) + ": " + format_csv_number(p.get(model)) + "  # " + p.unit + "\n"),
                std::string::npos)
          << text;
    }
    EXPECT_EQ(back.*(t.input_limit.member), model.*(t.input_limit.member)) << t.name;
    EXPECT_EQ(robot_yaml(r.robot), text);  // and the written file reads back into the same text
  });
}

TEST(RobotFile, EveryBoundViolationNamesTheKeyAndTheValue) {
  int checked = 0;
  for_each_dynamics_model([&](const auto& model) {
    using Model = std::decay_t<decltype(model)>;
    const ParamTable<Model>& t = param_table<Model>();
    for (std::size_t i = 0; i < t.params.size(); ++i) {
      const ParamField<Model>& p = t.params[i];
      std::vector<std::string> values = distinct_values<Model>();
      const bool positive = p.bound == ParamBound::kPositive;
      if (p.bound == ParamBound::kFinite) {
        values[i] = ".inf";
        expect_bad(robot_file(model, values),
                   {"robot.dynamics: " + std::string(p.key) + " .inf must be a finite number"});
      } else {
        values[i] = positive ? "0" : "-0.25";
        expect_bad(robot_file(model, values), {"bad.yaml:" + std::to_string(6 + i) + ":",
                                               "robot.dynamics: " + std::string(p.key) + " " + values[i] + " " +
                                                   p.unit + " " + (positive ? "must be positive" : "must be >= 0")});
      }
      ++checked;
    }
    expect_bad(robot_file(model, distinct_values<Model>(), "-1"), {"robot.dynamics: " + std::string(t.input_limit.key) +
                                                                   " -1 " + t.input_limit.unit + " must be positive"});
  });
  EXPECT_EQ(checked, 6 + 9 + 6);
}

}  // namespace
}  // namespace huygens
