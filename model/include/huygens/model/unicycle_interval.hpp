#pragma once
// Exact-to-round-off integration of the unicycle (x' = v cos theta, y' = v sin theta, theta' = omega; eq. (2) of
// the planned-trajectories paper) over an interval where the inputs a = v' and alpha = omega' are constant:
//   v(tau) = v0 + a tau,  theta(tau) = theta0 + omega0 tau + alpha tau^2 / 2,
//   x(tau) + i y(tau) - (x0 + i y0) = int_0^tau v(u) exp(i theta(u)) du.
// The integral has no elementary closed form (it is a Fresnel integral with a linear weight); it is computed by
// composite Gauss-Legendre quadrature: `panels` equal panels of 6 nodes each. Error bound (Davis & Rabinowitz,
// "Methods of Numerical Integration", eq. 2.7.12, with a Cauchy estimate of the 12th derivative): for one panel of
// length l, |E| <= l^13 (6!)^4 / (13 (12!)^3) max|f^(12)|, and since f(z) = v(z) exp(i theta(z)) is entire,
// |f^(12)| <= 12! (v_max + a_max rho) exp(omega_max rho + alpha_max rho^2 / 2) / rho^12 for every rho > 0
// (|exp(i theta(z))| = exp(-Im theta(z)) and |Im theta(t + w)| <= omega_max |w| + alpha_max |w|^2 / 2 on |w| = rho).
// gauss_error_bound() evaluates that bound (minimised over rho) and choose_panels() the fewest panels that meet a
// tolerance. The error is measured against a long-double reference in tests/planner/test_min_time_refine.cpp;
// the kinematic closed loop (tracking/src/simulator.cpp) integrates the true pose with it too.
#include "huygens/model/limits.hpp"

namespace huygens {

/// Inputs of one interval: the state at its start and the constant accelerations.
struct UnicycleInterval {
  double v0_mps = 0.0, a_mps2 = 0.0;
  double theta0_rad = 0.0, omega0_radps = 0.0, alpha_radps2 = 0.0;
};

/// Gauss-Legendre nodes per panel.
inline constexpr int kGaussNodes = 6;

/// Displacement (dx, dy) after time tau >= 0 [m], with `panels` >= 1 Gauss-Legendre panels.
void unicycle_displacement(const UnicycleInterval& in, double tau_s, int panels, double* dx_m, double* dy_m);

/// The bound above for `panels` panels over an interval of length tau_s under `limits` [m].
double gauss_error_bound(double tau_s, const Limits& limits, int panels);

/// The fewest panels (1..64) whose error bound over tau_s is <= tolerance_m.
int choose_panels(double tau_s, const Limits& limits, double tolerance_m);

}  // namespace huygens
