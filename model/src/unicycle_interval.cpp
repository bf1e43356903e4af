#include "huygens/model/unicycle_interval.hpp"

#include <algorithm>
#include <cmath>

#include "huygens/model/gauss_legendre.hpp"

namespace huygens {

void unicycle_displacement(const UnicycleInterval& in, double tau_s, int panels, double* dx_m, double* dy_m) {
  double sx = 0.0, sy = 0.0;
  const double l = tau_s / panels;
  for (int p = 0; p < panels; ++p) {
    for (int j = 0; j < kGaussNodes; ++j) {
      const double u = l * (p + gauss::kNodes[j]);
      const double v = in.v0_mps + in.a_mps2 * u;
      const double th = in.theta0_rad + in.omega0_radps * u + 0.5 * in.alpha_radps2 * u * u;
      sx += gauss::kWeights[j] * v * std::cos(th);
      sy += gauss::kWeights[j] * v * std::sin(th);
    }
  }
  *dx_m = l * sx;
  *dy_m = l * sy;
}

double gauss_error_bound(double tau_s, const Limits& limits, int panels) {
  if (tau_s <= 0.0) return 0.0;
  const double l = tau_s / panels;
  // (6!)^4 / (13 (12!)^3) * 12!  =  (6!)^4 / (13 (12!)^2)
  const double f6 = 720.0, f12 = 479001600.0;
  const double constant = std::pow(f6, 4) / (13.0 * f12 * f12);
  double best = HUGE_VAL;
  for (double rho = 0.05; rho <= 50.0; rho *= 1.1) {  // minimise the Cauchy estimate over the radius
    const double m = (limits.v_max_mps + limits.a_max_mps2 * rho) *
                     std::exp(limits.omega_max_radps * rho + 0.5 * limits.alpha_max_radps2 * rho * rho);
    best = std::min(best, constant * std::pow(l, 13) * m / std::pow(rho, 12));
  }
  return panels * best;
}

int choose_panels(double tau_s, const Limits& limits, double tolerance_m) {
  int p = 1;
  while (p < 64 && gauss_error_bound(tau_s, limits, p) > tolerance_m) ++p;
  return p;
}

}  // namespace huygens
