// check_trajectory on correct trajectories: analytic motions within the limits pass on regular and irregular
// sampling, exactly at the limits too; 1e-6 relative over the limits fails. Violations of each condition
// are in test_trajectory_check_violations.cpp.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "huygens/model/trajectory_check.hpp"
#include "support/analytic_motions.hpp"
#include "support/trajectory_properties.hpp"

namespace huygens {
namespace {

using testing::sample_motion;
const Limits kLimits{1.0, 0.5, 1.0, 2.0};  // v_max, a_max, omega_max, alpha_max

std::vector<std::string> violated_names(const CheckReport& report) {
  std::vector<std::string> names;
  for (const QuantityWorst& w : report.worst)
    if (w.violated) names.push_back(w.name);
  return names;
}

TEST(TrajectoryCheck, CorrectTrajectoriesPassOnRegularAndIrregularSampling) {
  const std::pair<const char*, testing::TimedMotion> motions[] = {{"line", testing::line_motion(kLimits)},
                                                                  {"arc", testing::arc_motion()},
                                                                  {"turn", testing::turn_in_place_motion(kLimits)}};
  for (const auto& [name, motion] : motions) {
    std::vector<std::vector<double>> grids{testing::regular_times(motion.duration_s, 0.01),
                                           testing::regular_times(motion.duration_s, 0.1)};
    for (unsigned seed = 1; seed <= 20; ++seed) grids.push_back(testing::irregular_times(motion.duration_s, seed));
    for (const std::vector<double>& times : grids) {
      const Trajectory trajectory = sample_motion(motion, times);
      const CheckReport report = check_trajectory(trajectory, kLimits);
      EXPECT_TRUE(report.ok) << name << " with " << times.size() << " samples\n"
                             << format_check_report(report, kLimits);
      EXPECT_EQ(report.worst.size(), 13u);
      EXPECT_TRUE(testing::TrajectoryWithinLimits(trajectory, kLimits)) << name;
      EXPECT_TRUE(testing::KinematicallyConsistent(trajectory, kLimits)) << name;
    }
  }
}

TEST(TrajectoryCheck, TheTrapezoidBoundIsSharpForAPeakMidInterval) {
  // Turn in place whose omega peak lies exactly in the middle of one interval: the theta residual there is
  // alpha_max h^2 / 4, exactly the tolerance's main term, and must pass.
  const testing::TimedMotion turn = testing::turn_in_place_motion(kLimits);  // peak at 0.5 s
  const CheckReport report = check_trajectory(sample_motion(turn, {0.0, 0.25, 0.45, 0.55, 0.75, 1.0}), kLimits);
  EXPECT_TRUE(report.ok) << format_check_report(report, kLimits);
  const QuantityWorst* theta = report.find("theta consistency");
  ASSERT_NE(theta, nullptr);
  EXPECT_NEAR(theta->worst_abs, kLimits.alpha_max_radps2 * 0.1 * 0.1 / 4, 1e-15);
  EXPECT_DOUBLE_EQ(theta->time_s, 0.45);
  EXPECT_GT(theta->ratio, 0.99);
}

TEST(TrajectoryCheck, ExactlyAtTheLimitsPassesAndOneMillionthOverFails) {
  const Limits over = kLimits.scaled(1.0 + 1e-6);
  const std::vector<double> line_t = testing::regular_times(5.0, 0.01), turn_t = testing::regular_times(1.0, 0.01);
  const CheckReport line_at = check_trajectory(sample_motion(testing::line_motion(kLimits), line_t), kLimits);
  const CheckReport turn_at = check_trajectory(sample_motion(testing::turn_in_place_motion(kLimits), turn_t), kLimits);
  EXPECT_TRUE(line_at.ok) << format_check_report(line_at, kLimits);
  EXPECT_TRUE(turn_at.ok) << format_check_report(turn_at, kLimits);
  EXPECT_EQ(line_at.find("v")->worst_abs, kLimits.v_max_mps);
  EXPECT_EQ(line_at.find("a")->worst_abs, kLimits.a_max_mps2);
  EXPECT_EQ(turn_at.find("omega")->worst_abs, kLimits.omega_max_radps);
  EXPECT_EQ(turn_at.find("alpha")->worst_abs, kLimits.alpha_max_radps2);

  const Trajectory line_over = sample_motion(testing::line_motion(over), line_t);
  const CheckReport turn_over = check_trajectory(sample_motion(testing::turn_in_place_motion(over), turn_t), kLimits);
  EXPECT_EQ(violated_names(check_trajectory(line_over, kLimits)), (std::vector<std::string>{"v", "a", "dv/dt"}));
  EXPECT_EQ(violated_names(turn_over), (std::vector<std::string>{"omega", "alpha", "domega/dt"}));
  EXPECT_FALSE(testing::TrajectoryWithinLimits(line_over, kLimits));
  EXPECT_TRUE(testing::KinematicallyConsistent(line_over, kLimits));
}

TEST(TrajectoryCheck, OptionalQuantitiesAreLeftOutWhenTurnedOff) {
  Trajectory trajectory = sample_motion(testing::arc_motion(), testing::regular_times(4.0, 0.01));
  for (TrajectorySample& p : trajectory.samples) p.s_m = p.kappa_per_m = 0.0;  // as read from a file without them
  EXPECT_FALSE(check_trajectory(trajectory, kLimits).ok);
  CheckOptions options;
  options.check_arc_length = options.check_curvature = false;
  const CheckReport report = check_trajectory(trajectory, kLimits, options);
  EXPECT_TRUE(report.ok) << format_check_report(report, kLimits);
  EXPECT_EQ(report.find("s consistency"), nullptr);
  EXPECT_EQ(report.find("kappa consistency"), nullptr);
  options.check_consistency = false;
  EXPECT_EQ(check_trajectory(trajectory, kLimits, options).worst.size(), 8u);
}

TEST(TrajectoryCheck, EdgeCases) {
  EXPECT_TRUE(check_trajectory(Trajectory{}, kLimits).ok);
  EXPECT_FALSE(testing::TrajectoryWithinLimits(Trajectory{}, kLimits));
  const Trajectory one = sample_motion(testing::arc_motion(), {1.0});
  EXPECT_TRUE(check_trajectory(one, kLimits).ok);
  const CheckReport bad_limits = check_trajectory(one, Limits{1.0, 0.0, 1.0, 1.0});
  EXPECT_FALSE(bad_limits.ok);
  ASSERT_EQ(bad_limits.violations.size(), 1u);
  EXPECT_NE(bad_limits.violations[0].find("a_max"), std::string::npos);
  CheckOptions negative;
  negative.roundoff_rel = -1.0;
  EXPECT_FALSE(check_trajectory(one, kLimits, negative).ok);
  CheckOptions exact;  // zero tolerances: an exactly representable motion still passes
  exact.consistency_abs_m = exact.consistency_abs_rad = exact.curvature_abs_radps = exact.roundoff_rel = 0.0;
  EXPECT_TRUE(
      check_trajectory(sample_motion(testing::turn_in_place_motion(kLimits), {0.0, 0.25, 0.5}), kLimits, exact).ok);
  Trajectory wheels = one;
  wheels.phi_left_rad = {0.0, 1.0};
  wheels.phi_right_rad = {0.0, 1.0};
  EXPECT_FALSE(check_trajectory(wheels, kLimits).ok);
}

TEST(TrajectoryCheck, RowBaseTurnsSampleIndicesIntoCsvLines) {
  Trajectory trajectory = sample_motion(testing::arc_motion(), testing::regular_times(4.0, 0.01));
  trajectory.samples[7].a_mps2 = 9.0;
  CheckOptions options;
  options.row_base = 2;
  const CheckReport report = check_trajectory(trajectory, kLimits, options);
  EXPECT_EQ(report.find("a")->row, 9u);
  ASSERT_EQ(report.violations.size(), 1u);
  EXPECT_NE(report.violations[0].find("(row 9)"), std::string::npos) << report.violations[0];
  const std::string text = format_check_report(report, kLimits);
  EXPECT_NE(text.find("VIOLATED"), std::string::npos) << text;
  EXPECT_NE(text.find("result: VIOLATED (1 violations)"), std::string::npos) << text;
}

}  // namespace
}  // namespace huygens
