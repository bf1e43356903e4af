// identify()'s deadline (identify.hpp, "Deadline"): an expired or cancelled deadline returns at once with the
// deadline termination and nothing estimated; one that expires during the output-error fit stops Ceres at its next
// iteration, keeps the last iterate, and skips the covariance and the held-out fit; the report says so. No timed
// assertions: the budget is sized from the equation-error step measured just before (4 times it; the fit takes
// about 25 times it on this log), and every assertion holds wherever in the fit it expires.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>

#include "support/identify_cases.hpp"

namespace huygens {
namespace {

using testing::identify_options;
using testing::log_options;
using testing::wheel_robot;

void expect_nothing_estimated(const IdentifyReport& r) {
  EXPECT_EQ(r.status.code, StatusCode::kNotConverged);
  EXPECT_NE(r.status.message.find("deadline expired during the equation-error guess"), std::string::npos)
      << r.status.message;
  EXPECT_EQ(r.solver.termination, IdentifyTermination::kDeadline);
  EXPECT_TRUE(r.solver.hit_deadline);
  EXPECT_FALSE(r.solver.converged());
  EXPECT_TRUE(r.parameters.empty());
  EXPECT_TRUE(r.held_out.t_s.empty());
  EXPECT_TRUE(std::isnan(r.held_out.nrmse_speed_left));
  EXPECT_EQ(model_of(r.estimate), DynamicsModel::kWheels);
}

TEST(IdentifyDeadline, AnExpiredOrCancelledDeadlineReturnsAtOnceWithNothingEstimated) {
  WheelLog log;
  ASSERT_TRUE(simulate_log(wheel_robot(), log_options(1), &log).ok());
  IdentifyOptions o = identify_options(wheel_robot());
  o.deadline = Deadline::after(0.0);
  expect_nothing_estimated(identify(log, o));
  const std::atomic<bool> cancelled{true};
  o.deadline = Deadline::after(3600.0, &cancelled);
  expect_nothing_estimated(identify(log, o));
  o.model = DynamicsModel::kVoltage;  // fitted as the wheels model: the same outcome, reported in its names
  const IdentifyReport v = identify(log, o);
  EXPECT_EQ(v.solver.termination, IdentifyTermination::kDeadline);
  EXPECT_EQ(model_of(v.estimate), DynamicsModel::kVoltage);
}

TEST(IdentifyDeadline, ExpiringDuringTheFitKeepsTheLastIterateWithoutCovarianceOrHeldOutFit) {
  WheelLog log;  // 600 s at 100 Hz: 48,000 fitted rows, about 20 Ceres iterations of 0.3 s each here
  ASSERT_TRUE(simulate_log(wheel_robot(), log_options(4, 4096.0, 600.0), &log).ok());
  IdentifyOptions o = identify_options(wheel_robot());
  o.output_error = false;
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(identify(log, o).status.ok());  // the equation-error step alone
  const double guess_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  o.output_error = true;
  o.deadline = Deadline::after(4.0 * guess_s);
  const IdentifyReport r = identify(log, o);
  EXPECT_EQ(r.status.code, StatusCode::kNotConverged);
  EXPECT_NE(r.status.message.find("deadline expired during the output-error fit"), std::string::npos)
      << r.status.message;
  EXPECT_EQ(r.solver.termination, IdentifyTermination::kDeadline);
  EXPECT_TRUE(r.solver.hit_deadline);
  EXPECT_NE(r.solver.detail, "CONVERGENCE");  // Ceres itself was stopped (USER_SUCCESS or its time limit)
  EXPECT_LT(r.solver.iterations, o.max_iterations);
  EXPECT_FALSE(r.solver.covariance_computed);
  EXPECT_TRUE(r.held_out.t_s.empty());
  ASSERT_EQ(r.parameters.size(), 6u);
  for (const ParameterEstimate& p : r.parameters) {
    EXPECT_TRUE(std::isinf(p.std)) << p.key;
    EXPECT_FALSE(p.identifiable) << p.key;
  }
  EXPECT_LE(r.solver.final_cost, r.solver.initial_cost);  // the last iterate, not the initial guess
  std::string why;
  EXPECT_TRUE(is_valid(r.estimate, &why)) << why;
}

}  // namespace
}  // namespace huygens
