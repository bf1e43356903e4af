// The scenario's `tracking:` block: values and defaults, and one test per kind of bad value.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <string>

#include "huygens/scenario/scenario.hpp"

namespace huygens {
namespace {

// Lines 1-3; the tracking block starts at line 4.
const std::string kHead =
    "limits: {v_max: 0.2, a_max: 0.4, omega_max: 0.8, alpha_max: 1.0}\n"
    "path:\n"
    "  - line: {length: 1}\n";

void expect_bad(const std::string& tracking, std::initializer_list<std::string> parts) {
  const ScenarioResult r = parse_scenario(kHead + tracking, "bad.yaml");
  ASSERT_EQ(r.status.code, StatusCode::kBadInput) << tracking;
  EXPECT_EQ(r.status.message.find('\n'), std::string::npos) << r.status.message;
  for (const std::string& part : parts) EXPECT_NE(r.status.message.find(part), std::string::npos) << r.status.message;
}

TEST(ScenarioTracking, DefaultsWhenAbsent) {
  const ScenarioResult r = parse_scenario(kHead, "good.yaml");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const TrackingSettings& t = r.scenario.tracking;
  EXPECT_EQ(t.controller, "linear");
  EXPECT_EQ(t.simulation.sample_time_s, 0.02);
  EXPECT_EQ(t.reference_limits.v_max_mps, 0.1);  // half of limits
  EXPECT_EQ(t.reference_limits.alpha_max_radps2, 0.5);
  EXPECT_EQ(t.simulation.encoder.counts_per_rev, 4096);
  EXPECT_EQ(t.simulation.start_offset.y_m, 0.0);
}

TEST(ScenarioTracking, ParsesEveryKey) {
  const std::string yaml = "robot: {encoder: {counts_per_rev: 1024, noise_std: 0.001, seed: 7}}\n" + kHead +
                           "tracking:\n"
                           "  controller: pure_pursuit\n"
                           "  sample_time: 0.01\n"
                           "  settle_time: 3\n"
                           "  reference_limits: {v_max: 0.15}\n"
                           "  start_offset: {x: -0.1, y: 0.05, theta_deg: 10}\n"
                           "  gains:\n"
                           "    linear: {k_x: 2, k_y: 3, k_phi: 4}\n"
                           "    pure_pursuit: {lookahead_time: 2, lookahead_max: 0.8}\n"
                           "    bang_bang: {cx_fraction: 0.15}\n";
  const ScenarioResult r = parse_scenario(yaml, "good.yaml");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const TrackingSettings& t = r.scenario.tracking;
  EXPECT_EQ(t.controller, "pure_pursuit");
  EXPECT_EQ(t.simulation.sample_time_s, 0.01);
  EXPECT_EQ(t.simulation.settle_time_s, 3.0);
  EXPECT_EQ(t.reference_limits.v_max_mps, 0.15);
  EXPECT_EQ(t.reference_limits.a_max_mps2, 0.2);  // the others stay at half of limits
  EXPECT_EQ(t.simulation.encoder.counts_per_rev, 1024);
  EXPECT_EQ(t.simulation.encoder.noise_std_rad, 0.001);
  EXPECT_EQ(t.simulation.encoder.seed, 7u);
  EXPECT_EQ(t.simulation.start_offset.x_m, -0.1);
  EXPECT_NEAR(t.simulation.start_offset.theta_rad, 10 * M_PI / 180, 1e-15);
  EXPECT_EQ(t.gains.linear.k_y_per_ms, 3.0);
  EXPECT_EQ(t.gains.pure_pursuit.lookahead_time_s, 2.0);
  EXPECT_EQ(t.gains.pure_pursuit.lookahead_max_m, 0.8);
  EXPECT_EQ(t.gains.pure_pursuit.lookahead_min_m, PurePursuitGains{}.lookahead_min_m);
  EXPECT_EQ(t.gains.bang_bang.cx_fraction, 0.15);
  EXPECT_EQ(t.gains.bang_bang.settle_samples, BangBangGains{}.settle_samples);
}

TEST(ScenarioTracking, AcceptsEveryController) {
  for (const std::string& name : kTrackingControllers) {
    const ScenarioResult r = parse_scenario(kHead + "tracking: {controller: " + name + "}\n", "good.yaml");
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_EQ(r.scenario.tracking.controller, name);
  }
}

TEST(ScenarioTrackingBadInput, NegativeSampleTime) {
  expect_bad("tracking: {sample_time: -0.02}\n", {"bad.yaml:4:", "sample_time", "-0.02"});
}
// The encoder moved to robot.encoder (issue 17): the old key names the new one.
TEST(ScenarioTrackingBadInput, TrackingEncoderNamesRobotEncoder) {
  expect_bad("tracking:\n  encoder: {counts_per_rev: 1024}\n", {"bad.yaml:5:", "tracking.encoder", "robot.encoder"});
}
// One rule (EncoderSpec::IsValid) for every command: 0 is exact angles, for the kinematic controllers too.
TEST(ScenarioTracking, ZeroEncoderResolutionIsExactAngles) {
  const ScenarioResult r = parse_scenario("robot: {encoder: {counts_per_rev: 0}}\n" + kHead, "good.yaml");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.scenario.tracking.simulation.encoder.counts_per_rev, 0.0);
  EXPECT_TRUE(r.scenario.tracking.simulation.encoder.exact());
}
TEST(ScenarioTrackingBadInput, FractionalEncoderResolution) {
  for (const char* bad : {"counts_per_rev: 10.5", "counts_per_rev: -1", "noise_std: -0.1", "seed: 1.5"}) {
    const ScenarioResult r = parse_scenario(kHead + "robot:\n  encoder: {" + std::string(bad) + "}\n", "bad.yaml");
    ASSERT_EQ(r.status.code, StatusCode::kBadInput) << bad;
    EXPECT_NE(r.status.message.find("bad.yaml:5:"), std::string::npos) << r.status.message;
    EXPECT_NE(r.status.message.find("robot.encoder"), std::string::npos) << r.status.message;
    EXPECT_NE(r.status.message.find(std::string(bad).substr(0, std::string(bad).find(':'))), std::string::npos)
        << r.status.message;
  }
}
TEST(ScenarioTrackingBadInput, UnknownController) {
  expect_bad("tracking: {controller: pure_persuit}\n", {"bad.yaml:4:", "pure_persuit", "did you mean 'pure_pursuit'"});
}
TEST(ScenarioTrackingBadInput, OffsetWithNaN) {
  expect_bad("tracking:\n  start_offset: {x: .nan}\n", {"bad.yaml:5:", "x"});
}
TEST(ScenarioTrackingBadInput, OffsetWithBothAngles) {
  expect_bad("tracking:\n  start_offset: {theta: 0.1, theta_deg: 5}\n", {"bad.yaml:5:", "theta"});
}
TEST(ScenarioTrackingBadInput, UnknownGainKey) {
  expect_bad("tracking:\n  gains:\n    linear: {k_z: 1}\n", {"bad.yaml:6:", "k_z"});
}
TEST(ScenarioTrackingBadInput, NegativeGain) {
  expect_bad("tracking:\n  gains:\n    linear: {k_x: -1}\n", {"bad.yaml:6:", "k_x", "-1"});
}
TEST(ScenarioTrackingBadInput, ZeroParkReach) {
  expect_bad("tracking:\n  gains:\n    bang_bang: {park_reach: 0}\n", {"bad.yaml:6:", "park_reach", "0"});
}
TEST(ScenarioTrackingBadInput, InconsistentLookahead) {
  expect_bad("tracking:\n  gains:\n    pure_pursuit: {lookahead_min: 1, lookahead_max: 0.5}\n",
             {"bad.yaml:6:", "lookahead_max"});
}
TEST(ScenarioTrackingBadInput, NegativeReferenceLimit) {
  expect_bad("tracking:\n  reference_limits: {v_max: -1}\n", {"bad.yaml:5:", "v_max", "-1"});
}

}  // namespace
}  // namespace huygens
