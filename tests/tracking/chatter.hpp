#pragma once
// Chattering of a tracker's rotational command, as issue 5 defines it: the sign of the commanded angular
// acceleration flipping at the sample rate. Counted over three consecutive samples as "+,-,+" or "-,+,-" of
// d omega_cmd = omega_cmd(k) - omega_cmd(k-1), each change larger than `significant_radps` (one switch is the
// bang-bang law itself; changes below the threshold are round-off and the sensor's resolution).
#include <cmath>
#include <vector>

#include "huygens/tracking/simulator.hpp"

namespace huygens::testing {

struct ChatterCount {
  int alternations = 0;    ///< "+,-,+" / "-,+,-" triples whose last sample is at or after from_t_s
  double first_t_s = NAN;  ///< time of the first one (NaN when none)
};

inline ChatterCount count_chatter(const std::vector<TrackingSample>& samples, double from_t_s,
                                  double significant_radps) {
  ChatterCount out;
  for (std::size_t k = 3; k < samples.size(); ++k) {
    if (samples[k].t_s < from_t_s) continue;
    double a[3];
    for (int j = 0; j < 3; ++j) a[j] = samples[k - j].command.omega_radps - samples[k - j - 1].command.omega_radps;
    const bool all_significant =
        std::abs(a[0]) > significant_radps && std::abs(a[1]) > significant_radps && std::abs(a[2]) > significant_radps;
    if (all_significant && (a[0] > 0) != (a[1] > 0) && (a[1] > 0) != (a[2] > 0)) {
      if (out.alternations++ == 0) out.first_t_s = samples[k].t_s;
    }
  }
  return out;
}

}  // namespace huygens::testing
