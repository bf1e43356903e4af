// Odometry (eqs. 5-6) is exact on straight and constant-curvature motion.
#include <gtest/gtest.h>

#include <cmath>

#include "huygens/estimation/odometry.hpp"

namespace huygens {
namespace {

const DiffDriveGeometry kRobot{0.05, 0.4};

TEST(Odometry, ExactOnAStraightLine) {
  Odometry odo(kRobot, {1.0, 2.0, 0.3}, 0.0, 0.0);
  const double dphi = 0.7;
  Pose2 p;
  for (int k = 1; k <= 100; ++k) p = odo.update(k * dphi, k * dphi);
  const double dist = 100 * dphi * kRobot.wheel_radius_m;
  EXPECT_NEAR(p.x_m, 1.0 + dist * std::cos(0.3), 1e-12);
  EXPECT_NEAR(p.y_m, 2.0 + dist * std::sin(0.3), 1e-12);
  EXPECT_NEAR(p.theta_rad, 0.3, 1e-15);
}

TEST(Odometry, ExactOnACircleWhateverTheStepSize) {
  // Constant wheel speeds: a circle of radius r = l_A/2 (wR + wL)/(wR - wL) about the centre (0, r).
  const double wl = 1.0, wr = 1.5;
  const double r = 0.5 * kRobot.track_width_m * (wr + wl) / (wr - wl);
  for (double dt : {0.001, 0.02, 0.5}) {
    Odometry odo(kRobot, {0.0, 0.0, 0.0}, 0.0, 0.0);
    Pose2 p;
    const int n = static_cast<int>(std::lround(10.0 / dt));
    for (int k = 1; k <= n; ++k) p = odo.update(wl * k * dt, wr * k * dt);
    const double theta = kRobot.wheel_radius_m * (wr - wl) / kRobot.track_width_m * n * dt;
    EXPECT_NEAR(p.theta_rad, theta, 1e-12) << dt;
    EXPECT_NEAR(p.x_m, r * std::sin(theta), 1e-12) << dt;
    EXPECT_NEAR(p.y_m, r * (1.0 - std::cos(theta)), 1e-12) << dt;
  }
}

TEST(Odometry, TurnInPlaceChangesOnlyTheHeading) {
  const Pose2 p = odometry_update({1.0, 1.0, 0.0}, kRobot, -2.0, 2.0);
  EXPECT_NEAR(p.x_m, 1.0, 1e-15);
  EXPECT_NEAR(p.y_m, 1.0, 1e-15);
  EXPECT_NEAR(p.theta_rad, 2 * 2.0 * kRobot.wheel_radius_m / kRobot.track_width_m, 1e-15);
}

}  // namespace
}  // namespace huygens
