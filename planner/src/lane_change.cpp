#include "huygens/planner/lane_change.hpp"

#include <cmath>
#include <complex>
#include <sstream>

#include "huygens/planner/clothoid.hpp"

namespace huygens {
namespace {

constexpr double kMaxPeakHeading = 0.45 * M_PI;  // lane_change_max_ratio()

}  // namespace

double lane_change_max_ratio() { return std::tan(0.5 * kMaxPeakHeading); }

bool lane_change_feasible(double offset_m, double length_m, std::string* why) {
  const bool length_ok = std::isfinite(length_m) && length_m > 0.0;
  const bool offset_ok = std::isfinite(offset_m) && offset_m != 0.0;
  if (length_ok && offset_ok && std::abs(offset_m) < lane_change_max_ratio() * length_m) return true;
  if (why) {
    std::ostringstream os;
    if (!length_ok) {
      os << "length " << length_m << " m must be positive";
    } else if (!offset_ok) {
      os << "offset " << offset_m << " m must be finite and non-zero (use a line for no shift)";
    } else {
      os << "offset " << offset_m << " m is too large for length " << length_m << " m (at most "
         << lane_change_max_ratio() << " x length, peak heading " << kMaxPeakHeading << " rad)";
    }
    *why = os.str();
  }
  return false;
}

std::array<PieceDesc, 4> lane_change_pieces(double offset_m, double length_m, int segment_index) {
  // Header: theta_m = 2 atan(|offset| / length); the unit shape (l = 1) covers 4 cos(theta_m / 2)
  // Re(e^{-i theta_m / 2} D) forward, D = I(0, theta_m, 1).
  const double theta_m = 2.0 * std::atan(std::abs(offset_m) / length_m);
  const std::complex<double> d = clothoid_displacement(0.0, theta_m, 1.0);
  const double c = std::cos(0.5 * theta_m), s = std::sin(0.5 * theta_m);
  const double unit_forward = 4.0 * c * (c * d.real() + s * d.imag());
  const double l = length_m / unit_forward;
  const double k = (offset_m > 0 ? theta_m : -theta_m) / l, sigma = k / l;
  const double k0[4] = {0.0, k, 0.0, -k};
  const double sg[4] = {sigma, -sigma, -sigma, sigma};
  std::array<PieceDesc, 4> out;
  for (int i = 0; i < 4; ++i) {
    out[i].segment_index = segment_index;
    out[i].length_m = l;
    out[i].kappa0_per_m = k0[i];
    out[i].sigma_per_m2 = sg[i];
  }
  return out;
}

}  // namespace huygens
