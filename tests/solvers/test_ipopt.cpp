// solve_nlp (the Ipopt adapter) on small NLPs with known optima, both Hessian modes, status mapping, and the
// derivative check.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>

#include "huygens/solvers/nlp.hpp"

namespace huygens::solvers {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Hock & Schittkowski problem 71: min x0 x3 (x0 + x1 + x2) + x2, x0 x1 x2 x3 >= 25, sum x_i^2 = 40, 1 <= x <= 5.
/// Optimum x* = (1, 4.74299963, 3.82114998, 1.37940829), f* = 17.0140173 (Hock & Schittkowski 1981).
class Hs071 : public NlpProblem {
 public:
  int variable_count() const override { return 4; }
  int constraint_count() const override { return 2; }
  void bounds(std::vector<double>* xl, std::vector<double>* xu, std::vector<double>* gl,
              std::vector<double>* gu) const override {
    *xl = {1, 1, 1, 1};
    *xu = {5, 5, 5, 5};
    *gl = {25, 40};
    *gu = {kInf, 40};
  }
  std::vector<double> start() const override { return {1, 5, 5, 1}; }
  double objective(const double* x) const override { return x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2]; }
  void objective_gradient(const double* x, double* g) const override {
    g[0] = x[0] * x[3] + x[3] * (x[0] + x[1] + x[2]);
    g[1] = x[0] * x[3];
    g[2] = x[0] * x[3] + 1;
    g[3] = x[0] * (x[0] + x[1] + x[2]);
  }
  void constraints(const double* x, double* g) const override {
    g[0] = x[0] * x[1] * x[2] * x[3];
    g[1] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
  }
  std::vector<SparseIndex> jacobian_structure() const override {
    return {{0, 0}, {0, 1}, {0, 2}, {0, 3}, {1, 0}, {1, 1}, {1, 2}, {1, 3}};
  }
  void jacobian_values(const double* x, double* v) const override {
    v[0] = x[1] * x[2] * x[3];
    v[1] = x[0] * x[2] * x[3];
    v[2] = x[0] * x[1] * x[3];
    v[3] = x[0] * x[1] * x[2];
    for (int i = 0; i < 4; ++i) v[4 + i] = 2 * x[i];
  }
  bool has_hessian() const override { return true; }
  std::vector<SparseIndex> hessian_structure() const override {
    std::vector<SparseIndex> s;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c <= r; ++c) s.push_back({r, c});
    }
    return s;
  }
  void hessian_values(const double* x, double sf, const double* l, double* v) const override {
    // Order: (0,0) (1,0) (1,1) (2,0) (2,1) (2,2) (3,0) (3,1) (3,2) (3,3).
    v[0] = sf * 2 * x[3] + l[1] * 2;
    v[1] = sf * x[3] + l[0] * x[2] * x[3];
    v[2] = l[1] * 2;
    v[3] = sf * x[3] + l[0] * x[1] * x[3];
    v[4] = l[0] * x[0] * x[3];
    v[5] = l[1] * 2;
    v[6] = sf * (2 * x[0] + x[1] + x[2]) + l[0] * x[1] * x[2];
    v[7] = sf * x[0] + l[0] * x[0] * x[2];
    v[8] = sf * x[0] + l[0] * x[0] * x[1];
    v[9] = l[1] * 2;
  }
};

constexpr double kHs071Optimum = 17.014017145179164;
const double kHs071X[4] = {1.0, 4.7429996418092970, 3.8211499817883077, 1.3794082897556983};

TEST(Ipopt, SolvesHs071WithTheExactHessian) {
  const NlpResult r = solve_nlp(Hs071{});
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.ipopt_status, "Solve_Succeeded");
  // The active bound x0 >= 1 is approached from inside to O(mu) (bound_relax_factor 0), about 1e-8, which moves f
  // by df/dx0 (about 15) times that.
  EXPECT_NEAR(r.objective, kHs071Optimum, 1e-6);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.x[i], kHs071X[i], 1e-6) << i;
  EXPECT_GT(r.iterations, 0);
  EXPECT_EQ(r.multipliers.size(), 2u);
}

TEST(Ipopt, SolvesHs071WithLimitedMemoryBfgs) {
  NlpOptions o;
  o.hessian = HessianMode::kLimitedMemory;
  const NlpResult r = solve_nlp(Hs071{}, o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_NEAR(r.objective, kHs071Optimum, 1e-6);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.x[i], kHs071X[i], 1e-5) << i;
}

