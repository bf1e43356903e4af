// The shipped cluttered map (examples/map_circles.yaml) must be cluttered where it matters: the straight start-goal
// segment is blocked, so a route has to weave (docs/trajectory_optimisation.md: the earlier field left the diagonal
// nearly free, which bounded any refinement to 1.98 %).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "huygens/scenario/scenario.hpp"
#include "huygens/planner/obstacle_map.hpp"

namespace huygens {
namespace {

TEST(ShippedMaps, CirclesMapBlocksTheStraightStartGoalSegment) {
  const ScenarioResult r = load_scenario_file(std::string(HUYGENS_SOURCE_DIR) + "/examples/map_circles.yaml");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_TRUE(r.scenario.route.has_value());
  const ObstacleMap& map = r.scenario.route->map;
  const Pose2 a = r.scenario.path.start, b = r.scenario.route->goal;
  const double required = required_distance(map, r.scenario.robot.footprint_radius());
  constexpr int kSamples = 10000;  // 1.2 mm apart on the 12.2 m diagonal
  int blocked = 0;                 // samples where the footprint would not fit
  for (int i = 0; i <= kSamples; ++i) {
    const double f = static_cast<double>(i) / kSamples;
    const Point2 p{a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m)};
    if (nearest_distance(map, p).distance_m < required) ++blocked;
  }
  EXPECT_GT(blocked, kSamples / 10);  // three circles on the line: well over a tenth of it is blocked
  // Neither heading points along the segment (the earlier map had both at its 45 degrees).
  const double along = std::atan2(b.y_m - a.y_m, b.x_m - a.x_m);
  EXPECT_GT(std::abs(a.theta_rad - along), 0.5);
  EXPECT_GT(std::abs(b.theta_rad - along), 0.5);
}

}  // namespace
}  // namespace huygens
