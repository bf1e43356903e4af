// check_trajectory on files that violate one condition each (trajectory_check.hpp, conditions 1-5): the
// right quantity must be flagged, at the time of the offending row (or of the start of the offending
// interval), and named in the violation lines.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "huygens/model/trajectory_check.hpp"
#include "support/analytic_motions.hpp"
#include "support/trajectory_properties.hpp"

namespace huygens {
namespace {

const Limits kLimits{1.0, 0.5, 1.0, 2.0};  // v_max, a_max, omega_max, alpha_max
constexpr std::size_t kRow = 150;          // the row each test spoils (t = 1.5 s)

Trajectory sampled(const testing::TimedMotion& motion, double dt_s) {
  return testing::sample_motion(motion, testing::regular_times(motion.duration_s, dt_s));
}
Trajectory line() { return sampled(testing::line_motion(kLimits), 0.01); }
Trajectory arc() { return sampled(testing::arc_motion(), 0.01); }
Trajectory turn() { return sampled(testing::turn_in_place_motion(kLimits), 0.005); }

std::vector<std::string> violated_names(const CheckReport& report) {
  std::vector<std::string> names;
  for (const QuantityWorst& w : report.worst)
    if (w.violated) names.push_back(w.name);
  return names;
}

/// `name` is flagged at the time of row `row`, and a violation line names it; returns the entry.
QuantityWorst expect_flagged(const Trajectory& trajectory, const std::string& name, std::size_t row) {
  const CheckReport report = check_trajectory(trajectory, kLimits);
  EXPECT_FALSE(report.ok);
  const QuantityWorst* w = report.find(name);
  if (w == nullptr) {
    ADD_FAILURE() << name << " not checked";
    return {};
  }
  EXPECT_TRUE(w->violated) << format_check_report(report, kLimits);
  EXPECT_EQ(w->row, row) << name;
  EXPECT_EQ(w->time_s, trajectory.samples[row].t_s) << name;
  bool named = false;
  for (const std::string& line : report.violations) named = named || line.find(name + ":") != std::string::npos;
  EXPECT_TRUE(named) << name << " missing from the violation lines\n" << format_check_report(report, kLimits);
  return *w;
}

/// Like expect_flagged, and nothing else is violated.
void expect_only(const Trajectory& trajectory, const std::string& name, std::size_t row) {
  expect_flagged(trajectory, name, row);
  EXPECT_EQ(violated_names(check_trajectory(trajectory, kLimits)), std::vector<std::string>{name});
}

TEST(TrajectoryCheckViolations, SpeedOverTheLimit) {
  Trajectory t = line();
  t.samples[300].v_mps = 1.5;  // cruise
  EXPECT_DOUBLE_EQ(expect_flagged(t, "v", 300).worst_abs, 1.5);
}

TEST(TrajectoryCheckViolations, AccelerationOverTheLimit) {
  Trajectory t = line();
  t.samples[kRow].a_mps2 = -0.75;
  expect_only(t, "a", kRow);
}

TEST(TrajectoryCheckViolations, AngularVelocityOverTheLimit) {
  Trajectory t = arc();
  t.samples[kRow].omega_radps = -1.2;
  expect_flagged(t, "omega", kRow);
}

TEST(TrajectoryCheckViolations, AngularAccelerationOverTheLimit) {
  Trajectory t = turn();
  t.samples[50].alpha_radps2 = 2.5;
  expect_only(t, "alpha", 50);
}

/// Constant-speed line whose v steps from 0.3 to 0.6 m/s between rows kRow and kRow + 1 while the a column
/// claims 0 and the positions follow the trapezoid rule exactly: only the increment betrays the jump.
TEST(TrajectoryCheckViolations, SpeedJumpTooBigForTheTimeStep) {
  Trajectory t = line();
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    TrajectorySample& p = t.samples[i];
    p.v_mps = i <= kRow ? 0.3 : 0.6;
    p.a_mps2 = 0.0;
    if (i == 0) continue;
    const TrajectorySample& q = t.samples[i - 1];
    p.s_m = q.s_m + 0.5 * (p.t_s - q.t_s) * (q.v_mps + p.v_mps);
    p.x_m = 1.0 + p.s_m * std::cos(0.3);
    p.y_m = 2.0 + p.s_m * std::sin(0.3);
  }
  EXPECT_NEAR(expect_flagged(t, "dv/dt", kRow).worst_abs, 0.3 / (0.5 * 0.01), 1e-9);
  expect_only(t, "dv/dt", kRow);
}

TEST(TrajectoryCheckViolations, AngularVelocityJumpTooBigForTheTimeStep) {
  Trajectory t = turn();
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    TrajectorySample& p = t.samples[i];
    p.omega_radps = i <= 50 ? 0.2 : 0.5;
    p.alpha_radps2 = 0.0;
    if (i > 0) p.theta_rad = t.samples[i - 1].theta_rad + 0.5 * 0.005 * (t.samples[i - 1].omega_radps + p.omega_radps);
  }
  expect_only(t, "domega/dt", 50);
}

