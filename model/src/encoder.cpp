#include "huygens/model/encoder.hpp"

#include <cmath>
#include <sstream>

namespace huygens {

bool EncoderSpec::IsValid(std::string* error) const {
  std::ostringstream os;
  if (!(counts_per_rev >= 0.0 && counts_per_rev <= kMaxCountsPerRev && counts_per_rev == std::floor(counts_per_rev))) {
    os << "counts_per_rev " << counts_per_rev << " must be a whole number in [0, " << kMaxCountsPerRev
       << "] (0: exact angles)";
  } else if (!(std::isfinite(noise_std_rad) && noise_std_rad >= 0.0)) {
    os << "noise_std " << noise_std_rad << " rad must be finite and >= 0";
  } else {
    return true;
  }
  if (error) *error = os.str();
  return false;
}

double EncoderSpec::resolution_rad() const { return counts_per_rev > 0.0 ? 2.0 * M_PI / counts_per_rev : 0.0; }

Encoder::Encoder(const EncoderSpec& spec) : spec_(spec), q_(spec.resolution_rad()), rng_(spec.seed) {}

double Encoder::quantise(double phi_rad) const { return q_ > 0.0 ? std::floor(phi_rad / q_) * q_ : phi_rad; }

double Encoder::counts(double phi_rad) const { return q_ > 0.0 ? std::floor(phi_rad / q_) : 0.0; }

double Encoder::read(double phi_rad) {
  double m = quantise(phi_rad);
  if (spec_.noise_std_rad > 0.0) m += spec_.noise_std_rad * noise_(rng_);
  return m;
}

}  // namespace huygens
