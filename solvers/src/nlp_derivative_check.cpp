// check_derivatives(): central finite differences of an NlpProblem's objective and constraints (first derivatives)
// and of its exact gradient and Jacobian (the Hessian of the Lagrangian), compared entry by entry.
#include <algorithm>
#include <cmath>

#include "huygens/solvers/nlp.hpp"

namespace huygens::solvers {
namespace {

double rel_error(double exact, double fd) { return std::abs(exact - fd) / std::max(1.0, std::abs(fd)); }

/// Dense Jacobian (m x n, row-major) from the sparse values; repeated entries are summed.
std::vector<double> dense_jacobian(const NlpProblem& p, const std::vector<double>& x) {
  const int n = p.variable_count(), m = p.constraint_count();
  const std::vector<SparseIndex> s = p.jacobian_structure();
  std::vector<double> values(s.size()), dense(static_cast<std::size_t>(m) * n, 0.0);
  p.jacobian_values(x.data(), values.data());
  for (std::size_t k = 0; k < s.size(); ++k) dense[static_cast<std::size_t>(s[k].first) * n + s[k].second] += values[k];
  return dense;
}

/// Gradient of the Lagrangian sigma_f f + lambda^T g at x (exact first derivatives).
std::vector<double> lagrangian_gradient(const NlpProblem& p, const std::vector<double>& x, double sigma_f,
                                        const std::vector<double>& lambda) {
  const int n = p.variable_count(), m = p.constraint_count();
  std::vector<double> grad(n);
  p.objective_gradient(x.data(), grad.data());
  for (double& g : grad) g *= sigma_f;
  const std::vector<double> jac = dense_jacobian(p, x);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j) grad[j] += lambda[i] * jac[static_cast<std::size_t>(i) * n + j];
  }
  return grad;
}

}  // namespace

DerivativeCheck check_derivatives(const NlpProblem& p, const std::vector<double>& x, double sigma_f,
                                  const std::vector<double>& lambda, double step) {
  DerivativeCheck out;
  const int n = p.variable_count(), m = p.constraint_count();
  std::vector<double> grad(n);
  p.objective_gradient(x.data(), grad.data());
  const std::vector<double> jac = dense_jacobian(p, x);
  std::vector<double> gp(m), gm(m);
  for (int j = 0; j < n; ++j) {
    const double h = step * std::max(1.0, std::abs(x[j]));
    std::vector<double> xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    out.gradient_error =
        std::max(out.gradient_error, rel_error(grad[j], (p.objective(xp.data()) - p.objective(xm.data())) / (2 * h)));
    p.constraints(xp.data(), gp.data());
    p.constraints(xm.data(), gm.data());
    for (int i = 0; i < m; ++i) {
      const double e = rel_error(jac[static_cast<std::size_t>(i) * n + j], (gp[i] - gm[i]) / (2 * h));
      if (e > out.jacobian_error) {
        out.jacobian_error = e;
        out.worst_jacobian_row = i;
        out.worst_jacobian_col = j;
      }
    }
  }
  if (!p.has_hessian()) return out;
  const std::vector<SparseIndex> s = p.hessian_structure();
  std::vector<double> values(s.size()), hess(static_cast<std::size_t>(n) * n, 0.0);
  p.hessian_values(x.data(), sigma_f, lambda.data(), values.data());
  for (std::size_t k = 0; k < s.size(); ++k) {
    hess[static_cast<std::size_t>(s[k].first) * n + s[k].second] += values[k];
    if (s[k].first != s[k].second) hess[static_cast<std::size_t>(s[k].second) * n + s[k].first] += values[k];
  }
  for (int j = 0; j < n; ++j) {
    const double h = step * std::max(1.0, std::abs(x[j]));
    std::vector<double> xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    const std::vector<double> lp = lagrangian_gradient(p, xp, sigma_f, lambda),
                              lm = lagrangian_gradient(p, xm, sigma_f, lambda);
    for (int i = 0; i < n; ++i) {
      out.hessian_error =
          std::max(out.hessian_error, rel_error(hess[static_cast<std::size_t>(i) * n + j], (lp[i] - lm[i]) / (2 * h)));
    }
  }
  return out;
}

}  // namespace huygens::solvers