TEST(TrajectoryCheckViolations, TimeGoingBackwards) {
  Trajectory t = arc();
  t.samples[kRow + 1].t_s = t.samples[kRow].t_s - 0.001;
  EXPECT_LT(expect_flagged(t, "time increasing", kRow).worst_abs, 0.0);
}

TEST(TrajectoryCheckViolations, RepeatedTime) {
  Trajectory t = arc();
  t.samples[kRow + 1].t_s = t.samples[kRow].t_s;
  EXPECT_EQ(expect_flagged(t, "time increasing", kRow).worst_abs, 0.0);
}

TEST(TrajectoryCheckViolations, NotANumberOrInfinity) {
  Trajectory t = arc();
  t.samples[kRow].x_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(expect_flagged(t, "finite values", kRow).worst_abs, 1.0);
  expect_flagged(t, "x consistency", kRow - 1);
  Trajectory u = line();
  u.samples[kRow].a_mps2 = std::numeric_limits<double>::infinity();
  expect_flagged(u, "finite values", kRow);
  expect_flagged(u, "a", kRow);
  Trajectory w = line();
  w.samples[kRow].t_s = std::numeric_limits<double>::quiet_NaN();
  expect_flagged(w, "time increasing", kRow - 1);
}

TEST(TrajectoryCheckViolations, PositionsShiftedByOneMillimetre) {
  for (const char* axis : {"x", "y"}) {
    Trajectory t = arc();
    for (std::size_t i = kRow; i < t.samples.size(); ++i) (*axis == 'x' ? t.samples[i].x_m : t.samples[i].y_m) += 1e-3;
    expect_only(t, std::string(axis) + " consistency", kRow - 1);
  }
}

TEST(TrajectoryCheckViolations, HeadingInconsistentWithOmega) {
  Trajectory t = arc();
  for (std::size_t i = kRow; i < t.samples.size(); ++i) t.samples[i].theta_rad += 1e-3;
  expect_only(t, "theta consistency", kRow - 1);
}

TEST(TrajectoryCheckViolations, ArcLengthInconsistentWithSpeed) {
  Trajectory t = line();
  for (std::size_t i = kRow; i < t.samples.size(); ++i) t.samples[i].s_m += 1e-3;
  expect_only(t, "s consistency", kRow - 1);
}

TEST(TrajectoryCheckViolations, CurvatureInconsistentWithOmegaOverV) {
  Trajectory t = arc();
  t.samples[kRow].kappa_per_m *= 1.1;
  expect_only(t, "kappa consistency", kRow);
}

TEST(TrajectoryCheckViolations, HelpersReportTheFailure) {
  Trajectory t = arc();
  t.samples[kRow].theta_rad += 0.1;
  const ::testing::AssertionResult consistent = testing::KinematicallyConsistent(t, kLimits);
  EXPECT_FALSE(consistent);
  EXPECT_NE(std::string(consistent.message()).find("theta consistency"), std::string::npos) << consistent.message();
  EXPECT_TRUE(testing::TrajectoryWithinLimits(t, kLimits));  // limits alone are met
}

}  // namespace
}  // namespace huygens
