#pragma once
// Internals of identify.cpp shared by its translation units (not installed).
#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <vector>

#include "huygens/estimation/identify.hpp"

namespace huygens::detail {

/// Rows of the derivative filter between two deadline checks.
inline constexpr std::size_t kRowsPerDeadlineCheck = 4096;

/// Speeds and accelerations of the angles by a centred local cubic fit over +-half samples (zero-phase; at the
/// ends the window is shifted inside the log). Works on non-uniform timestamps. False (outputs incomplete) when
/// `deadline` expired on the way.
bool differentiate(const std::vector<double>& t, const std::vector<double>& phi, int half, std::vector<double>* speed,
                   std::vector<double>* accel, const Deadline& deadline = Deadline());

/// differentiate() on each recording of `log` (WheelLog::runs) over rows [0, n): no window crosses a run start.
bool differentiate_runs(const WheelLog& log, std::size_t n, bool right, int half, std::vector<double>* speed,
                        std::vector<double>* accel, const Deadline& deadline = Deadline());

/// Both wheels' filtered speeds and accelerations on rows [0, n_fit): computed once, used by the equation-error guess
/// and for the segments' initial speeds of the output-error fit.
struct WheelDerivatives {
  std::vector<double> speed_left, speed_right, accel_left, accel_right;
};
/// False when the deadline expired before both wheels were done.
bool wheel_derivatives(const WheelLog& log, std::size_t n_fit, int half, const Deadline& deadline,
                       WheelDerivatives* out);

/// How the fit's optimised vector z maps to a model's parameters p in table order (identify.hpp, "Parameters"):
/// z holds the free (not held) parameters in table order; the two slots of a definite pair (d, o) hold its
/// eigenvalues d + o and d - o. Built from the table by make_fit_layout.
struct FitLayout {
  std::vector<int> z_index;              ///< per parameter: its slot in z, -1 when held
  std::vector<double> lower;             ///< per slot of z: kPositiveFloor, 0 or -infinity (none)
  int diagonal = -1, off_diagonal = -1;  ///< the definite pair's parameters, -1 without one

  int nz() const { return static_cast<int>(lower.size()); }
  int np() const { return static_cast<int>(z_index.size()); }
  std::vector<double> to_z(const std::vector<double>& p) const;
  /// p from z; the held parameters from p0.
  template <typename T>
  void to_p(const T* z, const std::vector<double>& p0, T* p) const {
    for (int i = 0; i < np(); ++i) p[i] = z_index[i] < 0 ? T(p0[i]) : z[z_index[i]];
    if (diagonal < 0) return;
    const T& plus = z[z_index[diagonal]];
    const T& minus = z[z_index[off_diagonal]];
    p[diagonal] = 0.5 * (plus + minus);  // m11 from M's eigenvalues lambda_+- = m11 +- m12
    p[off_diagonal] = 0.5 * (plus - minus);
  }
  /// dp/dz, np x nz (held rows zero).
  std::vector<std::vector<double>> jacobian() const;
  /// p with its free parameters projected on their bounds through z (max(z, lower)); held ones unchanged.
  std::vector<double> clamp(const std::vector<double>& p) const;
};

template <typename Model>
FitLayout make_fit_layout(const ParamTable<Model>& table) {
  FitLayout l;
  for (const ParamField<Model>& f : table.params) {
    if (f.held) {
      l.z_index.push_back(-1);
      continue;
    }
    l.z_index.push_back(l.nz());
    l.lower.push_back(f.bound == ParamBound::kPositive      ? kPositiveFloor
                      : f.bound == ParamBound::kNonNegative ? 0.0
                                                            : -std::numeric_limits<double>::infinity());
  }
  if (table.definite) {
    l.diagonal = table.definite->diagonal;
    l.off_diagonal = table.definite->off_diagonal;
    l.lower[l.z_index[l.diagonal]] = l.lower[l.z_index[l.off_diagonal]] = kPositiveFloor;
  }
  return l;
}

/// The acceleration template of each model fitted by output error, on p in its table order (wheel_dynamics.hpp);
/// r and b the unicycle's geometry. The voltage model is fitted as WheelDynamics (identify.cpp).
template <typename Model>
struct FitModel;
template <>
struct FitModel<WheelDynamics> {
  template <typename T>
  static void accelerations(const T* p, const T* w, const T* tau, double /*r*/, double /*b*/, double width, T* dw) {
    wheel_accelerations(p, w, tau, width, dw);
  }
};
template <>
struct FitModel<UnicycleDynamics> {
  template <typename T>
  static void accelerations(const T* p, const T* w, const T* tau, double r, double b, double width, T* dw) {
    unicycle_accelerations(p, w, tau, r, b, width, dw);
  }
};

/// What integrate_interval needs besides the parameters: the unicycle's geometry (r, b), the Coulomb smoothing
/// width, the RK4 steps per logged interval and the inter-sample behaviour of the inputs.
struct IntervalModel {
  double r = 0.0, b = 0.0, width = 0.0;
  int substeps = 1;
  InputHold hold = InputHold::kZeroOrder;

