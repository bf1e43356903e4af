#pragma once
// The continuous speed profile against the limits (header-only: the support library does not depend on the
// planner): every arc at both ends and at interior times, each quantity as its relative excess over its
// limit, so that a test can assert DESIGN.md's contract (at most tol::kLimitRel) and report the worst.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "huygens/model/limits.hpp"
#include "huygens/planner/speed_profile.hpp"

namespace huygens::testing {

/// The worst relative excess max(|q| / q_max - 1) over v, a, omega and alpha (<= 0 when within), where.
struct ProfileExcess {
  double excess = -1.0;
  double t_s = 0.0;
  const char* quantity = "none";
  std::size_t arc = 0;
};

/// Evaluates every arc of `p` at its two ends, at 1e-9, 1e-6 and 1e-3 of its duration from each end (where
/// an evaluation from the wrong end loses digits first), and at `per_arc` equally spaced interior times.
inline ProfileExcess worst_profile_excess(const ProfileResult& p, const Limits& l, int per_arc) {
  ProfileExcess worst;
  auto consider = [&](const ProfileState& st) {
    const double q[4] = {st.v_mps, st.a_mps2, st.omega_radps, st.alpha_radps2};
    const double q_max[4] = {l.v_max_mps, l.a_max_mps2, l.omega_max_radps, l.alpha_max_radps2};
    static const char* const names[4] = {"v", "a", "omega", "alpha"};
    for (int j = 0; j < 4; ++j) {
      const double excess = std::abs(q[j]) / q_max[j] - 1.0;
      if (excess > worst.excess) worst = {excess, st.t_s, names[j], st.arc};
    }
  };
  for (std::size_t i = 0; i < p.arcs.size(); ++i) {
    const double d = p.arcs[i].t1_s - p.arcs[i].t0_s;
    for (int k = 0; k <= per_arc + 1; ++k) consider(p.at_arc(i, d * k / (per_arc + 1)));
    for (double f : {1e-9, 1e-6, 1e-3}) {
      consider(p.at_arc(i, f * d));
      consider(p.at_arc(i, (1.0 - f) * d));
    }
  }
  return worst;
}

}  // namespace huygens::testing
