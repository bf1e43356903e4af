// The NLopt adapter: finds bounded minima, respects bounds and budgets, rejects bad options.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "huygens/solvers/bounded_minimize.hpp"

namespace huygens::solvers {
namespace {

double rosenbrock(const std::vector<double>& x) {
  return 100 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1 - x[0], 2);
}

TEST(BoundedMinimize, FindsTheRosenbrockMinimumWithEitherAlgorithm) {
  for (const char* algorithm : {"sbplx", "bobyqa"}) {
    BoundedMinimizeOptions o;
    o.x0 = {-1.2, 1.0};
    o.lower = {-2.0, -2.0};
    o.upper = {2.0, 2.0};
    o.algorithm = algorithm;
    o.max_evaluations = 5000;
    o.xtol_rel = 1e-10;
    const BoundedMinimizeResult r = minimize_bounded(rosenbrock, o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_NEAR(r.x[0], 1.0, 1e-4) << algorithm;
    EXPECT_NEAR(r.x[1], 1.0, 1e-4) << algorithm;
    EXPECT_LT(r.value, 1e-8);
    EXPECT_GT(r.evaluations, 0);
  }
}

TEST(BoundedMinimize, StaysInsideTheBoxAndReportsTheEvaluationBudget) {
  BoundedMinimizeOptions o;
  o.x0 = {0.5};
  o.lower = {0.0};
  o.upper = {1.0};
  o.max_evaluations = 30;
  int calls = 0;
  const BoundedMinimizeResult r = minimize_bounded(
      [&](const std::vector<double>& x) {
        ++calls;
        EXPECT_GE(x[0], 0.0);
        EXPECT_LE(x[0], 1.0);
        return -x[0];  // minimum on the upper bound
      },
      o);
  EXPECT_NEAR(r.x[0], 1.0, 1e-3);
  EXPECT_LE(r.evaluations, 30);
  EXPECT_EQ(calls, r.evaluations);
}

// The deadline is polled before every evaluation: cancelled during the 5th, the search makes no 6th and says why.
TEST(BoundedMinimize, StopsAtTheDeadlineWithTheBestPointSoFar) {
  std::atomic<bool> cancel{false};
  BoundedMinimizeOptions o;
  o.x0 = {-1.2, 1.0};
  o.lower = {-2.0, -2.0};
  o.upper = {2.0, 2.0};
  o.max_evaluations = 5000;
  o.deadline = Deadline::after(std::numeric_limits<double>::infinity(), &cancel);
  int calls = 0;
  double best = std::numeric_limits<double>::infinity();
  const BoundedMinimizeResult r = minimize_bounded(
      [&](const std::vector<double>& x) {
        if (++calls == 5) cancel = true;
        best = std::min(best, rosenbrock(x));
        return rosenbrock(x);
      },
      o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_TRUE(r.hit_deadline);
  EXPECT_FALSE(r.hit_evaluation_budget);
  EXPECT_EQ(calls, 5);
  EXPECT_EQ(r.evaluations, 5);
  EXPECT_EQ(r.value, best);
  EXPECT_EQ(r.termination, "deadline reached");
}

TEST(BoundedMinimize, RejectsBadOptionsWithAMessage) {
  BoundedMinimizeOptions o;
  o.x0 = {3.0};
  o.lower = {0.0};
  o.upper = {1.0};
  const BoundedMinimizeResult r = minimize_bounded([](const std::vector<double>&) { return 0.0; }, o);
  EXPECT_EQ(r.status.code, StatusCode::kBadInput);
  EXPECT_NE(r.status.message.find("start 3"), std::string::npos) << r.status.message;
}

}  // namespace
}  // namespace huygens::solvers
