// The scenario's `tracking.estimator` and `tracking.plant` (docs/scenario.md): values, and one test per kind of bad
// value; the worked example (examples/frc7028_plant.yaml) loads with its robot file.
#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "huygens/scenario/scenario.hpp"

namespace huygens {
namespace {

// Lines 1-4; the tracking block starts at line 5.
const std::string kHead =
    "robot: {dynamics: {model: voltage, kA_left: 0.3, kV_left: 2.5, kS_left: 0.7, kA_right: 0.3, kV_right: 2.5, "
    "kS_right: 0.7, voltage_limit: 12}}\n"
    "limits: {v_max: 0.2, a_max: 0.4, omega_max: 0.8, alpha_max: 1.0}\n"
    "path:\n"
    "  - line: {length: 1}\n";

void expect_bad(const std::string& tracking, std::initializer_list<std::string> parts,
                const std::string& head = kHead) {
  const ScenarioResult r = parse_scenario(head + tracking, "bad.yaml");
  ASSERT_EQ(r.status.code, StatusCode::kBadInput) << tracking;
  EXPECT_EQ(r.status.message.find('\n'), std::string::npos) << r.status.message;
  for (const std::string& part : parts) EXPECT_NE(r.status.message.find(part), std::string::npos) << r.status.message;
}

TEST(ScenarioPlant, KinematicAndOdometryByDefault) {
  const ScenarioResult r = parse_scenario(kHead, "good.yaml");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.scenario.tracking.simulation.plant.model, PlantModel::kKinematic);
  EXPECT_EQ(r.scenario.tracking.simulation.estimator, Estimator::kOdometry);
  EXPECT_EQ(r.scenario.tracking.plant_source, "");
}

TEST(ScenarioPlant, ParsesEveryKey) {
  const ScenarioResult r = parse_scenario(kHead +
                                              "tracking:\n  estimator: banded\n  plant:\n    model: dynamics\n"
                                              "    servo: {rate: 2000, kp: 3, ki: 40}\n"
                                              "    radius_error: {left: -0.01, right: 0.02}\n"
                                              "    track_width_error: 0.03\n    latency: 0.04\n    traction_mu: 0.8\n"
                                              "    input_noise: {std: 0.1, seed: 9}\n    saturated_fraction_max: 0.2\n",
                                          "good.yaml");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const SimulationOptions& s = r.scenario.tracking.simulation;
  EXPECT_EQ(s.estimator, Estimator::kBanded);
  EXPECT_EQ(s.plant.model, PlantModel::kDynamics);
  EXPECT_EQ(model_of(s.plant.dynamics), DynamicsModel::kVoltage);
  EXPECT_EQ(r.scenario.tracking.plant_source, "robot.dynamics");
  EXPECT_EQ(s.plant.servo.rate_hz, 2000.0);
  EXPECT_EQ(s.plant.servo.kp, 3.0);
  EXPECT_EQ(s.plant.servo.ki, 40.0);
  EXPECT_EQ(s.plant.imperfections.radius_error_left, -0.01);
  EXPECT_EQ(s.plant.imperfections.radius_error_right, 0.02);
  EXPECT_EQ(s.plant.imperfections.track_width_error, 0.03);
  EXPECT_EQ(s.plant.imperfections.latency_s, 0.04);
  EXPECT_EQ(s.plant.imperfections.traction_mu, 0.8);
  EXPECT_EQ(s.plant.imperfections.input_noise_std, 0.1);
  EXPECT_EQ(s.plant.imperfections.seed, 9u);
  EXPECT_EQ(s.saturated_fraction_max, 0.2);
}

TEST(ScenarioPlant, TheWorkedExampleLoadsItsRobotFile) {
  const ScenarioResult r = load_scenario_file(std::string(HUYGENS_SOURCE_DIR) + "/examples/frc7028_plant.yaml");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const auto* v = std::get_if<VoltageDynamics>(&r.scenario.tracking.simulation.plant.dynamics);
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->left.kS_V, 0.70888);
  EXPECT_EQ(v->voltage_limit_V, 12.0);
  EXPECT_NE(r.scenario.tracking.plant_source.find("frc7028_robot.yaml"), std::string::npos);
}

TEST(ScenarioPlantBadInput, UnknownEstimator) {
  expect_bad("tracking: {estimator: kalman}\n", {"bad.yaml:5:", "estimator", "odometry or banded"});
}
TEST(ScenarioPlantBadInput, UnknownModel) {
  expect_bad("tracking:\n  plant: {model: dynamic}\n", {"bad.yaml:6:", "kinematic or dynamics"});
}
TEST(ScenarioPlantBadInput, KinematicTakesNoImperfection) {
  expect_bad("tracking:\n  plant: {model: kinematic, latency: 0.1}\n", {"bad.yaml:", "latency"});
}
TEST(ScenarioPlantBadInput, DynamicsWithoutAModel) {
  expect_bad("tracking:\n  plant: {model: dynamics}\n", {"bad.yaml:5:", "needs robot.dynamics"},
             "limits: {v_max: 0.2, a_max: 0.4, omega_max: 0.8, alpha_max: 1.0}\npath:\n  - line: {length: 1}\n");
}
TEST(ScenarioPlantBadInput, MissingRobotFile) {
  expect_bad("tracking:\n  plant: {model: dynamics, robot_file: nowhere.yaml}\n", {"bad.yaml:6:", "nowhere.yaml"});
}
TEST(ScenarioPlantBadInput, NegativeLatency) {
  expect_bad("tracking:\n  plant: {model: dynamics, latency: -0.02}\n", {"bad.yaml:6:", "latency", "-0.02"});
}
TEST(ScenarioPlantBadInput, RadiusErrorOfMinusOne) {
  expect_bad("tracking:\n  plant: {model: dynamics, radius_error: {left: -1}}\n", {"bad.yaml:6:", "left", "> -1"});
}
TEST(ScenarioPlantBadInput, ZeroServoRate) {
  expect_bad("tracking:\n  plant: {model: dynamics, servo: {rate: 0}}\n", {"bad.yaml:6:", "rate", "0"});
}
TEST(ScenarioPlantBadInput, ZeroTraction) {
  expect_bad("tracking:\n  plant: {model: dynamics, traction_mu: 0}\n", {"bad.yaml:6:", "traction_mu"});
}
TEST(ScenarioPlantBadInput, FractionalNoiseSeed) {
  expect_bad("tracking:\n  plant: {model: dynamics, input_noise: {std: 0.1, seed: 1.5}}\n", {"bad.yaml:6:", "seed"});
}

}  // namespace
}  // namespace huygens
