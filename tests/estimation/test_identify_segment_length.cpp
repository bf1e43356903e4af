// The automatic multiple-shooting segment length (identify.hpp, docs/identification.md "Segment length") and the
// issue 9 target it serves: at 1024 counts/rev the output-error fit degrades by at most a factor 2 against 4096.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "support/identify_cases.hpp"
#include "support/random_cases.hpp"

namespace huygens {
namespace {

using testing::identify_options;
using testing::log_options;

constexpr double kPi = 3.14159265358979323846;

/// 60 s at 100 Hz of constant acceleration a on both wheels, floor-quantised to `counts` per revolution.
WheelLog constant_acceleration_log(double a_radps2, double counts) {
  WheelLog log;
  log.angle_resolution_rad = 2.0 * kPi / counts;
  for (int k = 0; k < 6000; ++k) {
    const double t = 0.01 * k, phi = 0.5 * a_radps2 * t * t;
    log.t_s.push_back(t);
    log.phi_left_rad.push_back(std::floor(phi / log.angle_resolution_rad) * log.angle_resolution_rad);
    log.phi_right_rad.push_back(log.phi_left_rad.back());
    log.tau_left_Nm.push_back(0.0), log.tau_right_Nm.push_back(0.0);
  }
  return log;
}

TEST(SegmentLength, ChordRuleOnConstantAcceleration) {
  // The chord deviation of phi = a t^2 / 2 over T is a T^2 / 8: the rule gives T = sqrt(8 K sigma / a), to within
  // one sample pair (the length is a whole number of 2 dt).
  for (double counts : {4096.0, 1024.0})
    for (double a : {0.2, 0.5, 2.0}) {
      const WheelLog log = constant_acceleration_log(a, counts);
      const double sigma = log.angle_resolution_rad / std::sqrt(12.0);
      const double expected = std::sqrt(8.0 * kSegmentCurvatureSigmas * sigma / a);
      SCOPED_TRACE(counts);
      SCOPED_TRACE(a);
      EXPECT_NEAR(automatic_segment_length_s(log, 4800, sigma), expected, 0.021);
    }
  // 4x coarser counts, 2x longer segments; no motion beyond a straight line: the longest allowed (48 s / 8).
  const WheelLog fine = constant_acceleration_log(0.5, 4096), coarse = constant_acceleration_log(0.5, 1024);
  const double r = automatic_segment_length_s(coarse, 4800, coarse.angle_resolution_rad / std::sqrt(12.0)) /
                   automatic_segment_length_s(fine, 4800, fine.angle_resolution_rad / std::sqrt(12.0));
  EXPECT_NEAR(r, 2.0, 0.05);
  const WheelLog still = constant_acceleration_log(0.0, 4096);
  EXPECT_NEAR(automatic_segment_length_s(still, 4800, 1e-3), 6.0, 0.01);
}

TEST(SegmentLength, OptionZeroIsAutomaticAndNegativeIsRejected) {
  const RobotDynamics truth = testing::wheel_robot();
  WheelLog log;
  ASSERT_TRUE(simulate_log(truth, log_options(1, 1024, 20.0), &log).ok());
  IdentifyOptions o = identify_options(truth);
  ASSERT_EQ(o.segment_length_s, 0.0);  // the default
  const IdentifyReport r = identify(log, o);
  const std::size_t n_fit = static_cast<std::size_t>(std::floor(0.8 * static_cast<double>(log.size())));
  EXPECT_DOUBLE_EQ(r.solver.segment_length_s,
                   automatic_segment_length_s(log, n_fit, log.angle_resolution_rad / std::sqrt(12.0)));
  EXPECT_GT(r.solver.segment_length_s, 1.0);  // coarse counts: longer than the former fixed 1 s
  o.segment_length_s = 1.5;
  EXPECT_DOUBLE_EQ(identify(log, o).solver.segment_length_s, 1.5);
  o.segment_length_s = -1.0;
  EXPECT_EQ(identify(log, o).status.code, StatusCode::kBadInput);
}

/// RMS error of H (wheels: both wheels; unicycle: m11, and m12 relative to m11) over seeds 1..n at `counts`,
/// relative to the truth, with the default options; every fit must converge.
std::vector<double> inertia_rms_error(const RobotDynamics& truth, double counts, int seeds) {
  const std::vector<double> t = parameter_values(truth);
  const std::vector<std::size_t> idx =
      model_of(truth) == DynamicsModel::kWheels ? std::vector<std::size_t>{0, 3} : std::vector<std::size_t>{0, 1};
  std::vector<double> se(idx.size(), 0.0);
  for (int s = 1; s <= seeds; ++s) {
    WheelLog log;
    EXPECT_TRUE(simulate_log(truth, log_options(static_cast<std::uint64_t>(s), counts), &log).ok());
    const IdentifyReport r = identify(log, identify_options(truth));
    EXPECT_TRUE(r.status.ok()) << counts << " seed " << s << ": " << r.status.message;
    for (std::size_t j = 0; j < idx.size(); ++j) {
      const std::size_t ref = model_of(truth) == DynamicsModel::kUnicycle ? 0 : idx[j];  // m12 relative to m11
      const double e = (r.parameters[idx[j]].value - t[idx[j]]) / t[ref];
      se[j] += e * e / seeds;
    }
  }
  for (double& v : se) v = std::sqrt(v);
  return se;
}

void expect_coarse_within_factor_two(const RobotDynamics& truth, int seeds) {
  const std::vector<double> fine = inertia_rms_error(truth, 4096, seeds),
                            coarse = inertia_rms_error(truth, 1024, seeds);
  for (std::size_t j = 0; j < fine.size(); ++j) {
    std::printf("%s inertia %zu: rms error 4096 %.3f %%, 1024 %.3f %% (x%.2f)\n", to_string(model_of(truth)), j,
                100 * fine[j], 100 * coarse[j], coarse[j] / fine[j]);
    EXPECT_LT(coarse[j], 2.0 * fine[j]) << j;
  }
}

TEST(SegmentLength, CoarseEncoderDegradesTheWheelsFitAtMostTwofold) {
  // Issue 9: at 1024 counts/rev the output-error fit degrades by at most a factor 2. With n seeds the RMS error
  // has a relative standard error of about 1/sqrt(2 n) (29 % for 6): HUYGENS_RANDOM_CASES sharpens it.
  expect_coarse_within_factor_two(testing::wheel_robot(), testing::random_case_count(6));
}

TEST(SegmentLength, CoarseEncoderDegradesTheUnicycleFitAtMostTwofold) {
  // 20 seeds (the campaign's): on seeds 1-6 alone the 4096-count m11 error happens to be small (0.023 % against a
  // 0.044 % spread over 20) and the ratio reads x3.1; six seeds are too few for this model's ratio.
  expect_coarse_within_factor_two(testing::unicycle_robot(), testing::random_case_count(20));
}

}  // namespace
}  // namespace huygens
