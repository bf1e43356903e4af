#pragma once
// The one sample count of every closed loop and sampled simulation (the kinematic loop, the synchronization loop,
// the fleet, their sub-steps): how many sample intervals of length T cover a duration d.
#include <cmath>

#include "huygens/model/tolerances.hpp"

namespace huygens {

/// The fewest whole intervals of `sample_time_s` (> 0) that cover `duration_s` (>= 0): ceil(d / T), where a quotient
/// within tol::kSampleCountEps above a whole number counts as that number (so 0.14 s at 0.02 s is 7 intervals, not the
/// 8 that the round-off of 0.14 / 0.02 = 7.000000000000001 would give). A run at T over d has sample_count + 1 samples,
/// at t = k T, k = 0..sample_count; the last is at or past d.
inline long long sample_count(double duration_s, double sample_time_s) {
  const double q = duration_s / sample_time_s - tol::kSampleCountEps;
  return q > 0.0 ? static_cast<long long>(std::ceil(q)) : 0;
}

}  // namespace huygens
