// The exact profile on >= 1,000 seeded random composite paths: its duration lies between two independent
// grid computations written here (a relaxed one that is a lower bound on the optimum and a conservative one
// that is a feasible motion, hence an upper bound), every limit holds on the continuous profile (dense
// evaluation and every switch), and the sampled trajectory passes the checker.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "huygens/model/tolerances.hpp"
#include "huygens/planner/path_builder.hpp"
#include "huygens/planner/plan_trajectory.hpp"
#include "huygens/planner/speed_profile.hpp"
#include "huygens/planner/trajectory_sampler.hpp"
#include "support/profile_grids.hpp"
#include "support/random_paths.hpp"
#include "support/trajectory_properties.hpp"

namespace huygens {
namespace {

using testing::conservative_time;
using testing::fill_grid;
using testing::Grid;
using testing::make_grid;
using testing::relaxed_time;

constexpr double kInf = std::numeric_limits<double>::infinity();
// A grid time is a sum of ~10^5 positive terms: its relative round-off is below N eps ~ 2e-11.
constexpr double kSumRoundoff = 1e-10;

/// Dense evaluation: every switch (both ends of every arc) and `per_arc` interior times of every arc.
void expect_profile_within_limits(const ProfileResult& p, const Limits& l, int per_arc, int c) {
  auto check = [&](const ProfileState& st) {
    const double r = 1.0 + tol::kLimitRel;
    ASSERT_LE(st.v_mps, l.v_max_mps * r) << "case " << c << " t " << st.t_s;
    ASSERT_GE(st.v_mps, 0.0);
    ASSERT_LE(std::abs(st.a_mps2), l.a_max_mps2 * r) << "case " << c << " t " << st.t_s;
    ASSERT_LE(std::abs(st.omega_radps), l.omega_max_radps * r) << "case " << c << " t " << st.t_s;
    ASSERT_LE(std::abs(st.alpha_radps2), l.alpha_max_radps2 * r)
        << "case " << c << " t " << st.t_s << " arc " << st.arc;
  };
  for (std::size_t i = 0; i < p.arcs.size(); ++i) {
    const double d = p.arcs[i].t1_s - p.arcs[i].t0_s;
    for (int k = 0; k <= per_arc + 1; ++k) check(p.at_arc(i, d * k / (per_arc + 1)));
    if (i > 0) {
      ASSERT_NEAR(p.arcs[i].v0_mps, p.arcs[i - 1].v1_mps, 1e-9 * l.v_max_mps) << "case " << c;
    }
    ASSERT_GT(d, 0.0) << "case " << c << ": arc " << i << " has no duration";
  }
}

TEST(SpeedProfileProperty, RandomPathsLieBetweenRelaxedAndConservativeGrids) {
  std::mt19937_64 rng(314159);
  const int cases = testing::random_case_count(1000);
  Grid g;
  for (int c = 0; c < cases; ++c) {
    const PathSpec spec = testing::random_path_spec(rng, 6);
    const Limits lim = testing::random_limits(rng);
    const BuildPathResult b = build_path(spec, lim);
    ASSERT_TRUE(b.status.ok()) << b.status.message;
    const ProfileResult p = compute_speed_profile(b.path, lim);
    ASSERT_TRUE(p.status.ok()) << "case " << c << ": " << p.status.message;
    fill_grid(b.path, lim, 100000, g);
    const double lower = relaxed_time(g, lim), upper = conservative_time(g, lim);
    ASSERT_LE(lower, p.duration_s * (1 + kSumRoundoff))
        << "case " << c << " lower " << lower << " exact " << p.duration_s;
    ASSERT_GE(upper, p.duration_s * (1 - kSumRoundoff))
        << "case " << c << " upper " << upper << " exact " << p.duration_s;
    ASSERT_LT(upper - lower, 0.01 * p.duration_s) << "case " << c;  // both are close at 10^5 points
    expect_profile_within_limits(p, lim, 8, c);
    const Trajectory t = sample_trajectory(b.path, p, {0.05});
    ASSERT_TRUE(testing::TrajectoryWithinLimits(t, lim)) << "case " << c;
  }
}

TEST(SpeedProfileProperty, GridBoundsConvergeToTheExactDuration) {
  // Grids of different sizes are not nested (points are shared out by piece length), so refinement by a
  // factor of 10 may not always help; by a factor of 100 each bound's error must shrink, unless it is
  // already at round-off.
  std::mt19937_64 rng(271828);
  for (int c = 0; c < 20; ++c) {
    const PathSpec spec = testing::random_path_spec(rng, 6);
    const Limits lim = testing::random_limits(rng);
    const BuildPathResult b = build_path(spec, lim);
    const ProfileResult p = compute_speed_profile(b.path, lim);
    const double T = p.duration_s, floor = kSumRoundoff * T;
    const Grid coarse = make_grid(b.path, lim, 1000), fine = make_grid(b.path, lim, 100000);
    const double lo_c = T - relaxed_time(coarse, lim), lo_f = T - relaxed_time(fine, lim);
    const double up_c = conservative_time(coarse, lim) - T, up_f = conservative_time(fine, lim) - T;
    ASSERT_GE(lo_f, -floor);
    ASSERT_GE(up_f, -floor);
    if (lo_c > floor) {
      EXPECT_LT(lo_f, lo_c) << "case " << c;
    }
    if (up_c > floor) {  // the conservative grid is first order
      EXPECT_LT(up_f, 0.1 * up_c) << "case " << c;
    }
  }
}

TEST(SpeedProfileProperty, SampledTrajectoriesAreConsistentAndWithinLimits) {
  std::mt19937_64 rng(1618);
  for (int c = 0; c < testing::random_case_count(200); ++c) {
    const PathSpec spec = testing::random_path_spec(rng, 6);
    const Limits lim = testing::random_limits(rng);
    const PlanResult planned = plan_trajectory({spec, lim});
    ASSERT_EQ(planned.outcome, PlanOutcome::kPlanned) << "case " << c << ": " << planned.status.message;
    const Trajectory& t = planned.trajectory;
    const CompositePath& path = planned.built.path;
    ASSERT_TRUE(testing::TrajectoryWithinLimits(t, lim)) << "case " << c;
    const auto consistent = testing::KinematicallyConsistent(t, lim);
    ASSERT_TRUE(consistent) << "case " << c;
    ASSERT_NEAR(t.samples.back().t_s, planned.profile.duration_s, 1e-12 * planned.profile.duration_s);
    ASSERT_NEAR(t.samples.back().s_m, path.length(), 1e-9);
    ASSERT_NEAR(t.samples.back().x_m, path.end_pose().x_m, 1e-9);
  }
}

}  // namespace
}  // namespace huygens
