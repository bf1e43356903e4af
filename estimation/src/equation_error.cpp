// Equation-error least squares: the initial guess of the identification (identify.hpp, step 1).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "identify_internal.hpp"

namespace huygens::detail {
namespace {

constexpr double kMinInertia = 1e-6;  // [kg m^2] floor of H_i and of M's eigenvalues after clamping

/// Solves min |A x - y| with column scaling (the columns differ by orders of magnitude).
Eigen::VectorXd solve_scaled(const Eigen::MatrixXd& a, const Eigen::VectorXd& y) {
  Eigen::VectorXd s = a.colwise().norm().transpose();
  for (Eigen::Index i = 0; i < s.size(); ++i) s(i) = s(i) > 0.0 ? 1.0 / s(i) : 1.0;
  const Eigen::MatrixXd as = a * s.asDiagonal();
  return s.asDiagonal() * as.completeOrthogonalDecomposition().solve(y);
}

}  // namespace

RobotDynamics equation_error_fit(const WheelLog& log, std::size_t n_fit, const IdentifyOptions& o, double b1) {
  std::vector<double> wl, wr, al, ar;
  differentiate_runs(log, n_fit, false, o.filter_half_window, &wl, &al);
  differentiate_runs(log, n_fit, true, o.filter_half_window, &wr, &ar);
  const int edge = o.filter_half_window;  // rows whose filter window is shifted at a run's ends are left out
  std::vector<int> used;
  for (auto [begin, end] : log.runs())
    for (std::size_t k = begin + edge; k + edge < std::min(end, n_fit); ++k) used.push_back(static_cast<int>(k));
  const int rows = static_cast<int>(used.size());
  auto tau = [&](const std::vector<double>& v, int k) { return 0.5 * (v[k - 1] + v[k]); };  // centred ZOH torque
  const double eps = o.coulomb_width_radps;
  std::vector<double> p;
  if (o.model == DynamicsModel::kWheels) {
    for (int side = 0; side < 2; ++side) {
      const std::vector<double>& w = side ? wr : wl;
      const std::vector<double>& a = side ? ar : al;
      const std::vector<double>& u = side ? log.tau_right_Nm : log.tau_left_Nm;
      Eigen::MatrixXd m(rows, 3);
      Eigen::VectorXd y(rows);
      for (int i = 0; i < rows; ++i) {
        const int k = used[i];
        m.row(i) << a[k], w[k], coulomb_sign(w[k], eps);
        y(i) = tau(u, k);
      }
      const Eigen::VectorXd x = solve_scaled(m, y);
      p.insert(p.end(), {std::max(x(0), kMinInertia), std::max(x(1), 0.0), std::max(x(2), 0.0)});
    }
    return to_dynamics(o.model, p, o.geometry);
  }
  // Unicycle, eq. (1): columns (m11, m12, c, d11, d22, a1, a2, b2); b1's contribution moved to the left side.
  const double r = o.geometry.wheel_radius_m, b = 0.5 * o.geometry.track_width_m;
  Eigen::MatrixXd m(2 * rows, 8);
  Eigen::VectorXd y(2 * rows);
  for (int i = 0; i < rows; ++i) {
    const int k = used[i];
    const double psi = r / (2.0 * b) * (wr[k] - wl[k]), v = 0.5 * r * (wr[k] + wl[k]);
    const double sv = coulomb_sign(wr[k] + wl[k], 2.0 * eps), sw = coulomb_sign(wr[k] - wl[k], 2.0 * eps);
    const double h = 0.5 * r, g = r / (2.0 * b);
    m.row(2 * i) << ar[k], al[k], psi * wl[k], wr[k], 0.0, h * sv, g * sw, g * psi;
    y(2 * i) = tau(log.tau_right_Nm, k) - h * b1 * v;
    m.row(2 * i + 1) << al[k], ar[k], -psi * wr[k], 0.0, wl[k], h * sv, -g * sw, -g * psi;
    y(2 * i + 1) = tau(log.tau_left_Nm, k) - h * b1 * v;
  }
  const Eigen::VectorXd x = solve_scaled(m, y);
  double lp = x(0) + x(1), lm = x(0) - x(1);  // M's eigenvalues, clamped positive
  lp = std::max(lp, kMinInertia);
  lm = std::max(lm, kMinInertia);
  p = {0.5 * (lp + lm),     0.5 * (lp - lm),    x(2), std::max(x(3), 0.0), std::max(x(4), 0.0), std::max(x(5), 0.0), b1,
       std::max(x(6), 0.0), std::max(x(7), 0.0)};
  return to_dynamics(o.model, p, o.geometry);
}

}  // namespace huygens::detail
