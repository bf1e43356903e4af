// Encoder resolution from the data (angle_lattice.hpp).
#include "huygens/estimation/angle_lattice.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace huygens {
namespace {

/// The largest distance of a step from a whole multiple of q, in counts.
double worst_residual(const std::vector<double>& steps, double q) {
  double worst = 0.0;
  for (double d : steps) worst = std::max(worst, std::abs(d / q - std::round(d / q)));
  return worst;
}

}  // namespace

AngleLattice detect_angle_lattice(const WheelLog& log) {
  AngleLattice out;
  std::vector<double> steps;
  double scale = 0.0;  // the angles' magnitude: steps below its rounding are not steps
  for (const std::vector<double>* phi : {&log.phi_left_rad, &log.phi_right_rad})
    for (double x : *phi) scale = std::max(scale, std::abs(x));
  const double tiny = 64.0 * std::numeric_limits<double>::epsilon() * std::max(scale, 1.0);
  for (const std::vector<double>* phi : {&log.phi_left_rad, &log.phi_right_rad})
    for (std::size_t k = 1; k < phi->size(); ++k)
      if (const double d = std::abs((*phi)[k] - (*phi)[k - 1]); d > tiny) steps.push_back(d);
  out.steps = steps.size();
  if (steps.size() < kMinLatticeSteps) return out;
  const double q0 = *std::min_element(steps.begin(), steps.end());
  for (int m = 1; m <= kMaxLatticeDivisor; ++m) {
    const double q = q0 / m;
    const double worst = worst_residual(steps, q);
    if (m == 1) out.worst_residual_counts = worst;
    if (worst > kLatticeTolerance) continue;
    out.found = true;
    out.counts_per_rev = 2.0 * M_PI / q;
    const double whole = std::round(out.counts_per_rev);
    if (std::abs(out.counts_per_rev - whole) <= kLatticeTolerance * whole) out.counts_per_rev = whole;
    out.resolution_rad = 2.0 * M_PI / out.counts_per_rev;
    out.worst_residual_counts = worst;
    return out;
  }
  return out;
}

}  // namespace huygens
