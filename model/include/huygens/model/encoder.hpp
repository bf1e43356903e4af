#pragma once
// A wheel encoder: the one model of angle measurement that the closed loops (tracking/), the synthetic logs
// (estimation/synthetic_log.hpp) and the identification's residual model (estimation/identify.hpp) share, read
// from the scenario's and robot file's `robot.encoder` block (docs/scenario.md).
//
// A reading of the true angle phi is   floor(phi / q) q + n,   q = 2 pi / counts_per_rev (quantised DOWN to a whole
// count, as an incremental encoder's counter is), n ~ N(0, noise_std^2) drawn from a seeded generator. With
// counts_per_rev = 0 the angle is exact (q = 0: no quantisation) and only the noise, if any, is added. The quantisation
// error floor(phi/q) q - phi lies in (-q, 0]; the change of the error between two readings lies in (-q, q).
#include <cstdint>
#include <random>
#include <string>

namespace huygens {

struct EncoderSpec {
  /// Counts per wheel revolution: a whole number >= 0, at most kMaxCountsPerRev; 0 means exact angles.
  double counts_per_rev = 4096.0;
  double noise_std_rad = 0.0;  ///< standard deviation of the Gaussian noise on each reading [rad], >= 0
  std::uint64_t seed = 1;      ///< seed of the noise generator

  static constexpr double kMaxCountsPerRev = 1e9;

  /// One rule for every command and library: counts_per_rev a whole number in [0, kMaxCountsPerRev], noise_std
  /// finite and >= 0. Otherwise names the field and value in *error ("counts_per_rev 1.5 must be a whole number
  /// >= 0 (0: exact angles)").
  bool IsValid(std::string* error) const;
  /// The resolution q = 2 pi / counts_per_rev [rad]; 0 for exact angles.
  double resolution_rad() const;
  bool exact() const { return counts_per_rev == 0.0; }
};

/// The encoders of one robot (one generator for both wheels, so that a seed reproduces a whole run).
class Encoder {
 public:
  explicit Encoder(const EncoderSpec& spec = {});

  /// The reading of true angle `phi_rad` (quantised down, then noise added).
  double read(double phi_rad);
  /// The quantisation alone (no noise), e.g. to write ticks: floor(phi / q) q, or phi when exact.
  double quantise(double phi_rad) const;
  /// Whole counts floor(phi / q) (exact(): 0).
  double counts(double phi_rad) const;

  const EncoderSpec& spec() const { return spec_; }
  double resolution_rad() const { return q_; }

 private:
  EncoderSpec spec_;
  double q_ = 0.0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
};

}  // namespace huygens
