// The automatic multiple-shooting segment length (identify.hpp, docs/identification.md "Segment length").
#include <algorithm>
#include <cmath>

#include "huygens/estimation/identify.hpp"

namespace huygens {
namespace {

/// RMS over rows [begin, end - 2m) of the chord deviation phi[k + m] - (phi[k] + phi[k + 2m]) / 2 of one wheel's
/// angles, as a sum of squares and a count (added over the log's runs); every `stride`-th row.
void chord_deviation(const std::vector<double>& phi, std::size_t begin, std::size_t end, std::size_t m,
                     std::size_t stride, double* ss, double* n) {
  for (std::size_t k = begin; k + 2 * m < end; k += stride) {
    const double d = phi[k + m] - 0.5 * (phi[k] + phi[k + 2 * m]);
    *ss += d * d, *n += 1.0;
  }
}

}  // namespace

double automatic_segment_length_s(const WheelLog& log, std::size_t n_fit, double sigma_rad) {
  n_fit = std::min(n_fit, log.size());
  if (n_fit < 3) return kMinSegmentLength_s;
  double dt = 0.0, rows = 0.0;  // mean logged interval within runs
  for (auto [begin, end] : log.runs()) {
    end = std::min(end, n_fit);
    if (end > begin + 1) dt += log.t_s[end - 1] - log.t_s[begin], rows += static_cast<double>(end - begin - 1);
  }
  if (!(rows > 0.0 && dt > 0.0)) return kMinSegmentLength_s;
  dt /= rows;
  const double fitted_s = dt * rows;
  const double longest = std::max(kMinSegmentLength_s, std::min(kMaxSegmentLength_s, fitted_s / kMinSegments));
  // The quantisation error of the chord deviation: phi[k + m] and the chord's mean each carry sigma, so
  // var = sigma^2 (1 + 1/2); it is removed from the measured mean square (the excess is the motion's).
  const double noise_ms = 1.5 * sigma_rad * sigma_rad;
  const double target = kSegmentCurvatureSigmas * sigma_rad;
  // Rows sampled for the RMS: all of them up to kRmsRows, then every stride-th (long, fast logs stay cheap).
  constexpr std::size_t kRmsRows = 20000;
  const std::size_t stride = std::max<std::size_t>(1, n_fit / kRmsRows);
  for (std::size_t m = 1;; ++m) {
    const double length_s = 2.0 * static_cast<double>(m) * dt;
    if (length_s >= longest) return longest;
    if (length_s < kMinSegmentLength_s) continue;
    bool both = true;
    for (const std::vector<double>* phi : {&log.phi_left_rad, &log.phi_right_rad}) {
      double ss = 0.0, n = 0.0;
      for (auto [begin, end] : log.runs()) chord_deviation(*phi, begin, std::min(end, n_fit), m, stride, &ss, &n);
      both = both && n > 0.0 && std::sqrt(std::max(0.0, ss / n - noise_ms)) >= target;
    }
    if (both) return length_s;
  }
}

}  // namespace huygens
