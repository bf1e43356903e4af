// Lane changes in closed form (lane_change.hpp) against the construction they replaced, kept here as the
// reference: bisection of offset/length = Y(theta_m)/X(theta_m) on the end point of the exact four-clothoid
// CompositePath, then l = length / X(theta_m).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "huygens/planner/composite_path.hpp"
#include "huygens/planner/lane_change.hpp"

namespace huygens {
namespace {

constexpr double kMaxPeakHeading = 0.45 * M_PI;

std::vector<PieceDesc> unit_pieces(double theta_m) {
  std::vector<PieceDesc> out(4);
  const double k0[4] = {0.0, theta_m, 0.0, -theta_m};
  const double sg[4] = {theta_m, -theta_m, -theta_m, theta_m};
  for (int i = 0; i < 4; ++i) {
    out[i].length_m = 1.0;
    out[i].kappa0_per_m = k0[i];
    out[i].sigma_per_m2 = sg[i];
  }
  return out;
}

Pose2 unit_end(double theta_m) { return CompositePath({}, unit_pieces(theta_m)).end_pose(); }

/// The previous construction: (peak heading, piece length) by bisection to the last floating-point step.
std::pair<double, double> bisection(double offset_m, double length_m) {
  const double target = std::abs(offset_m) / length_m;
  double lo = 0.0, hi = kMaxPeakHeading;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    const Pose2 e = unit_end(mid);
    (e.y_m / e.x_m < target ? lo : hi) = mid;
  }
  const double theta_m = 0.5 * (lo + hi);
  return {theta_m, length_m / unit_end(theta_m).x_m};
}

TEST(LaneChange, ClosedFormMatchesTheBisectionOnTheExactGeometry) {
  const double edge = lane_change_max_ratio();
  std::vector<double> ratios{1e-6, 1e-3, 0.01, 0.1, 0.25, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85, 0.854};
  ratios.push_back(edge * (1.0 - 1e-9));  // the feasibility edge
  for (double length : {1e-3, 1.0, 2.0, 150.0})
    for (double ratio : ratios)
      for (double sign : {1.0, -1.0}) {
        const double offset = sign * ratio * length;
        const std::array<PieceDesc, 4> p = lane_change_pieces(offset, length, 3);
        const auto [theta_ref, l_ref] = bisection(offset, length);
        const double theta = std::abs(p[1].kappa0_per_m) * p[0].length_m;
        const std::string where = "ratio " + std::to_string(ratio) + " length " + std::to_string(length);
        ASSERT_NEAR(theta, theta_ref, 4e-15 * theta_ref) << where;
        ASSERT_NEAR(p[0].length_m, l_ref, 4e-15 * l_ref) << where;
        for (const PieceDesc& d : p) {
          EXPECT_EQ(d.segment_index, 3);
          EXPECT_EQ(d.length_m, p[0].length_m);
          EXPECT_EQ(std::abs(d.sigma_per_m2), std::abs(p[1].kappa0_per_m) / p[0].length_m);
        }
        EXPECT_EQ(p[1].kappa0_per_m > 0.0, offset > 0.0) << where;
        // The exact geometry ends at (length, offset) with the heading unchanged.
        const Pose2 end = CompositePath({}, std::vector<PieceDesc>(p.begin(), p.end())).end_pose();
        EXPECT_NEAR(end.x_m, length, 2e-15 * length) << where;
        EXPECT_NEAR(end.y_m, offset, 2e-15 * length) << where;
        EXPECT_NEAR(end.theta_rad, 0.0, 1e-15) << where;
      }
}

TEST(LaneChange, TheFeasibilityEdgeIsTheChordAtHalfTheLargestPeakHeading) {
  // The chord of the unit shape points along theta_m / 2, so the largest ratio is tan(theta_max / 2).
  const Pose2 e = unit_end(kMaxPeakHeading);
  EXPECT_NEAR(lane_change_max_ratio(), e.y_m / e.x_m, 1e-15);
  EXPECT_NEAR(lane_change_max_ratio(), 0.85408068546347, 1e-13);  // tan(40.5 deg)
  std::string why;
  EXPECT_TRUE(lane_change_feasible(0.999 * lane_change_max_ratio() * 2.0, 2.0, &why));
  EXPECT_FALSE(lane_change_feasible(1.001 * lane_change_max_ratio() * 2.0, 2.0, &why));
  EXPECT_NE(why.find("is too large for length 2 m (at most 0.854081 x length"), std::string::npos) << why;
  EXPECT_FALSE(lane_change_feasible(0.5, -1.0, &why));
  EXPECT_EQ(why, "length -1 m must be positive");
  EXPECT_FALSE(lane_change_feasible(NAN, 1.0, &why));
  EXPECT_NE(why.find("must be finite and non-zero"), std::string::npos) << why;
}

}  // namespace
}  // namespace huygens