  static IntervalModel of(const IdentifyOptions& o) {
    return {o.geometry.wheel_radius_m, 0.5 * o.geometry.track_width_m, o.coulomb_width_radps, o.substeps, o.input_hold};
  }
};

/// Integrates the fit's model (parameters p, table order) over the logged interval [t_k, t_{k+1}) of `log` in
/// m.substeps classical RK4 steps (identify.hpp, "Inter-sample behaviour"): zoh holds the inputs of row k
/// (rk4_step, as plant.hpp's step_plant); foh evaluates them, linear between rows k and k + 1, at each RK4 stage's
/// own time (stages at 0, h/2, h/2, h of each step).
template <typename Model, typename T>
void integrate_interval(const T* p, T* x, const WheelLog& log, std::size_t k, const IntervalModel& m) {
  const double h = (log.t_s[k + 1] - log.t_s[k]) / m.substeps;
  if (m.hold == InputHold::kZeroOrder) {
    const T tau[2] = {T(log.tau_left_Nm[k]), T(log.tau_right_Nm[k])};
    auto accel = [&](const T* w, T* dw) { FitModel<Model>::accelerations(p, w, tau, m.r, m.b, m.width, dw); };
    for (int i = 0; i < m.substeps; ++i) rk4_step(accel, x, h);
    return;
  }
  const double du[2] = {log.tau_left_Nm[k + 1] - log.tau_left_Nm[k], log.tau_right_Nm[k + 1] - log.tau_right_Nm[k]};
  const double c[4] = {0.0, 0.5, 0.5, 1.0};
  for (int i = 0; i < m.substeps; ++i) {
    T ks[4][4];
    T xs[4];
    for (int st = 0; st < 4; ++st) {
      for (int j = 0; j < 4; ++j) xs[j] = st == 0 ? x[j] : x[j] + (c[st] * h) * ks[st - 1][j];
      const double s = (i + c[st]) / m.substeps;  // fraction of the logged interval
      const T tau[2] = {T(log.tau_left_Nm[k] + s * du[0]), T(log.tau_right_Nm[k] + s * du[1])};
      ks[st][0] = xs[2];
      ks[st][1] = xs[3];
      FitModel<Model>::accelerations(p, xs + 2, tau, m.r, m.b, m.width, ks[st] + 2);
    }
    for (int j = 0; j < 4; ++j) x[j] += (h / 6.0) * (ks[0][j] + 2.0 * ks[1][j] + 2.0 * ks[2][j] + ks[3][j]);
  }
}

/// Physical parameters (table order) -> the model, with the geometry of the options.
template <typename Model>
Model to_model(const std::vector<double>& p, const DiffDriveGeometry& g) {
  Model m;
  m.use_geometry(g);
  param_table<Model>().assign(p, &m);
  return m;
}

/// Equation-error least squares on rows [0, n_fit) of the log, clamped to the bounds (FitLayout::clamp); the held
/// parameters keep their values in `held`. Instantiated for WheelDynamics and UnicycleDynamics.
template <typename Model>
Model equation_error_fit(const WheelLog& log, std::size_t n_fit, const WheelDerivatives& d,
                         const IdentifyOptions& options, const Model& held);

/// The unclamped inertia H of the per-wheel regression tau = H a + b w + c sgn(w) on rows [0, n_fit), left and
/// right (identify_checks.hpp, the sign check).
std::array<double, 2> per_wheel_inertias(const WheelLog& log, std::size_t n_fit, const WheelDerivatives& d,
                                         const IdentifyOptions& options);

/// The input shift of each wheel (identify_checks.hpp, "inter-sample behaviour"), left and right.
struct InputShift {
  double shift_samples = 0.0, std_samples = 0.0;
};
std::array<InputShift, 2> input_shifts(const WheelLog& log, std::size_t n_fit, const WheelDerivatives& d,
                                       const IdentifyOptions& options);

/// The excitation measures of identify_checks.hpp on rows [0, n_fit) (the inertias in `out` are kept).
void measure_excitation(const WheelLog& log, std::size_t n_fit, const WheelDerivatives& d, double sigma_rad,
                        int filter_half_window, IdentifyChecks* out);
/// kBadInput naming the first excitation check `checks` fails (and *refusal the cause); Ok and kNone otherwise.
Status excitation_status(const IdentifyChecks& checks, IdentifyRefusal* refusal);

/// What the output-error fit returns: physical parameters, their covariance, the segment states, the summary.
struct OutputErrorResult {
  std::vector<double> p;
  std::vector<std::vector<double>> covariance;  ///< physical parameters; held rows/columns zero
  /// The white-residual covariance sigma^2 (J^T J)^-1 (what Ceres gives), kept for comparison (docs/identification.md).
  std::vector<std::vector<double>> covariance_white;
  bool covariance_ok = false;
  double residual_variance = 1.0;  ///< of the weighted residuals
  SolverSummary summary;
};

/// Output-error multiple-shooting fit on rows [0, n_fit) from physical parameters p0 (see identify.hpp), the
/// segments' initial speeds from `d`. Instantiated for WheelDynamics and UnicycleDynamics.
template <typename Model>
OutputErrorResult output_error_fit(const WheelLog& log, std::size_t n_fit, const WheelDerivatives& d,
                                   const IdentifyOptions& options, const std::vector<double>& p0, double sigma_rad);

}  // namespace huygens::detail
