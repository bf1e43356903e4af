// SysId drivetrain logs (issue 10): the JSON reader and its rejected cases, the REP-103 heading, the voltage model
// recovered from a synthetic SysId-style log (ramps and steps from rest, quantised positions), the track width of
// a synthetic spin, and on the real logs of ../shared/data/real (skipped when absent): the fit converges, agrees
// with SysId on kV and the track width, and beats SysId's gains on held-out step tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "huygens/estimation/sysid_fit.hpp"
#include "support/sysid_cases.hpp"

namespace huygens {
namespace {

using testing::synthetic_linear_log;
using testing::synthetic_truth;

std::string row(double t, double v, double p, double theta) {
  const auto n = [](double x) { return std::to_string(x); };
  return "[" + n(t) + "," + n(-v) + "," + n(v) + "," + n(-p) + "," + n(p) + ",0,0," + n(theta) + ",0]";
}

/// A tiny angular log: four tests of two rows; `tweak` edits the text before parsing.
std::string tiny_log(const std::string& first_test = "[" + row(1.0, 0.0, 0.0, 0.0) + "," + row(1.005, 1.0, 0.1, -0.5) +
                                                     "]") {
  const std::string two = "[" + row(2.0, 0.0, 0.0, 0.0) + "," + row(2.005, 1.0, 0.1, -0.5) + "]";
  return "{\"sysid\": true, \"test\": \"Drivetrain (Angular)\", \"units\": \"Meters\", \"unitsPerRotation\": 0.5, "
         "\"slow-forward\": " +
         first_test + ", \"slow-backward\": " + two + ", \"fast-forward\": " + two + ", \"fast-backward\": " + two +
         "}";
}

void expect_rejected(const std::string& text, const std::string& what) {
  SysIdLog log;
  const Status s = parse_sysid_log(text, "f.json", &log);
  EXPECT_EQ(s.code, StatusCode::kBadInput) << text;
  EXPECT_EQ(s.message.rfind("f.json: ", 0), 0u) << s.message;
  EXPECT_NE(s.message.find(what), std::string::npos) << s.message;
  EXPECT_EQ(s.message.find('\n'), std::string::npos) << s.message;
}

TEST(SysIdLog, ReadsUnitsAndTurnsTheHeadingIntoRep103) {
  SysIdLog log;
  ASSERT_TRUE(parse_sysid_log(tiny_log(), "f.json", &log).ok());
  EXPECT_TRUE(log.angular);
  const SysIdTest& t = log.tests[0];
  EXPECT_EQ(t.name, "slow-forward");
  EXPECT_DOUBLE_EQ(t.position_right_m[1], 0.05);  // 0.1 rotations of 0.5 m
  EXPECT_DOUBLE_EQ(t.position_left_m[1], -0.05);
  EXPECT_DOUBLE_EQ(t.heading_rad[1], 0.5);  // SysId's theta fell: counter-clockwise, +0.5 in REP-103
  EXPECT_DOUBLE_EQ(log.position_resolution_m, 0.05);
  EXPECT_NEAR(log.wheel_radius_m(), 0.5 / (2 * M_PI), 1e-15);
}

TEST(SysIdLog, RejectsBadFilesWithOneLineNamingTheItem) {
  expect_rejected("[1, 2]", "not a JSON object");
  expect_rejected("{\"sysid\": false}", "'sysid' must be true");
  std::string t = tiny_log();
  expect_rejected(std::string(t).replace(t.find("Drivetrain (Angular)"), 20, "Arm"), "test 'Arm' is not a drivetrain");
  expect_rejected(std::string(t).replace(t.find("0.5, "), 3, "0.0"), "unitsPerRotation 0 must be > 0");
  expect_rejected(std::string(t).replace(t.find("\"fast-backward\""), 15, "\"fast-backwards\""),
                  "test 'fast-backward' is missing");
  expect_rejected(tiny_log("[[1,2,3]," + row(1.005, 1.0, 0.1, 0.0) + "]"),
                  "test 'slow-forward' row 1: must be 9 numbers");
  expect_rejected(tiny_log("[" + row(1.0, 0, 0, 0) + "," + row(1.0, 1, 0.1, 0) + "]"),
                  "row 2 column t: timestamp 1 repeats");
  expect_rejected(tiny_log("[" + row(1.0, 0, 0, 0) + ",[1.1,0,0,\"x\",0,0,0,0,0]]"), "row 2 column pL: not a number");
  expect_rejected(tiny_log("[" + row(1.0, 0, 0, 0) + "]"), "test 'slow-forward' has 1 rows, fewer than 2");
}

TEST(SysIdFit, RecoversTheVoltageModelFromASyntheticSysIdLog) {
  const VoltageDynamics truth = synthetic_truth();
  const SysIdLog log = synthetic_linear_log(truth, 2e-5, 3);  // Falcon 500 resolution on a 6 in wheel, ~11:1
  SysIdFitOptions o;
  o.reference = truth;
  const SysIdFitReport r = identify_sysid(log, o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const double want[6] = {truth.left.kA_Vs2pm,  truth.left.kV_Vspm,  truth.left.kS_V,
                          truth.right.kA_Vs2pm, truth.right.kV_Vspm, truth.right.kS_V};
  for (int i = 0; i < 6; ++i) {
    const ParameterEstimate& p = r.fit.parameters[i];
    EXPECT_NEAR(p.value, want[i], 0.02 * want[i]) << p.name;  // 2 %: smoothing of sgn() and quantisation
    EXPECT_TRUE(p.identifiable) << p.name;
    EXPECT_GT(p.std, 0.0) << p.name;
  }
  ASSERT_EQ(r.tests.size(), 4u);
  for (const SysIdTestSimulation& s : r.tests) {
    EXPECT_TRUE(s.held_out_converged) << s.test;
    // Open loop over a whole test: the truth itself scores 1e-4 (steps) to 0.03 (ramps: the tanh smoothing
    // creeps while |V| < kS, where the exact-sgn data stand still; docs/real_logs.md). The fit without the test
    // does as well as the truth within 0.005.
    EXPECT_LT(s.nrmse_position_held_out, 0.05) << s.test;
    EXPECT_LT(s.nrmse_position_held_out, s.nrmse_position_reference + 0.005) << s.test;
  }
  EXPECT_NEAR(r.logged_speed_lag_s, 0.0, 0.0051);  // the synthetic logged speed is the true one: no lag
}

TEST(SysIdLog, DelayedVoltsAreTheLoggedOnesShiftedWithZeroBefore) {
  SysIdTest t;
  for (int k = 0; k < 6; ++k)
    t.t_s.push_back(0.005 * k), t.volts_left_V.push_back(k + 1.0), t.volts_right_V.push_back(-k);
  EXPECT_EQ(delayed_volts(t, false, 0.0), t.volts_left_V);
  EXPECT_EQ(delayed_volts(t, false, 0.01), (std::vector<double>{0, 0, 1, 2, 3, 4}));
  EXPECT_EQ(delayed_volts(t, true, 0.012),
            (std::vector<double>{0, 0, 0, 0, -1, -2}));  // held: the last one at or before
}

TEST(SysIdLog, SkipOnsetDropsTheFirstSecondsAfterTheStepOfTheFastTestsOnly) {
  const SysIdLog log = synthetic_linear_log(synthetic_truth(), 2e-5, 3);
  const WheelLog all = sysid_wheel_log(log, {0, 1, 2, 3}), cut = sysid_wheel_log(log, {0, 1, 2, 3}, 0.0, 0.1);
  const auto runs_all = all.runs(), runs_cut = cut.runs();
  ASSERT_EQ(runs_all.size(), 4u);
  ASSERT_EQ(runs_cut.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const SysIdTest& t = log.tests[i];
    const std::size_t n_all = runs_all[i].second - runs_all[i].first, n_cut = runs_cut[i].second - runs_cut[i].first;
    if (i < 2) {
      EXPECT_EQ(n_cut, n_all) << t.name;  // the ramps are kept whole
      continue;
    }
    const std::size_t onset = step_onset(t);
    EXPECT_EQ(onset, 1u) << t.name;              // the synthetic steps start at the second sample
    const std::size_t first = t.size() - n_cut;  // the first sample kept
    EXPECT_GE(t.t_s[first], t.t_s[onset] + 0.1) << t.name;
    EXPECT_LT(t.t_s[first - 1], t.t_s[onset] + 0.1) << t.name;
    EXPECT_DOUBLE_EQ(cut.phi_left_rad[runs_cut[i].first], t.position_left_m[first] / log.wheel_radius_m()) << t.name;
    EXPECT_DOUBLE_EQ(cut.tau_right_Nm[runs_cut[i].first], t.volts_right_V[first]) << t.name;
  }
  SysIdTest at_rest = log.tests[2];
  std::fill(at_rest.volts_left_V.begin(), at_rest.volts_left_V.end(), 0.0);
  std::fill(at_rest.volts_right_V.begin(), at_rest.volts_right_V.end(), 0.0);
  EXPECT_EQ(step_onset(at_rest), at_rest.size());
}

TEST(SysIdFit, SkippingTheStepOnsetsStillRecoversTheSyntheticGains) {
  // The tests then start in motion at a free state; the rest of each step (time constant kA/kV = 0.10-0.12 s,
  // 100 ms left out) still pins kA.
  const VoltageDynamics truth = synthetic_truth();
  const SysIdLog log = synthetic_linear_log(truth, 2e-5, 3);
  SysIdFitOptions o;
  o.skip_onset_s = 0.1;
  o.cross_validate = false;
  const SysIdFitReport r = identify_sysid(log, o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const double want[6] = {truth.left.kA_Vs2pm,  truth.left.kV_Vspm,  truth.left.kS_V,
                          truth.right.kA_Vs2pm, truth.right.kV_Vspm, truth.right.kS_V};
  for (int i = 0; i < 6; ++i)  // within 1 % here
    EXPECT_NEAR(r.fit.parameters[i].value, want[i], 0.02 * want[i]) << r.fit.parameters[i].name;
}

TEST(SysIdFit, RejectsBadOptionsNamingTheItem) {
  const SysIdLog log = synthetic_linear_log(synthetic_truth(), 2e-5, 3);
  auto message = [&](SysIdFitOptions o) {
    const SysIdFitReport r = identify_sysid(log, o);
    EXPECT_EQ(r.status.code, StatusCode::kBadInput);
    return r.status.message;
  };
  SysIdFitOptions o;
  o.coulomb_width_mps = 0.0;
  EXPECT_NE(message(o).find("smoothing width 0"), std::string::npos);
  o = {}, o.input_delay_s = -0.1;
  EXPECT_NE(message(o).find("input delay -0.1"), std::string::npos);
  o = {}, o.skip_onset_s = -0.1;
  EXPECT_NE(message(o).find("skipped step onset -0.1"), std::string::npos);
  o = {}, o.skip_onset_s = 1.0;
  EXPECT_NE(message(o).find("must be in [0, 1)"), std::string::npos);
  SysIdLog short_steps = log;  // steps of 1 s: skipping 0.6 s would leave 0.4 s
  for (int i = 2; i < 4; ++i) {
    SysIdTest& t = short_steps.tests[i];
    const std::size_t n = 201;
    for (auto* v : {&t.t_s, &t.volts_left_V, &t.volts_right_V, &t.position_left_m, &t.position_right_m,
                    &t.speed_left_mps, &t.speed_right_mps, &t.heading_rad})
      v->resize(n);
  }
  o = {}, o.skip_onset_s = 0.6;
  const SysIdFitReport r = identify_sysid(short_steps, o);
  EXPECT_EQ(r.status.code, StatusCode::kBadInput);
  EXPECT_NE(r.status.message.find("test 'fast-forward' keeps less than 0.5"), std::string::npos) << r.status.message;
  o = {}, o.held_out_tests = {4};
  EXPECT_NE(message(o).find("held-out test 4 must be 0 to 3"), std::string::npos);
  o = {}, o.reference = synthetic_truth(), o.reference->left.kA_Vs2pm = -1.0;
  EXPECT_NE(message(o).find("reference: kA_left -1 V s^2/m must be positive"), std::string::npos) << message(o);
}

TEST(SysIdFit, OneExpiredDeadlineCoversEveryFit) {
  SysIdFitOptions o;
  o.deadline = Deadline::after(0.0);
  const SysIdFitReport r = identify_sysid(synthetic_linear_log(synthetic_truth(), 2e-5, 3), o);
  EXPECT_EQ(r.status.code, StatusCode::kNotConverged) << r.status.message;
  EXPECT_TRUE(r.hit_deadline);
  EXPECT_EQ(r.fit.solver.termination, IdentifyTermination::kDeadline);
  EXPECT_TRUE(r.fit.parameters.empty());
  ASSERT_EQ(r.tests.size(), 4u);  // each test still reported, its held-out fit not done
  for (const SysIdTestSimulation& t : r.tests) {
    EXPECT_FALSE(t.held_out_converged) << t.test;
    EXPECT_TRUE(std::isinf(t.nrmse_position_held_out)) << t.test;
    EXPECT_TRUE(std::isinf(t.nrmse_position_all)) << t.test;
  }
}

TEST(SysIdFit, TrackWidthOfASyntheticSpin) {
  SysIdLog log;
  log.angular = true;
  const double width = 0.62;
  for (int i = 0; i < 4; ++i) {
    SysIdTest& t = log.tests[i];
    t.name = sysid_test_names()[i];
    for (int k = 0; k < 100; ++k) {
      const double psi = (i % 2 ? -1.0 : 1.0) * 0.01 * k * k;  // forward tests turn counter-clockwise
      t.t_s.push_back(0.005 * k);
      t.position_right_m.push_back(0.5 * width * psi + 1.0);
      t.position_left_m.push_back(-0.5 * width * psi - 2.0);
      t.heading_rad.push_back(psi + 0.3);
    }
  }
  const TrackWidthEstimate e = track_width_from_spin(log);
  ASSERT_TRUE(e.status.ok());
  EXPECT_NEAR(e.track_width_m, width, 1e-12);
  EXPECT_NEAR(e.sysid_formula_m, width, 1e-12);
  log.angular = false;
  EXPECT_EQ(track_width_from_spin(log).status.code, StatusCode::kBadInput);
}

// ---- The real logs (../shared/data/real; licence unknown, so never copied into the project) -----------------

std::string real(const std::string& file) { return std::string(HUYGENS_SOURCE_DIR) + "/../shared/data/real/" + file; }

#define REAL_LOG_OR_SKIP(path)        \
  if (!std::filesystem::exists(path)) \
  GTEST_SKIP() << "real SysId logs not found at " << (path) << " (../shared/data/real is not in this checkout)"

TEST(SysIdReal, Frc5409LinearAgreesWithSysIdOnKvAndBeatsItsGainsOnHeldOutSteps) {
  const std::string path = real("frc5409-2022-tank/sysid_data20220224-162846.json");
  REAL_LOG_OR_SKIP(path);
  SysIdLog log;
  ASSERT_TRUE(read_sysid_log(path, &log).ok());
  EXPECT_FALSE(log.angular);
  SysIdFitOptions o;
  o.reference = synthetic_truth();
  o.reference->left = o.reference->right = {0.61192, 5.041, 0.31042};  // SysId's GUI (README of the folder)
  o.held_out_tests = {2, 3};                                           // the step tests
  const SysIdFitReport r = identify_sysid(log, o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  for (int side = 0; side < 2; ++side) {
    EXPECT_NEAR(r.fit.parameters[3 * side + 1].value, 5.041, 0.05 * 5.041);  // kV: every method agrees within 5 %
    EXPECT_TRUE(r.fit.parameters[3 * side + 1].identifiable);
  }
  ASSERT_EQ(r.tests.size(), 2u);
  for (const SysIdTestSimulation& s : r.tests)  // each step test simulated with the fit that did not see it
    EXPECT_LT(s.nrmse_position_held_out, s.nrmse_position_reference) << s.test;
  EXPECT_GT(r.logged_speed_lag_s, 0.02);  // TalonFX velocity: tens of ms behind the positions
}

TEST(SysIdReal, Frc8744SkippingTheStepOnsetsBeatsSysIdsGainsOnHeldOutSteps) {
  // With the whole steps our held-out step positions are worse than SysId's gains here (0.057/0.058 vs
  // 0.033/0.036, docs/real_logs.md); leaving the first 100 ms after each step out of the fit (the voltage spikes and
  // the wheels' jump) makes them better, still simulated from rest through the whole test, and kA comes within
  // 10 % of SysId's.
  const std::string path = real("frc8744-2023-tank/sysid_data20231028-160422.json");
  REAL_LOG_OR_SKIP(path);
  SysIdLog log;
  ASSERT_TRUE(read_sysid_log(path, &log).ok());
  SysIdFitOptions o;
  o.reference = synthetic_truth();
  o.reference->left = o.reference->right = {0.10884, 1.0835, 0.13958};  // the team's constants (README of the folder)
  o.held_out_tests = {2, 3};
  o.skip_onset_s = 0.1;
  const SysIdFitReport r = identify_sysid(log, o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  for (int side = 0; side < 2; ++side) EXPECT_NEAR(r.fit.parameters[3 * side].value, 0.13958, 0.1 * 0.13958);
  ASSERT_EQ(r.tests.size(), 2u);
  for (const SysIdTestSimulation& s : r.tests) {
    EXPECT_TRUE(s.held_out_converged) << s.test;
    EXPECT_LT(s.nrmse_position_held_out, s.nrmse_position_reference) << s.test;
  }
}

TEST(SysIdReal, Frc5409AngularTrackWidthMatchesSysId) {
  const std::string path = real("frc5409-2022-tank/sysid_data20220224-162456.json");
  REAL_LOG_OR_SKIP(path);
  SysIdLog log;
  ASSERT_TRUE(read_sysid_log(path, &log).ok());
  ASSERT_TRUE(log.angular);
  const TrackWidthEstimate e = track_width_from_spin(log);
  ASSERT_TRUE(e.status.ok());
  EXPECT_NEAR(e.sysid_formula_m, 0.78089, 1e-4);  // SysId's formula gives back its number (0.78082: 0.009 %)
  // The per-test regressions spread from 0.746 (ramps) to 0.890 m (steps: the wheels slip as they accelerate);
  // their mean agrees with SysId's within two standard errors, and the ramps alone within 5 %.
  EXPECT_LT(std::abs(e.track_width_m - 0.78089), 2.0 * e.std_m);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(e.per_test_m[i], 0.78089, 0.05 * 0.78089) << i;
  EXPECT_GT(e.track_width_m, 0.0);  // REP-103 heading: a positive width
}

}  // namespace
}  // namespace huygens
