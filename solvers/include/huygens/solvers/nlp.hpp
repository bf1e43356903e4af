#pragma once
// A robot-free description of a smooth nonlinear program (NLP) and its solution by Ipopt (Wächter & Biegler,
// "On the implementation of an interior-point filter line-search algorithm for large-scale nonlinear
// programming", Math. Programming 106 (2006) 25-57). Ipopt's headers stay inside solvers/src/ipopt_solve.cpp.
//
//   minimise f(x)   subject to   x_l <= x <= x_u,   g_l <= g(x) <= g_u
//
// with sparse first derivatives (the Jacobian of g as (row, col) triplets) and, optionally, the exact Hessian of
// the Lagrangian  sigma_f * grad^2 f(x) + sum_i lambda_i grad^2 g_i(x)  (lower triangle as triplets). Without it,
// Ipopt approximates the Hessian by limited-memory BFGS (NlpOptions::hessian = kLimitedMemory).
// An equality constraint has g_l = g_u; an infinite bound is +-infinity (mapped to Ipopt's +-1e19).
#include <string>
#include <utility>
#include <vector>

#include "huygens/model/deadline.hpp"
#include "huygens/model/status.hpp"

namespace huygens::solvers {

/// A triplet's position: (row, col). For the Hessian, row >= col (lower triangle).
using SparseIndex = std::pair<int, int>;

class NlpProblem {
 public:
  virtual ~NlpProblem() = default;
  virtual int variable_count() const = 0;
  virtual int constraint_count() const = 0;
  /// Bounds, sized variable_count() (x) and constraint_count() (g); +-infinity where unbounded.
  virtual void bounds(std::vector<double>* x_lower, std::vector<double>* x_upper, std::vector<double>* g_lower,
                      std::vector<double>* g_upper) const = 0;
  /// Start point, sized variable_count().
  virtual std::vector<double> start() const = 0;

  virtual double objective(const double* x) const = 0;
  virtual void objective_gradient(const double* x, double* gradient) const = 0;
  virtual void constraints(const double* x, double* g) const = 0;
  /// Structure of the constraint Jacobian: one (constraint, variable) pair per stored value; fixed for the problem.
  virtual std::vector<SparseIndex> jacobian_structure() const = 0;
  /// Values in the order of jacobian_structure().
  virtual void jacobian_values(const double* x, double* values) const = 0;

  /// True when hessian_structure()/hessian_values() give the exact Hessian of the Lagrangian.
  virtual bool has_hessian() const { return false; }
  /// Lower triangle (row >= col) of the Hessian of the Lagrangian; entries may repeat (they are summed, by
  /// solve_nlp before Ipopt sees them: the linear solver gets each distinct entry once).
  virtual std::vector<SparseIndex> hessian_structure() const { return {}; }
  /// sigma_f * grad^2 f + sum_i lambda[i] grad^2 g_i, in the order of hessian_structure().
  virtual void hessian_values(const double* /*x*/, double /*sigma_f*/, const double* /*lambda*/,
                              double* /*values*/) const {}
};

enum class HessianMode {
  kExact,          ///< the problem's hessian_values() (requires has_hessian())
  kLimitedMemory,  ///< Ipopt's L-BFGS approximation ("hessian_approximation limited-memory")
};

struct NlpOptions {
  int max_iterations = 3000;  ///< Ipopt max_iter, >= 0
  /// The wall-clock budget: Ipopt stops at the first iteration that finds it expired (an intermediate callback;
  /// termination kDeadline). Already expired: no solve at all. Default: never expires.
  Deadline deadline;
  double max_cpu_time_s = 1e6;         ///< Ipopt max_cpu_time [s], > 0: a backstop in CPU time (also kDeadline)
  double tolerance = 1e-8;             ///< Ipopt tol (scaled KKT error), > 0
  double constraint_tolerance = 1e-9;  ///< Ipopt constr_viol_tol (absolute), > 0
  HessianMode hessian = HessianMode::kExact;
  int print_level = 0;  ///< Ipopt print_level, 0 (quiet) .. 12
  /// Keep the iterates inside the bounds as given (Ipopt bound_relax_factor 0): hard bounds stay hard.
  bool exact_bounds = true;
  /// Ipopt mu_init, the first barrier parameter, > 0 (Ipopt's default 0.1). A start near an optimum (a warm start)
  /// converges in fewer iterations from a smaller one.
  double mu_init = 0.1;

  bool IsValid(std::string* error) const;
};

/// How a solve ended: Ipopt's ApplicationReturnStatus, grouped (solve_nlp maps every one of them).
enum class NlpTermination {
  kSolved,          ///< Solve_Succeeded: converged to the tolerances
  kAcceptable,      ///< Solved_To_Acceptable_Level: converged to Ipopt's looser "acceptable" level (status ok)
  kDeadline,        ///< the deadline expired (User_Requested_Stop from the callback, Maximum_CpuTime_Exceeded)
  kIterationLimit,  ///< Maximum_Iterations_Exceeded
  kInfeasible,      ///< Infeasible_Problem_Detected: locally infeasible
  kFailed,          ///< any other stop: restoration failed, diverging iterates, step too small, errors, ...
  kInvalid,         ///< the options or the problem were refused (before or by Ipopt)
};
/// "solved", "acceptable", "deadline", "iteration_limit", "infeasible", "failed", "invalid".
const char* nlp_termination_name(NlpTermination termination);

struct NlpResult {
  Status status;  ///< ok for kSolved and kAcceptable; kNoSolution for kInfeasible; kBadInput for kInvalid;
                  ///< kNotConverged otherwise
  NlpTermination termination = NlpTermination::kInvalid;
  bool hit_deadline = false;        ///< the solve stopped on its deadline (termination kDeadline)
  std::vector<double> x;            ///< the last iterate (the solution when ok)
  std::vector<double> multipliers;  ///< lambda, one per constraint
  double objective = 0.0;
  int iterations = 0;
  double seconds = 0.0;      ///< wall-clock time of the solve
  std::string ipopt_status;  ///< Ipopt's return status, in words ("Solve_Succeeded", ...)
};

/// Solves the problem with Ipopt (MUMPS linear solver). Deterministic: same problem, same options, same result.
NlpResult solve_nlp(const NlpProblem& problem, const NlpOptions& options = {});

/// Largest discrepancies between the problem's derivatives and central finite differences at x, each relative:
/// |exact - fd| / max(1, |fd|).
struct DerivativeCheck {
  double gradient_error = 0.0;
  double jacobian_error = 0.0;  ///< over every entry, in the structure or not (an entry missing from the
                                ///< structure counts with exact = 0)
  double hessian_error = 0.0;   ///< Hessian of the Lagrangian at (sigma_f, lambda), against differences of the
                                ///< exact gradient and Jacobian; 0 when the problem has none
  int worst_jacobian_row = -1, worst_jacobian_col = -1;
};

/// Central differences with step `step` (relative to max(1, |x_j|)); lambda sized constraint_count().
DerivativeCheck check_derivatives(const NlpProblem& problem, const std::vector<double>& x, double sigma_f,
                                  const std::vector<double>& lambda, double step = 1e-6);

}  // namespace huygens::solvers
