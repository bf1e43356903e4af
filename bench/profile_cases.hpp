#pragma once
// The paths the speed-profile benchmarks run on (issue 3, "Benchmarks"): the reference case of issue 3
// (5 m line + quarter arc of radius 1 m, CCW + 5 m line, v_max = a_max = 0.2, omega_max = alpha_max = pi/4)
// in both transition modes, and seeded random composite paths of an exact number of segments, built
// once per process and shared by bench_profile and bench_profile_grids.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include "huygens/planner/path_builder.hpp"
#include "huygens/planner/speed_profile.hpp"
#include "support/random_paths.hpp"

namespace huygens::bench {

/// Closed form with transitions: stop, three rest-to-rest segments: (10 + pi/2) / 0.2 + 3 s.
inline const double kReferenceStopExact_s = (10.0 + M_PI / 2.0) / 0.2 + 3.0;

/// Keeps a result alive without touching it: benchmark 1.7's DoNotOptimize on a double lvalue can corrupt
/// the variable under GCC (google/benchmark issue #903), so it is handed a copy.
inline void keep(double value) { benchmark::DoNotOptimize(value); }

inline Limits reference_limits() { return {0.2, 0.2, M_PI / 4.0, M_PI / 4.0}; }

inline PathSpec reference_spec(TransitionMode mode) {
  PathSpec spec;
  SegmentSpec line, arc;
  line.type = SegmentType::kLine;
  line.length_m = 5.0;
  arc.type = SegmentType::kArc;
  arc.radius_m = 1.0;
  arc.angle_rad = M_PI / 2.0;
  spec.segments = {line, arc, line};
  spec.transitions = mode;
  return spec;
}

/// Limits of the random cases: fixed, so that only the number of segments changes between sizes. With
/// radii down to 0.2 m, omega binds on tight arcs and alpha on the clothoid transitions.
inline Limits random_case_limits() { return {1.0, 1.0, 1.5, 2.0}; }

constexpr unsigned kRandomCaseSeed = 20240;

/// One built path with its limits and exact profile duration (the reference for every error counter).
struct ProfileCase {
  std::string name;
  PathSpec spec;
  Limits limits;
  CompositePath path;
  double exact_s = 0.0;
};

inline ProfileCase make_case(std::string name, PathSpec spec, const Limits& limits) {
  ProfileCase c{std::move(name), std::move(spec), limits, {}, 0.0};
  const BuildPathResult built = build_path(c.spec, c.limits);
  if (!built.status.ok()) throw std::runtime_error(c.name + ": " + built.status.message);
  c.path = built.path;
  const ProfileResult p = compute_speed_profile(c.path, c.limits);
  if (!p.status.ok()) throw std::runtime_error(c.name + ": " + p.status.message);
  c.exact_s = p.duration_s;
  return c;
}

/// Cases by id: 0 reference (stop), 1 reference (clothoid), otherwise a random path of `id` segments
/// (clothoid transitions, turns in place included); -id: the same without turns. One seed for every size,
/// so that the shorter random paths are prefixes of the longer ones.
inline const ProfileCase& profile_case(int id) {
  static std::map<int, ProfileCase> cache;
  auto it = cache.find(id);
  if (it != cache.end()) return it->second;
  ProfileCase c;
  if (id == 0) {
    c = make_case("ref_stop", reference_spec(TransitionMode::kStop), reference_limits());
  } else if (id == 1) {
    c = make_case("ref_clothoid", reference_spec(TransitionMode::kClothoid), reference_limits());
  } else {
    const int n = std::abs(id);
    std::mt19937_64 rng(kRandomCaseSeed);
    PathSpec spec = testing::random_path_spec_of_size(rng, n, id > 0);
    spec.transitions = TransitionMode::kClothoid;
    c = make_case("random_" + std::to_string(n) + (id > 0 ? "" : "_noturns"), std::move(spec), random_case_limits());
  }
  return cache.emplace(id, std::move(c)).first->second;
}

}  // namespace huygens::bench
