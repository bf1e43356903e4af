#pragma once
// Seeded random composite paths and limits for property tests (header-only: the support library itself
// does not depend on the planner). The number of cases comes from the environment (STYLE.md item 9):
// HUYGENS_RANDOM_CASES=1000000 ctest ... runs a long campaign with the same seeds' prefix.
#include <cmath>
#include <cstdlib>
#include <random>

#include "huygens/model/limits.hpp"
#include "huygens/planner/path_spec.hpp"
#include "support/random_cases.hpp"

namespace huygens::testing {

inline Limits random_limits(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> v(0.1, 2.0), a(0.1, 2.0), w(0.3, 3.0), al(0.3, 5.0);
  return {v(rng), a(rng), w(rng), al(rng)};
}

/// One random segment of any of the four types (turns only when `allow_turns`), lane changes kept well
/// inside their feasible ratio.
inline SegmentSpec random_segment(std::mt19937_64& rng, bool allow_turns = true) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto uni = [&](double lo, double hi) { return lo + (hi - lo) * u01(rng); };
  auto sign = [&] { return u01(rng) < 0.5 ? -1.0 : 1.0; };
  SegmentSpec seg;
  const double pick = u01(rng);
  if (pick < 0.3) {
    seg.type = SegmentType::kLine;
    seg.length_m = uni(0.05, 5.0);
  } else if (pick < 0.65) {
    seg.type = SegmentType::kArc;
    seg.radius_m = uni(0.2, 5.0);
    seg.angle_rad = sign() * uni(0.05, 3.0);
  } else if (pick < 0.85 || !allow_turns) {
    seg.type = SegmentType::kLaneChange;
    seg.length_m = uni(0.5, 5.0);
    seg.offset_m = sign() * uni(0.02, 0.6) * seg.length_m;
  } else {
    seg.type = SegmentType::kTurn;
    seg.angle_rad = sign() * uni(0.05, 3.0);
  }
  return seg;
}

/// A spec with a random start pose and a random transition mode, and no segments yet.
inline PathSpec random_path_start(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto uni = [&](double lo, double hi) { return lo + (hi - lo) * u01(rng); };
  PathSpec spec;
  spec.start = {uni(-5, 5), uni(-5, 5), uni(-M_PI, M_PI)};
  spec.transitions = u01(rng) < 0.5 ? TransitionMode::kClothoid : TransitionMode::kStop;
  return spec;
}

/// A path of 1..max_segments random segments of all four types, from a random start pose.
inline PathSpec random_path_spec(std::mt19937_64& rng, int max_segments = 8, bool allow_turns = true) {
  PathSpec spec = random_path_start(rng);
  const int n = 1 + static_cast<int>(std::uniform_real_distribution<double>(0.0, 1.0)(rng) * max_segments);
  for (int i = 0; i < n; ++i) spec.segments.push_back(random_segment(rng, allow_turns));
  return spec;
}

/// A path of exactly `segments` random segments (benchmarks of cost against size), drawn as above.
inline PathSpec random_path_spec_of_size(std::mt19937_64& rng, int segments, bool allow_turns = true) {
  PathSpec spec = random_path_start(rng);
  for (int i = 0; i < segments; ++i) spec.segments.push_back(random_segment(rng, allow_turns));
  return spec;
}

}  // namespace huygens::testing