TEST(Ipopt, HardBoundsHoldAtTheSolution) {
  const NlpResult r = solve_nlp(Hs071{});
  ASSERT_TRUE(r.status.ok());
  for (double xi : r.x) {  // bound_relax_factor 0: x0 sits on its bound 1 and never below it
    EXPECT_GE(xi, 1.0);
    EXPECT_LE(xi, 5.0);
  }
}

TEST(Ipopt, IsDeterministic) {
  const NlpResult a = solve_nlp(Hs071{}), b = solve_nlp(Hs071{});
  ASSERT_EQ(a.x.size(), b.x.size());
  for (std::size_t i = 0; i < a.x.size(); ++i) EXPECT_EQ(a.x[i], b.x[i]);
  EXPECT_EQ(a.iterations, b.iterations);
}

TEST(Ipopt, IterationBudgetMapsToNotConverged) {
  NlpOptions o;
  o.max_iterations = 2;
  const NlpResult r = solve_nlp(Hs071{}, o);
  EXPECT_EQ(r.status.code, StatusCode::kNotConverged);
  EXPECT_EQ(r.termination, NlpTermination::kIterationLimit);
  EXPECT_FALSE(r.hit_deadline);
  EXPECT_EQ(r.ipopt_status, "Maximum_Iterations_Exceeded");
  EXPECT_EQ(r.x.size(), 4u);  // the last iterate is returned
}

/// x0 + x1 = 1 and x0 + x1 = 3 (two incompatible equalities).
class Infeasible : public NlpProblem {
 public:
  int variable_count() const override { return 2; }
  int constraint_count() const override { return 2; }
  void bounds(std::vector<double>* xl, std::vector<double>* xu, std::vector<double>* gl,
              std::vector<double>* gu) const override {
    *xl = {-10, -10};
    *xu = {10, 10};
    *gl = {1, 3};
    *gu = {1, 3};
  }
  std::vector<double> start() const override { return {0, 0}; }
  double objective(const double* x) const override { return x[0] * x[0] + x[1] * x[1]; }
  void objective_gradient(const double* x, double* g) const override {
    g[0] = 2 * x[0];
    g[1] = 2 * x[1];
  }
  void constraints(const double* x, double* g) const override {
    g[0] = x[0] + x[1];
    g[1] = x[0] + x[1];
  }
  std::vector<SparseIndex> jacobian_structure() const override { return {{0, 0}, {0, 1}, {1, 0}, {1, 1}}; }
  void jacobian_values(const double*, double* v) const override { v[0] = v[1] = v[2] = v[3] = 1; }
};

TEST(Ipopt, InfeasibleProblemIsNotOk) {
  NlpOptions o;
  o.hessian = HessianMode::kLimitedMemory;
  const NlpResult r = solve_nlp(Infeasible{}, o);
  EXPECT_FALSE(r.status.ok());
  EXPECT_NE(r.status.code, StatusCode::kOk);
  EXPECT_FALSE(r.status.message.empty());
  EXPECT_NE(r.termination, NlpTermination::kSolved);
  EXPECT_NE(r.termination, NlpTermination::kAcceptable);
}

/// Hs071 that sets a cancellation flag at its `stop_at`-th objective evaluation (a user pressing Ctrl-C mid-solve).
class Hs071CancelledMidSolve : public Hs071 {
 public:
  Hs071CancelledMidSolve(std::atomic<bool>* flag, int stop_at) : flag_(flag), stop_at_(stop_at) {}
  double objective(const double* x) const override {
    if (++evaluations_ == stop_at_) flag_->store(true);
    return Hs071::objective(x);
  }

 private:
  std::atomic<bool>* flag_;
  int stop_at_;
  mutable int evaluations_ = 0;
};

