// Equation-error least squares: the initial guess of the identification (identify.hpp, step 1).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "identify_internal.hpp"

namespace huygens::detail {
namespace {

/// Solves min |A x - y| with column scaling (the columns differ by orders of magnitude).
Eigen::VectorXd solve_scaled(const Eigen::MatrixXd& a, const Eigen::VectorXd& y) {
  Eigen::VectorXd s = a.colwise().norm().transpose();
  for (Eigen::Index i = 0; i < s.size(); ++i) s(i) = s(i) > 0.0 ? 1.0 / s(i) : 1.0;
  const Eigen::MatrixXd as = a * s.asDiagonal();
  return s.asDiagonal() * as.completeOrthogonalDecomposition().solve(y);
}

/// The rows the regression uses and the input paired with the derivatives at t_k (identify.hpp, "Inter-sample
/// behaviour"): zoh the centred held input (u_{k-1} + u_k) / 2, foh the sample u_k.
struct Rows {
  std::vector<int> used;  ///< rows whose filter window is not shifted at a run's ends
  InputHold hold = InputHold::kZeroOrder;
  double tau(const std::vector<double>& v, int k) const {
    return hold == InputHold::kZeroOrder ? 0.5 * (v[k - 1] + v[k]) : v[k];
  }
};

Rows regression_rows(const WheelLog& log, std::size_t n_fit, int edge, InputHold hold) {
  Rows r;
  r.hold = hold;
  for (auto [begin, end] : log.runs())
    for (std::size_t k = begin + edge; k + edge < std::min(end, n_fit); ++k) r.used.push_back(static_cast<int>(k));
  return r;
}

/// One wheel's filtered speed and acceleration and its input (side 0 left, 1 right).
struct WheelColumns {
  const std::vector<double>&w, &a, &u;
};
WheelColumns columns(const WheelLog& log, const WheelDerivatives& d, int side) {
  return {side ? d.speed_right : d.speed_left, side ? d.accel_right : d.accel_left,
          side ? log.tau_right_Nm : log.tau_left_Nm};
}

/// eq. (6) per wheel, separately: columns (H, b, c) of each side; nothing is held. Not clamped.
WheelDynamics regress(const WheelDynamics&, const WheelLog& log, const Rows& rows, const WheelDerivatives& d,
                      const IdentifyOptions& o) {
  const int n = static_cast<int>(rows.used.size());
  WheelDynamics out;
  for (int side = 0; side < 2; ++side) {
    const WheelColumns c = columns(log, d, side);
    const std::vector<double>&w = c.w, &a = c.a, &u = c.u;
    Eigen::MatrixXd m(n, 3);
    Eigen::VectorXd y(n);
    for (int i = 0; i < n; ++i) {
      const int k = rows.used[i];
      m.row(i) << a[k], w[k], coulomb_sign(w[k], o.coulomb_width_radps);
      y(i) = rows.tau(u, k);
    }
    const Eigen::VectorXd x = solve_scaled(m, y);
    (side ? out.right : out.left) = {x(0), x(1), x(2)};
  }
  return out;
}

/// eq. (1): columns (m11, m12, c, d11, d22, a1, a2, b2); the held b1's contribution is moved to the left side.
/// Not clamped.
UnicycleDynamics regress(const UnicycleDynamics& held, const WheelLog& log, const Rows& rows, const WheelDerivatives& d,
                         const IdentifyOptions& o) {
  const double b1 = held.friction.b1_Nspm;
  const double r = o.geometry.wheel_radius_m, b = 0.5 * o.geometry.track_width_m, eps = o.coulomb_width_radps;
  const std::vector<double>&wl = d.speed_left, &wr = d.speed_right, &al = d.accel_left, &ar = d.accel_right;
  const int n = static_cast<int>(rows.used.size());
  Eigen::MatrixXd m(2 * n, 8);
  Eigen::VectorXd y(2 * n);
  for (int i = 0; i < n; ++i) {
    const int k = rows.used[i];
    const double psi = r / (2.0 * b) * (wr[k] - wl[k]), v = 0.5 * r * (wr[k] + wl[k]);
    const double sv = coulomb_sign(wr[k] + wl[k], 2.0 * eps), sw = coulomb_sign(wr[k] - wl[k], 2.0 * eps);
    const double h = 0.5 * r, g = r / (2.0 * b);
    m.row(2 * i) << ar[k], al[k], psi * wl[k], wr[k], 0.0, h * sv, g * sw, g * psi;
    y(2 * i) = rows.tau(log.tau_right_Nm, k) - h * b1 * v;
    m.row(2 * i + 1) << al[k], ar[k], -psi * wr[k], 0.0, wl[k], h * sv, -g * sw, -g * psi;
    y(2 * i + 1) = rows.tau(log.tau_left_Nm, k) - h * b1 * v;
  }
  const Eigen::VectorXd x = solve_scaled(m, y);
  UnicycleDynamics u = held;
  u.m11_kgm2 = x(0), u.m12_kgm2 = x(1), u.coriolis_kgm2 = x(2), u.d11_Nms = x(3), u.d22_Nms = x(4);
  u.friction = {x(5), b1, x(6), x(7)};
  return u;
}

}  // namespace

template <typename Model>
Model equation_error_fit(const WheelLog& log, std::size_t n_fit, const WheelDerivatives& d, const IdentifyOptions& o,
                         const Model& held) {
  const ParamTable<Model>& table = param_table<Model>();
  const Rows rows = regression_rows(log, n_fit, o.filter_half_window, o.input_hold);
  const std::vector<double> p = table.values(regress(held, log, rows, d, o));
  return to_model<Model>(make_fit_layout(table).clamp(p), o.geometry);
}

std::array<double, 2> per_wheel_inertias(const WheelLog& log, std::size_t n_fit, const WheelDerivatives& d,
                                         const IdentifyOptions& o) {
  const WheelDynamics w =
      regress(WheelDynamics{}, log, regression_rows(log, n_fit, o.filter_half_window, o.input_hold), d, o);
  return {w.left.inertia_kgm2, w.right.inertia_kgm2};
}

std::array<InputShift, 2> input_shifts(const WheelLog& log, std::size_t n_fit, const WheelDerivatives& d,
                                       const IdentifyOptions& o) {
  const Rows rows = regression_rows(log, n_fit, o.filter_half_window, o.input_hold);
  const int n = static_cast<int>(rows.used.size());
  std::array<InputShift, 2> out{};
  double dt = 0.0;
  for (int k : rows.used) dt += 0.5 * (log.t_s[k + 1] - log.t_s[k - 1]);
  dt /= std::max(1, n);
  for (int side = 0; side < 2 && n > 8; ++side) {
    const WheelColumns c = columns(log, d, side), other = columns(log, d, 1 - side);  // other: coupled models
    const std::vector<double>&w = c.w, &a = c.a, &u = c.u, &wo = other.w, &ao = other.a;
    Eigen::MatrixXd m(n, 6);
    Eigen::VectorXd y(n);
    for (int i = 0; i < n; ++i) {
      const int k = rows.used[i];
      // The central difference of the paired input sequence (Rows::tau): symmetric about t_k for zoh too (a
      // difference of the samples themselves would put a held torque step half a sample early).
      const double du = (rows.tau(u, k + 1) - rows.tau(u, k - 1)) / (log.t_s[k + 1] - log.t_s[k - 1]);
      m.row(i) << a[k], w[k], coulomb_sign(w[k], o.coulomb_width_radps), ao[k], wo[k], du;
      y(i) = rows.tau(u, k);
    }
    Eigen::VectorXd scale = m.colwise().norm().transpose();
    for (Eigen::Index i = 0; i < scale.size(); ++i) scale(i) = scale(i) > 0.0 ? 1.0 / scale(i) : 1.0;
    const Eigen::MatrixXd ms = m * scale.asDiagonal();
    const Eigen::MatrixXd normal = ms.transpose() * ms;
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(normal);
    const Eigen::VectorXd x = ldlt.solve(ms.transpose() * y);
    const double rss = (ms * x - y).squaredNorm() / std::max(1, n - 6);
    const Eigen::MatrixXd cov = ldlt.solve(Eigen::MatrixXd::Identity(6, 6)) * rss;
    out[side].shift_samples = x(5) * scale(5) / dt;
    out[side].std_samples = std::sqrt(std::max(0.0, cov(5, 5))) * scale(5) / dt;
  }
  return out;
}

template WheelDynamics equation_error_fit(const WheelLog&, std::size_t, const WheelDerivatives&, const IdentifyOptions&,
                                          const WheelDynamics&);
template UnicycleDynamics equation_error_fit(const WheelLog&, std::size_t, const WheelDerivatives&,
                                             const IdentifyOptions&, const UnicycleDynamics&);

}  // namespace huygens::detail
