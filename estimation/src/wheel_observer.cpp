#include "huygens/estimation/wheel_observer.hpp"

#include <array>
#include <cmath>
#include <sstream>

namespace huygens {
namespace {

using Mat4 = std::array<std::array<double, 4>, 4>;

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 c{};
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k)
      for (int j = 0; j < 4; ++j) c[i][j] += a[i][k] * b[k][j];
  return c;
}

// exp(M) by scaling and squaring of a 20-term Taylor series (M is small after scaling: |M / 2^k| <= 0.5).
Mat4 expm(Mat4 m) {
  double norm = 0.0;
  for (const auto& row : m)
    for (double v : row) norm = std::fmax(norm, std::abs(v));
  int squarings = 0;
  while (4.0 * norm > 0.5) {
    norm *= 0.5;
    ++squarings;
  }
  const double scale = std::ldexp(1.0, -squarings);
  for (auto& row : m)
    for (double& v : row) v *= scale;
  Mat4 result{}, term{};
  for (int i = 0; i < 4; ++i) result[i][i] = term[i][i] = 1.0;
  for (int n = 1; n <= 20; ++n) {
    term = multiply(term, m);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        term[i][j] /= n;
        result[i][j] += term[i][j];
      }
  }
  for (int s = 0; s < squarings; ++s) result = multiply(result, result);
  return result;
}

bool positive(const char* name, double v, std::string* error) {
  if (std::isfinite(v) && v > 0.0) return true;
  if (error) {
    std::ostringstream s;
    s << "wheel observer: " << name << " " << v << " must be positive and finite";
    *error = s.str();
  }
  return false;
}

}  // namespace

bool WheelObserverOptions::IsValid(std::string* error) const {
  if (!(std::isfinite(viscous_Nms) && viscous_Nms >= 0.0)) {
    if (error) *error = "wheel observer: viscous coefficient " + std::to_string(viscous_Nms) + " must be >= 0";
    return false;
  }
  return positive("inertia [kg m^2]", inertia_kgm2, error) && positive("mu1 [1/s]", mu1_per_s, error) &&
         positive("mu2 [1/s^2]", mu2_per_s2, error) && positive("sample time [s]", sample_time_s, error);
}

WheelObserver::WheelObserver(const WheelObserverOptions& o, double phi0_rad, double omega0_radps)
    : phi_(phi0_rad), omega_(omega0_radps) {
  // Augmented matrix [A B; 0 0] T of eqs. (19)-(20), state (phi^, phi^'), inputs (phi_k, tau_k).
  const double T = o.sample_time_s;
  Mat4 m{};
  m[0][0] = -o.mu1_per_s * T;
  m[0][1] = T;
  m[0][2] = o.mu1_per_s * T;
  m[1][0] = -o.mu2_per_s2 * T;
  m[1][1] = -(o.viscous_Nms / o.inertia_kgm2) * T;
  m[1][2] = o.mu2_per_s2 * T;
  m[1][3] = T / o.inertia_kgm2;
  const Mat4 e = expm(m);
  phi_phi_ = e[0][0];
  phi_w_ = e[0][1];
  w_phi_ = e[1][0];
  w_w_ = e[1][1];
  g_phi_meas_ = e[0][2];
  g_phi_tau_ = e[0][3];
  g_w_meas_ = e[1][2];
  g_w_tau_ = e[1][3];
}

}  // namespace huygens
