// Parameter vectors of the models (their ParamTables), the fit's layout of them, and the derivative filter of the
// equation-error step.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <variant>

#include "identify_internal.hpp"

namespace huygens {

std::vector<std::string> parameter_names(DynamicsModel model) {
  std::vector<std::string> names;
  std::visit(
      [&](const auto& m) {
        for (const auto& f : param_table(m).params) names.push_back(f.name);
      },
      make_dynamics(model));
  return names;
}

std::vector<double> parameter_values(const RobotDynamics& d) {
  return std::visit([](const auto& m) { return param_table(m).values(m); }, d);
}

namespace detail {

std::vector<double> FitLayout::to_z(const std::vector<double>& p) const {
  std::vector<double> z(lower.size());
  for (int i = 0; i < np(); ++i)
    if (z_index[i] >= 0) z[z_index[i]] = p[i];
  if (diagonal >= 0) {
    z[z_index[diagonal]] = p[diagonal] + p[off_diagonal];
    z[z_index[off_diagonal]] = p[diagonal] - p[off_diagonal];
  }
  return z;
}

std::vector<std::vector<double>> FitLayout::jacobian() const {
  std::vector<std::vector<double>> j(np(), std::vector<double>(nz(), 0.0));
  for (int i = 0; i < np(); ++i)
    if (z_index[i] >= 0) j[i][z_index[i]] = 1.0;
  if (diagonal >= 0) {
    const int plus = z_index[diagonal], minus = z_index[off_diagonal];
    j[diagonal][plus] = j[diagonal][minus] = 0.5, j[off_diagonal][plus] = 0.5, j[off_diagonal][minus] = -0.5;
  }
  return j;
}

std::vector<double> FitLayout::clamp(const std::vector<double>& p) const {
  std::vector<double> z = to_z(p), out(p.size());
  for (int i = 0; i < nz(); ++i) z[i] = std::max(z[i], lower[i]);
  to_p(z.data(), p, out.data());
  return out;
}

bool differentiate(const std::vector<double>& t, const std::vector<double>& phi, int half, std::vector<double>* speed,
                   std::vector<double>* accel, const Deadline& deadline) {
  const int n = static_cast<int>(t.size());
  const int w = std::min(half, (n - 1) / 2);
  speed->assign(n, 0.0);
  accel->assign(n, 0.0);
  const int degree = std::min(3, 2 * w);
  if (degree < 1) return true;
  Eigen::MatrixXd a(2 * w + 1, degree + 1);
  Eigen::VectorXd y(2 * w + 1);
  for (int k = 0; k < n; ++k) {
    if (k % kRowsPerDeadlineCheck == 0 && deadline.expired()) return false;
    const int lo = std::clamp(k - w, 0, n - 1 - 2 * w);
    const double scale = t[lo + 2 * w] - t[lo];  // conditioning: fit in tau = (t - t_k) / scale
    for (int j = 0; j <= 2 * w; ++j) {
      const double tau = (t[lo + j] - t[k]) / scale;
      double m = 1.0;
      for (int c = 0; c <= degree; ++c, m *= tau) a(j, c) = m;
      y(j) = phi[lo + j] - phi[k];
    }
    const Eigen::VectorXd c = a.colPivHouseholderQr().solve(y);
    (*speed)[k] = c(1) / scale;
    if (degree >= 2) (*accel)[k] = 2.0 * c(2) / (scale * scale);
  }
  return true;
}

bool differentiate_runs(const WheelLog& log, std::size_t n, bool right, int half, std::vector<double>* speed,
                        std::vector<double>* accel, const Deadline& deadline) {
  const std::vector<double>& phi = right ? log.phi_right_rad : log.phi_left_rad;
  speed->assign(n, 0.0);
  accel->assign(n, 0.0);
  std::vector<double> s, a;
  for (auto [begin, end] : log.runs()) {
    end = std::min(end, n);
    if (end <= begin) continue;
    if (!differentiate(std::vector<double>(log.t_s.begin() + begin, log.t_s.begin() + end),
                       std::vector<double>(phi.begin() + begin, phi.begin() + end), half, &s, &a, deadline))
      return false;
    std::copy(s.begin(), s.end(), speed->begin() + begin);
    std::copy(a.begin(), a.end(), accel->begin() + begin);
  }
  return true;
}

bool wheel_derivatives(const WheelLog& log, std::size_t n_fit, int half, const Deadline& deadline,
                       WheelDerivatives* out) {
  return differentiate_runs(log, n_fit, false, half, &out->speed_left, &out->accel_left, deadline) &&
         differentiate_runs(log, n_fit, true, half, &out->speed_right, &out->accel_right, deadline);
}

}  // namespace detail
}  // namespace huygens
