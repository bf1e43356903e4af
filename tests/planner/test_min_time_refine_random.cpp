// Seeded campaign of the minimum-time refinement on random composite paths among random circle obstacles placed
// clear of the path (maps built here until the OMPL issue's seeded maps are merged): every refinement converges and is
// within the limits, kinematically consistent, certified clear and faster than its warm start, or (at most a third of
// the cases) its warm start is already time-optimal and is kept.
// HUYGENS_RANDOM_CASES=N scales it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "huygens/planner/min_time_refine.hpp"
#include "huygens/planner/plan_trajectory.hpp"
#include "support/random_paths.hpp"
#include "support/refine_checks.hpp"

namespace huygens {
namespace {

/// Circles of radius 0.1..0.4 m in the path's bounding box (+1 m), kept only where they leave `required` + 5 cm
/// around every row of the warm start; the map's walls 1 m beyond the box.
ObstacleMap random_map_around(const Trajectory& warm, double required, std::mt19937_64& rng) {
  ObstacleMap map;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const TrajectorySample& s : warm.samples) {
    x0 = std::min(x0, s.x_m), x1 = std::max(x1, s.x_m), y0 = std::min(y0, s.y_m), y1 = std::max(y1, s.y_m);
  }
  map.x_min_m = x0 - 1.0, map.x_max_m = x1 + 1.0, map.y_min_m = y0 - 1.0, map.y_max_m = y1 + 1.0;
  std::uniform_real_distribution<double> ux(map.x_min_m, map.x_max_m), uy(map.y_min_m, map.y_max_m), ur(0.1, 0.4);
  for (int i = 0; i < 40 && map.circles.size() < 12; ++i) {
    const CircleObstacle c{ux(rng), uy(rng), ur(rng)};
    bool clear = true;
    for (const TrajectorySample& s : warm.samples) {
      clear = clear && std::hypot(s.x_m - c.x_m, s.y_m - c.y_m) - c.radius_m >= required + 0.05;
    }
    if (clear) map.circles.push_back(c);
  }
  return map;
}

TEST(RefineMinTimeRandom, RefinementsAreValidClearAndFaster) {
  std::mt19937_64 rng(20261214);
  const int cases = testing::random_case_count(6);
  int with_obstacles = 0, not_gained = 0;
  for (int i = 0; i < cases; ++i) {
    const Limits limits = testing::random_limits(rng);
    const PathSpec spec = testing::random_path_spec(rng, 4);
    const PlanResult planned = plan_trajectory({spec, limits});
    ASSERT_EQ(planned.outcome, PlanOutcome::kPlanned) << planned.status.message;
    const Trajectory& warm = planned.trajectory;
    RefineClearance clearance;
    clearance.footprint_radius_m = 0.1;
    clearance.map = random_map_around(warm, clearance.footprint_radius_m, rng);
    with_obstacles += clearance.map.circles.empty() ? 0 : 1;
    RefineOptions o;
    o.intervals = 40;
    const RefineResult r = refine_min_time(warm, limits, o, clearance);
    const std::string label = "case " + std::to_string(i);
    if (testing::check_refinement(r, limits, &clearance.map, clearance.footprint_radius_m, label) ==
        testing::RefineOutcome::kKept) {
      ++not_gained;
    }
  }
  EXPECT_GT(with_obstacles, 0);  // the campaign does exercise clearance constraints
  EXPECT_LE(3 * not_gained, cases) << not_gained << " of " << cases << " cases gained nothing";
}

}  // namespace
}  // namespace huygens
