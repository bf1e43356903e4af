#include "huygens/planner/lane_change.hpp"

#include <cmath>
#include <sstream>

#include "huygens/planner/clothoid.hpp"

namespace huygens {
namespace {

// Peak heading is kept below this: beyond it the manoeuvre drives sideways rather than forward.
constexpr double kMaxPeakHeading = 0.45 * M_PI;

std::vector<PieceDesc> pieces_for(double peak_heading, double piece_length, int segment_index) {
  const double k = peak_heading / piece_length;
  const double sigma = k / piece_length;
  std::vector<PieceDesc> out(4);
  const double k0[4] = {0.0, k, 0.0, -k};
  const double s[4] = {sigma, -sigma, -sigma, sigma};
  for (int i = 0; i < 4; ++i) {
    out[i].segment_index = segment_index;
    out[i].length_m = piece_length;
    out[i].kappa0_per_m = k0[i];
    out[i].sigma_per_m2 = s[i];
  }
  return out;
}

// End point of the unit shape (piece length 1) with peak heading theta_m.
std::complex<double> unit_end(double theta_m) {
  const Pose2 end = CompositePath({}, pieces_for(theta_m, 1.0, 0)).end_pose();
  return {end.x_m, end.y_m};
}

double ratio(double theta_m) {
  const std::complex<double> e = unit_end(theta_m);
  return e.imag() / e.real();
}

}  // namespace

bool lane_change_feasible(double offset_m, double length_m, std::string* why) {
  std::ostringstream os;
  if (!std::isfinite(length_m) || !(length_m > 0.0)) {
    os << "length " << length_m << " m must be positive";
  } else if (!std::isfinite(offset_m) || offset_m == 0.0) {
    os << "offset " << offset_m << " m must be finite and non-zero (use a line for no shift)";
  } else if (std::abs(offset_m) >= ratio(kMaxPeakHeading) * length_m) {
    os << "offset " << offset_m << " m is too large for length " << length_m << " m (at most " << ratio(kMaxPeakHeading)
       << " x length, peak heading " << kMaxPeakHeading << " rad)";
  } else {
    return true;
  }
  if (why) *why = os.str();
  return false;
}

std::vector<PieceDesc> lane_change_pieces(double offset_m, double length_m, int segment_index) {
  const double target = std::abs(offset_m) / length_m;
  double lo = 0.0, hi = kMaxPeakHeading;  // ratio() increases with the peak heading
  for (int it = 0; it < 200; ++it) {      // until the bracket is a single floating-point step
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (ratio(mid) < target ? lo : hi) = mid;
  }
  const double theta_m = 0.5 * (lo + hi);
  const double piece_length = length_m / unit_end(theta_m).real();
  return pieces_for(offset_m > 0 ? theta_m : -theta_m, piece_length, segment_index);
}

}  // namespace huygens
