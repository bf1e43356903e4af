// Identification of the synchronization paper's wheel robot (issue 9): recovery of known parameters, convergence
// from a crude initial guess, the identifiability flag, the bias of the Coulomb smoothing, a round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "support/identify_cases.hpp"
#include "support/random_cases.hpp"

namespace huygens {
namespace {

using testing::identify_options;
using testing::log_options;
using testing::wheel_robot;

double rel(double estimate, double truth) { return std::abs(estimate - truth) / std::abs(truth); }

/// H within 1 %, viscous and Coulomb within 5 %, everything flagged identifiable.
void expect_recovered(const IdentifyReport& r, const RobotDynamics& truth) {
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const std::vector<double> t = parameter_values(truth);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double bound = i % 3 == 0 ? 0.01 : 0.05;
    EXPECT_LT(rel(r.parameters[i].value, t[i]), bound) << r.parameters[i].name << " = " << r.parameters[i].value;
    EXPECT_TRUE(r.parameters[i].identifiable) << r.parameters[i].name;
  }
  for (double e : {r.held_out.nrmse_angle_left, r.held_out.nrmse_angle_right, r.held_out.nrmse_speed_left,
                   r.held_out.nrmse_speed_right})
    EXPECT_LT(e, 0.05);
}

TEST(IdentifyWheels, RecoversTheSynchronizationRobotOnTwoSeeds) {
  const RobotDynamics truth = wheel_robot();
  for (std::uint64_t seed : {1, 2}) {
    WheelLog log;
    ASSERT_TRUE(simulate_log(truth, log_options(seed), &log).ok());
    SCOPED_TRACE(seed);
    const IdentifyReport r = identify(log, identify_options(truth));
    expect_recovered(r, truth);
    EXPECT_EQ(r.solver.termination, IdentifyTermination::kConverged);
    EXPECT_FALSE(r.solver.hit_deadline);
    EXPECT_NEAR(r.solver.num_segments, 48.0 / r.solver.segment_length_s, 2.0);  // the automatic length
    EXPECT_GT(r.solver.segment_length_s, 0.8);
    EXPECT_LT(r.solver.segment_length_s, 1.5);
  }
}

TEST(IdentifyWheels, ConvergesFromACrudeInitialGuess) {
  const RobotDynamics truth = wheel_robot();
  WheelLog log;
  ASSERT_TRUE(simulate_log(truth, log_options(3), &log).ok());
  IdentifyOptions o = identify_options(truth);
  WheelDynamics guess = std::get<WheelDynamics>(truth);  // every parameter off by a factor of 2 to 3, both ways
  guess.left = {2.0 * 0.50, 0.05 / 3.0, 0.10 * 2.5};
  guess.right = {0.52 / 2.5, 0.06 * 3.0, 0.12 / 2.0};
  o.initial_guess = guess;
  const IdentifyReport r = identify(log, o);
  expect_recovered(r, truth);
  EXPECT_DOUBLE_EQ(r.parameters[0].initial, 1.0);
}

TEST(IdentifyWheels, FlagsFrictionItCannotSeeWhenTheWheelsNeverSlowDown) {
  // A constant torque at steady speed with a tiny ripple: viscous and Coulomb friction act almost as one
  // constant torque, so at least one of them must be flagged; the inertia is still seen. The wheels turn one way
  // only, so by default the log is refused before fitting (identify_checks.hpp); the flags are those of the fit
  // made anyway (check_excitation false).
  const RobotDynamics truth = wheel_robot();
  SimulateLogOptions lo = log_options(4);
  lo.excitation.offset_Nm = 0.5;
  lo.excitation.amplitude_Nm = 0.02;
  lo.excitation.ramp_amplitude_Nm = 0.0;
  lo.excitation.f_min_hz = 0.5;
  lo.initial_state = {0.0, 0.0, (0.5 - 0.10) / 0.05, (0.5 - 0.12) / 0.06};
  WheelLog log;
  ASSERT_TRUE(simulate_log(truth, lo, &log).ok());
  IdentifyOptions o = identify_options(truth);
  const IdentifyReport refused = identify(log, o);
  EXPECT_EQ(refused.status.code, StatusCode::kBadInput) << refused.status.message;
  EXPECT_EQ(refused.refusal, IdentifyRefusal::kOneDirection);
  o.check_excitation = false;
  const IdentifyReport r = identify(log, o);
  ASSERT_EQ(r.parameters.size(), 6u) << r.status.message;
  for (const ParameterEstimate& p : r.parameters)
    std::printf("%-20s %12.6g +- %10.3g %s\n", p.name.c_str(), p.value, p.std,
                p.identifiable ? "" : "not identifiable");
  EXPECT_FALSE(r.parameters[1].identifiable && r.parameters[2].identifiable);
  EXPECT_FALSE(r.parameters[4].identifiable && r.parameters[5].identifiable);
}

TEST(IdentifyWheels, CoulombSmoothingBiasOnTrueSignData) {
  // The log is made with an exact sgn(); the fit smooths it as tanh(w / width). The bias grows with the width
  // (docs/identification.md gives the measured values): at the default 1e-3 rad/s it is within 3 % on this log.
  const RobotDynamics truth = wheel_robot();
  WheelLog log;
  ASSERT_TRUE(simulate_log(truth, log_options(5), &log).ok());
  IdentifyOptions o = identify_options(truth);
  double bias_default = 0.0, bias_wide = 0.0;
  for (double width : {1e-3, 2e-2}) {
    o.coulomb_width_radps = width;
    o.substeps = width < 2e-3 ? 2 : 1;
    const IdentifyReport r = identify(log, o);
    const double b = std::max(rel(r.parameters[2].value, 0.10), rel(r.parameters[5].value, 0.12));
    std::printf("width %g rad/s: Coulomb bias %.3g %% (left %.5g, right %.5g)\n", width, 100 * b, r.parameters[2].value,
                r.parameters[5].value);
    (width < 2e-3 ? bias_default : bias_wide) = b;
  }
  EXPECT_LT(bias_default, 0.03);
  EXPECT_GT(bias_wide, bias_default);
}

TEST(IdentifyWheels, RoundTripAgreesWithinTheStandardDeviations) {
  const RobotDynamics truth = wheel_robot();
  WheelLog log;
  ASSERT_TRUE(simulate_log(truth, log_options(6), &log).ok());
  const IdentifyReport first = identify(log, identify_options(truth));
  ASSERT_TRUE(first.status.ok());
  WheelLog again;
  ASSERT_TRUE(simulate_log(first.estimate, log_options(7), &again).ok());
  const IdentifyReport second = identify(again, identify_options(truth));
  ASSERT_TRUE(second.status.ok());
  for (std::size_t i = 0; i < first.parameters.size(); ++i) {
    const ParameterEstimate &a = first.parameters[i], &b = second.parameters[i];
    // Two independent estimates: their difference has std sqrt(s_a^2 + s_b^2). The reported stds are a few
    // times below the spread across seeds (docs/identification.md), hence 10 of them, and 1 % of the value.
    EXPECT_LT(std::abs(a.value - b.value), 10.0 * std::hypot(a.std, b.std) + 0.01 * std::abs(a.value)) << a.name;
  }
}

TEST(IdentifyWheels, RandomSeedsFromTheEnvironment) {
  // The long campaign: HUYGENS_RANDOM_CASES=20 build-f/tests/test_estimation --gtest_filter='*RandomSeeds*'
  // (bench/bench_identify --campaign N prints the statistics of docs/identification.md).
  const char* env = std::getenv("HUYGENS_RANDOM_CASES");
  if (!env) GTEST_SKIP() << "set HUYGENS_RANDOM_CASES=N to run N seeded logs";
  const int n = std::atoi(env);
  for (int s = 0; s < n; ++s) {
    WheelLog log;
    ASSERT_TRUE(simulate_log(wheel_robot(), log_options(100 + static_cast<std::uint64_t>(s)), &log).ok());
    SCOPED_TRACE(100 + s);
    expect_recovered(identify(log, identify_options(wheel_robot())), wheel_robot());
  }
}

}  // namespace
}  // namespace huygens

