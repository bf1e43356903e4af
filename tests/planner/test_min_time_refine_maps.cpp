// The minimum-time refinement on the OMPL issue's seeded random maps (tests/support/random_maps.hpp): warm start =
// the route's composite-path trajectory; every refinement converges and is within limits, collision-free (certified
// and by the independent distance of random_maps.hpp) and never slower than its warm start; the same inputs give
// the same trajectory. HUYGENS_RANDOM_CASES=N scales the campaign.
#include <gtest/gtest.h>

#include <cmath>

#include "huygens/planner/min_time_refine.hpp"
#include "huygens/planner/plan_trajectory.hpp"
#include "support/random_maps.hpp"
#include "support/refine_checks.hpp"

namespace huygens {
namespace {

const Limits kLimits{0.2, 0.2, M_PI / 4, M_PI / 4};  // the planned-trajectories paper's robot, as the route tests
constexpr int kMaps = 8;

/// The route's trajectory on map `seed` (empty when the map has no route).
Trajectory route_trajectory(const testing::RandomMapCase& c, std::uint32_t seed) {
  RoutePlannerOptions o;
  o.iterations = 1500;
  o.time_budget_s = 60.0;  // a cap only: the runs stop on the iteration count
  o.seed = seed;
  const PlanResult r = plan_trajectory({RouteSearch{{c.map, c.start, c.goal, c.footprint_radius_m}, o}, kLimits});
  if (!r.route->result.status.ok()) return {};
  EXPECT_EQ(r.outcome, PlanOutcome::kPlanned) << r.status.message;
  return r.trajectory;
}

TEST(RefineMinTimeMaps, RefinementsAreValidCollisionFreeAndNeverSlower) {
  const int cases = testing::random_case_count(kMaps);
  int refined = 0, gained = 0;
  double total_share = 0.0;
  for (int seed = 1; seed <= cases; ++seed) {
    const testing::RandomMapCase c = testing::random_map(static_cast<std::uint64_t>(seed));
    const Trajectory warm = route_trajectory(c, static_cast<std::uint32_t>(seed));
    if (warm.empty()) continue;  // an enclosed start or goal: the route tests cover that
    RefineOptions o;
    o.intervals = 60;
    const RefineResult r = refine_min_time(warm, kLimits, o, RefineClearance{c.map, c.footprint_radius_m});
    ++refined;
    if (testing::check_refinement(r, kLimits, &c.map, c.footprint_radius_m, "map seed " + std::to_string(seed)) ==
        testing::RefineOutcome::kGained) {
      ++gained;
      total_share += 1.0 - r.duration_s / r.warm_start_duration_s;
    }
  }
  ASSERT_GT(refined, 0);
  EXPECT_GE(3 * gained, 2 * refined) << gained << " of " << refined << " refinements gained time";
  RecordProperty("refined", refined);
  RecordProperty("gained", gained);
  RecordProperty("mean_time_gained_share", std::to_string(gained ? total_share / gained : 0.0));
}

TEST(RefineMinTimeMaps, SameInputsGiveTheSameTrajectory) {
  const testing::RandomMapCase c = testing::random_map(4);
  const Trajectory warm = route_trajectory(c, 4);
  ASSERT_FALSE(warm.empty());
  RefineOptions o;
  o.intervals = 40;
  const RefineClearance clearance{c.map, c.footprint_radius_m};
  const RefineResult a = refine_min_time(warm, kLimits, o, clearance), b = refine_min_time(warm, kLimits, o, clearance);
  ASSERT_TRUE(a.status.ok()) << a.status.message;
  ASSERT_EQ(a.trajectory.samples.size(), b.trajectory.samples.size());
  for (std::size_t i = 0; i < a.trajectory.samples.size(); ++i) {
    const TrajectorySample &p = a.trajectory.samples[i], &q = b.trajectory.samples[i];
    ASSERT_TRUE(p.t_s == q.t_s && p.x_m == q.x_m && p.y_m == q.y_m && p.theta_rad == q.theta_rad &&
                p.v_mps == q.v_mps && p.omega_radps == q.omega_radps && p.a_mps2 == q.a_mps2 &&
                p.alpha_radps2 == q.alpha_radps2)
        << "row " << i;
  }
}

}  // namespace
}  // namespace huygens