// The deadline is honoured inside a solve (the intermediate callback, every iteration), and an expired one runs no
// solve at all; both say so.
TEST(Ipopt, TheDeadlineStopsTheSolveAndSaysSo) {
  const NlpResult full = solve_nlp(Hs071{});
  ASSERT_EQ(full.termination, NlpTermination::kSolved);
  EXPECT_FALSE(full.hit_deadline);
  ASSERT_GT(full.iterations, 3);
  std::atomic<bool> cancel{false};
  NlpOptions o;
  o.deadline = Deadline::after(600.0, &cancel);
  const NlpResult cut = solve_nlp(Hs071CancelledMidSolve(&cancel, 3), o);
  EXPECT_EQ(cut.termination, NlpTermination::kDeadline);
  EXPECT_TRUE(cut.hit_deadline);
  EXPECT_EQ(cut.status.code, StatusCode::kNotConverged);
  EXPECT_EQ(cut.ipopt_status, "User_Requested_Stop");
  EXPECT_LT(cut.iterations, full.iterations);
  EXPECT_EQ(cut.x.size(), 4u);  // the last iterate is returned
  o.deadline = Deadline::after(0.0);
  const NlpResult none = solve_nlp(Hs071{}, o);
  EXPECT_EQ(none.termination, NlpTermination::kDeadline);
  EXPECT_TRUE(none.hit_deadline);
  EXPECT_EQ(none.iterations, 0);
  EXPECT_TRUE(none.x.empty());
}

/// Hs071 with every Hessian entry listed twice, its value split 1/4 + 3/4 between the two: solve_nlp sums repeats.
class Hs071RepeatedHessian : public Hs071 {
 public:
  std::vector<SparseIndex> hessian_structure() const override {
    std::vector<SparseIndex> s = Hs071::hessian_structure(), twice = s;
    twice.insert(twice.end(), s.rbegin(), s.rend());
    return twice;
  }
  void hessian_values(const double* x, double sf, const double* l, double* v) const override {
    const std::size_t n = Hs071::hessian_structure().size();
    std::vector<double> once(n);
    Hs071::hessian_values(x, sf, l, once.data());
    for (std::size_t i = 0; i < n; ++i) {
      v[i] = 0.25 * once[i];
      v[2 * n - 1 - i] = 0.75 * once[i];
    }
  }
};

TEST(Ipopt, RepeatedHessianEntriesAreSummed) {
  const NlpResult once = solve_nlp(Hs071{}), twice = solve_nlp(Hs071RepeatedHessian{});
  ASSERT_TRUE(twice.status.ok()) << twice.status.message;
  EXPECT_EQ(twice.iterations, once.iterations);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(twice.x[i], once.x[i], 1e-12) << i;
}

TEST(Ipopt, BadOptionsAndMissingHessianAreBadInput) {
  NlpOptions o;
  o.tolerance = -1;
  EXPECT_EQ(solve_nlp(Hs071{}, o).status.code, StatusCode::kBadInput);
  EXPECT_EQ(solve_nlp(Hs071{}, o).termination, NlpTermination::kInvalid);
  o = NlpOptions{};
  o.mu_init = 0.0;
  EXPECT_EQ(solve_nlp(Hs071{}, o).status.code, StatusCode::kBadInput);
  EXPECT_EQ(solve_nlp(Infeasible{}).status.code, StatusCode::kBadInput);  // exact Hessian asked, none given
}

TEST(DerivativeCheck, Hs071DerivativesMatchFiniteDifferences) {
  const std::vector<double> x = {1.3, 4.1, 3.2, 1.7};
  const DerivativeCheck c = check_derivatives(Hs071{}, x, 0.7, {0.3, -1.1});
  EXPECT_LT(c.gradient_error, 1e-7);
  EXPECT_LT(c.jacobian_error, 1e-7);
  EXPECT_LT(c.hessian_error, 1e-6);
}

/// HS071 with one wrong Jacobian entry and one wrong Hessian entry: the check must see both.
class Hs071Wrong : public Hs071 {
 public:
  void jacobian_values(const double* x, double* v) const override {
    Hs071::jacobian_values(x, v);
    v[5] *= 1.01;
  }
  void hessian_values(const double* x, double sf, const double* l, double* v) const override {
    Hs071::hessian_values(x, sf, l, v);
    v[4] += 0.01;
  }
};

TEST(DerivativeCheck, FindsAWrongEntry) {
  const std::vector<double> x = {1.3, 4.1, 3.2, 1.7};
  const DerivativeCheck c = check_derivatives(Hs071Wrong{}, x, 0.7, {0.3, -1.1});
  EXPECT_GT(c.jacobian_error, 1e-3);
  EXPECT_EQ(c.worst_jacobian_row, 1);
  EXPECT_EQ(c.worst_jacobian_col, 1);
  EXPECT_GT(c.hessian_error, 1e-3);
}

}  // namespace
}  // namespace huygens::solvers