namespace huygens {
namespace {

TEST(IdentifyWheels, ReportedStdMatchesTheSpreadOverSeeds) {
  // Issue 9: the reported (cluster-robust) std within a factor 2 of the spread of the estimates over seeds
  // (seeds 101-108, measured 0.62-0.94). With n seeds the spread itself has a relative standard error of about
  // 1/sqrt(2 (n - 1)), 27 % for 8: raise HUYGENS_RANDOM_CASES for a sharper check. The white-residual std, for
  // contrast, is 2-5 times too small at 4096 counts/rev (docs/identification.md, "Uncertainty"); the test checks
  // that it stays below the robust one.
  const RobotDynamics truth = wheel_robot();
  const int seeds = std::max(3, testing::random_case_count(8));
  const std::size_t np = parameter_values(truth).size();
  std::vector<double> sum(np, 0.0), sum2(np, 0.0), reported(np, 0.0), white(np, 0.0);
  for (int s = 1; s <= seeds; ++s) {
    WheelLog log;
    ASSERT_TRUE(simulate_log(truth, log_options(static_cast<std::uint64_t>(100 + s)), &log).ok());
    const IdentifyReport r = identify(log, identify_options(truth));
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    for (std::size_t i = 0; i < np; ++i) {
      const double v = r.parameters[i].value;
      sum[i] += v, sum2[i] += v * v, reported[i] += r.parameters[i].std / seeds,
          white[i] += r.parameters[i].std_white / seeds;
    }
  }
  for (std::size_t i = 0; i < np; ++i) {
    const double spread = std::sqrt((sum2[i] - sum[i] * sum[i] / seeds) / (seeds - 1));
    const double ratio = reported[i] / spread;
    std::printf("%-20s spread %.3g  reported %.3g (x%.2f)  white %.3g (x%.2f)\n",
                parameter_names(model_of(truth))[i].c_str(), spread, reported[i], ratio, white[i], white[i] / spread);
    EXPECT_GT(ratio, 0.5) << parameter_names(model_of(truth))[i];
    EXPECT_LT(ratio, 2.0) << parameter_names(model_of(truth))[i];
    EXPECT_LT(white[i], reported[i]) << parameter_names(model_of(truth))[i];
  }
}

}  // namespace
}  // namespace huygens
