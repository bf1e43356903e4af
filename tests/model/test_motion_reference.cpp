// model/motion_reference.hpp: the row conversion of MotionState, and ReferencePath::project on a path given in closed
// form (a circle of radius 2 about the origin, s = 2 phi), independent of the planner.
#include "huygens/model/motion_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace huygens {
namespace {

TEST(MotionState, RowConversionKeepsEveryRowField) {
  const TrajectorySample row{0.5, 1.25, -2.0, 3.0, 7.5, 0.25, 0.1, -0.2, 0.3, -0.4};
  const TrajectorySample back = to_sample(from_sample(row));
  EXPECT_EQ(back.t_s, row.t_s);
  EXPECT_EQ(back.s_m, row.s_m);
  EXPECT_EQ(back.x_m, row.x_m);
  EXPECT_EQ(back.y_m, row.y_m);
  EXPECT_EQ(back.theta_rad, row.theta_rad);
  EXPECT_EQ(back.kappa_per_m, row.kappa_per_m);
  EXPECT_EQ(back.v_mps, row.v_mps);
  EXPECT_EQ(back.a_mps2, row.a_mps2);
  EXPECT_EQ(back.omega_radps, row.omega_radps);
  EXPECT_EQ(back.alpha_radps2, row.alpha_radps2);
}

class Circle final : public ReferencePath {
 public:
  double length_m() const override { return 2.0 * M_PI * kR; }
  MotionState at_arc_length(double s) const override {
    MotionState m;
    m.s_m = std::fmin(std::fmax(s, 0.0), length_m());
    const double phi = m.s_m / kR;
    m.pose = {kR * std::sin(phi), kR * (1.0 - std::cos(phi)), phi};  // CCW from the origin, heading 0
    m.kappa_per_m = 1.0 / kR;
    m.heading_change_rad = phi;
    return m;
  }
  Pose2 start_pose() const override { return at_arc_length(0.0).pose; }
  Pose2 end_pose() const override { return at_arc_length(length_m()).pose; }
  Pose2 travel_end_pose() const override { return end_pose(); }
  double max_abs_kappa_per_m() const override { return 1.0 / kR; }
  bool turns_in_place() const override { return false; }
  static constexpr double kR = 2.0;
};

TEST(ReferencePath, ProjectFindsTheNearestPointInTheWindow) {
  const Circle c;
  for (double phi : {0.3, 1.0, 2.5}) {
    // A point 0.1 m outside the circle at angle phi (centre (0, 2)): its nearest path point is at s = R phi.
    const Pose2 p{(Circle::kR + 0.1) * std::sin(phi), Circle::kR - (Circle::kR + 0.1) * std::cos(phi), 0.0};
    EXPECT_NEAR(c.project(p, Circle::kR * phi - 0.5, Circle::kR * phi + 0.7), Circle::kR * phi, 1e-6) << phi;
  }
  // The window is clamped to the path and an empty window gives its (clamped) start.
  EXPECT_EQ(c.project({0.0, 0.0, 0.0}, 1.0, 0.5), 1.0);
  EXPECT_NEAR(c.project({0.0, -1.0, 0.0}, -3.0, 0.5), 0.0, 1e-6);
}

}  // namespace
}  // namespace huygens
