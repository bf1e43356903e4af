// The refusals' measures (identify_checks.hpp): excitation before the fit, the sign check's per-wheel regression.
#include "huygens/estimation/identify_checks.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "identify_internal.hpp"

namespace huygens {

const char* to_string(IdentifyRefusal refusal) {
  switch (refusal) {
    case IdentifyRefusal::kNone:
      return "none";
    case IdentifyRefusal::kNoMotion:
      return "no_motion";
    case IdentifyRefusal::kOneDirection:
      return "one_direction";
    case IdentifyRefusal::kNarrowSpeedRange:
      return "narrow_speed_range";
    case IdentifyRefusal::kNoAcceleration:
      return "no_acceleration";
    case IdentifyRefusal::kSignInverted:
      return "sign_inverted";
    case IdentifyRefusal::kFailedEvaluation:
      return "failed_evaluation";
    case IdentifyRefusal::kNonPhysical:
      return "non_physical";
    case IdentifyRefusal::kHeldOutMisfit:
      return "held_out_misfit";
  }
  return "";
}

namespace detail {
namespace {

/// The q-quantile (q in [0, 1]) of v (copied: nth_element reorders).
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::ptrdiff_t>(std::floor(q * static_cast<double>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[static_cast<std::size_t>(k)];
}

WheelExcitation measure_wheel(const std::vector<double>& w, const std::vector<double>& a, std::size_t n, double w_min,
                              double sigma_a, int half) {
  WheelExcitation e;
  std::vector<double> moving;
  double forward = 0.0, backward = 0.0, a2 = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    if (w[k] > w_min) forward += 1.0;
    if (w[k] < -w_min) backward += 1.0;
    if (std::abs(w[k]) > w_min) moving.push_back(std::abs(w[k]));
    a2 += a[k] * a[k];
  }
  e.forward_rows = forward, e.backward_rows = backward;
  e.forward_fraction = forward / static_cast<double>(n);
  e.backward_fraction = backward / static_cast<double>(n);
  const double p10 = quantile(moving, 0.1), p90 = quantile(moving, 0.9);
  e.speed_spread = p10 > 0.0 ? p90 / p10 : 0.0;
  const double energy = a2 / static_cast<double>(n) / (sigma_a * sigma_a);  // mean(a^2) / sigma_a^2
  e.acceleration_snr = std::sqrt(energy);
  e.acceleration_z = (energy - 1.0) / std::sqrt(2.0 * (2 * half + 1) / static_cast<double>(n));
  return e;
}

}  // namespace

void measure_excitation(const WheelLog& log, std::size_t n_fit, const WheelDerivatives& d, double sigma, int half,
                        IdentifyChecks* out) {
  double span = 0.0;  // mean interval within runs
  std::size_t intervals = 0;
  for (auto [begin, end] : log.runs()) {
    end = std::min(end, n_fit);
    if (end > begin + 1) span += log.t_s[end - 1] - log.t_s[begin], intervals += end - 1 - begin;
  }
  const double dt = span / static_cast<double>(std::max<std::size_t>(intervals, 1));
  out->speed_threshold_radps = kMotionCounts * std::sqrt(12.0) * sigma / (2.0 * half * dt);
  double s0 = 0.0, s2 = 0.0, s4 = 0.0;  // moments of the window's offsets [s^n]
  for (int j = -half; j <= half; ++j) {
    const double x = j * dt;
    s0 += 1.0, s2 += x * x, s4 += x * x * x * x;
  }
  out->acceleration_noise_radps2 = 2.0 * sigma * std::sqrt(s0 / (s0 * s4 - s2 * s2));
  const WheelExcitation left = out->left, right = out->right;  // the regression's entries, kept
  out->left = measure_wheel(d.speed_left, d.accel_left, n_fit, out->speed_threshold_radps,
                            out->acceleration_noise_radps2, half);
  out->right = measure_wheel(d.speed_right, d.accel_right, n_fit, out->speed_threshold_radps,
                             out->acceleration_noise_radps2, half);
  for (auto [to, from] : {std::pair{&out->left, &left}, std::pair{&out->right, &right}}) {
    to->inertia_unclamped = from->inertia_unclamped;
    to->input_shift_samples = from->input_shift_samples;
    to->input_shift_std_samples = from->input_shift_std_samples;
  }
  out->excitation_measured = true;
}

Status excitation_status(const IdentifyChecks& c, IdentifyRefusal* refusal) {
  *refusal = IdentifyRefusal::kNone;
  std::ostringstream s;
  s.precision(3);
  for (int side = 0; side < 2; ++side) {
    const WheelExcitation& e = side ? c.right : c.left;
    const char* wheel = side ? "right" : "left";
    const bool forward = e.forward_rows >= kMinDirectionRows;
    const bool backward = e.backward_rows >= kMinDirectionRows;
    if (!forward || !backward) {
      *refusal = forward || backward ? IdentifyRefusal::kOneDirection : IdentifyRefusal::kNoMotion;
      s << "identify: the log does not excite the " << wheel << " wheel: it turns forward on " << e.forward_rows
        << " and backward on " << e.backward_rows << " of the fitted rows (|w| > " << c.speed_threshold_radps
        << " rad/s), each must be >= " << kMinDirectionRows;
      break;
    }
    if (e.speed_spread < kMinSpeedSpread) {
      *refusal = IdentifyRefusal::kNarrowSpeedRange;
      s << "identify: the log does not separate the " << wheel << " wheel's friction terms: its speed spread P90/P10 "
        << e.speed_spread << " must be >= " << kMinSpeedSpread;
      break;
    }
    if (!(e.acceleration_z >= kMinAccelerationZ)) {
      *refusal = IdentifyRefusal::kNoAcceleration;
      s << "identify: the log does not excite the " << wheel << " wheel's inertia: its acceleration's detection z "
        << e.acceleration_z << " (RMS " << e.acceleration_snr << " times the noise level "
        << c.acceleration_noise_radps2 << " rad/s^2) must be >= " << kMinAccelerationZ;
      break;
    }
  }
  return *refusal == IdentifyRefusal::kNone ? Status::Ok() : Status::BadInput(s.str());
}

}  // namespace detail
}  // namespace huygens
