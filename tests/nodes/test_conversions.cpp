// Between ROS 2 messages and huygens' planar types: time stamps, twists, yaw quaternions, poses (unwrapped headings),
// odometry, wheel joint states and paths.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "huygens/nodes/conversions.hpp"
#include "support/random_cases.hpp"

namespace {

using namespace huygens;
using namespace huygens::nodes;

constexpr double kStampTol_s = 0.5e-9;  // half a nanosecond: the rounding of to_time_msg
constexpr double kAngleTol_rad = 1e-12;

TEST(Conversions, TimeStampsSplitIntoSecondsAndNanoseconds) {
  struct Case {
    double t;
    std::int32_t sec;
    std::uint32_t nanosec;
  };
  for (const Case& c : {Case{0.0, 0, 0}, Case{1.5, 1, 500000000u}, Case{-0.25, -1, 750000000u},
                        Case{1.9999999999, 2, 0u}, Case{1797597638.25, 1797597638, 250000000u}}) {
    const msg::Time t = to_time_msg(c.t);
    EXPECT_EQ(t.sec, c.sec) << c.t;
    EXPECT_EQ(t.nanosec, c.nanosec) << c.t;
  }
  EXPECT_EQ(to_time_msg(3e9).sec, std::numeric_limits<std::int32_t>::max());  // saturates
  EXPECT_EQ(to_time_msg(-3e9).sec, std::numeric_limits<std::int32_t>::min());
  EXPECT_EQ(to_time_msg(std::nan("")).sec, std::numeric_limits<std::int32_t>::min());
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-1e4, 1e4);
  for (int i = 0; i < huygens::testing::random_case_count(2000); ++i) {
    const double t = u(rng);
    const msg::Time m = to_time_msg(t);
    EXPECT_LT(m.nanosec, 1000000000u);
    EXPECT_NEAR(to_seconds(m), t, kStampTol_s + std::abs(t) * 1e-15) << t;
  }
}

TEST(Conversions, TwistIsForwardSpeedAndYawRate) {
  const msg::Twist m = to_twist_msg({0.3, -0.7});
  EXPECT_EQ(m.linear.x, 0.3);
  EXPECT_EQ(m.angular.z, -0.7);
  EXPECT_EQ(m.linear.y, 0.0);
  EXPECT_EQ(m.angular.x, 0.0);
  msg::Twist lateral = m;
  lateral.linear.y = 5.0;  // a diff drive cannot follow it
  const Twist t = to_twist(lateral);
  EXPECT_EQ(t.v_mps, 0.3);
  EXPECT_EQ(t.omega_radps, -0.7);
}

TEST(Conversions, YawSurvivesTheQuaternion) {
  for (double yaw = -M_PI + 0.001; yaw < M_PI; yaw += 0.01) {
    const msg::Quaternion q = yaw_to_quaternion(yaw);
    EXPECT_NEAR(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w, 1.0, kAngleTol_rad);
    EXPECT_NEAR(quaternion_to_yaw(q), yaw, kAngleTol_rad) << yaw;
    msg::Quaternion scaled{};
    scaled.x = 3 * q.x, scaled.y = 3 * q.y, scaled.z = 3 * q.z, scaled.w = 3 * q.w;  // not normalised
    EXPECT_NEAR(quaternion_to_yaw(scaled), yaw, kAngleTol_rad) << yaw;
  }
  EXPECT_EQ(quaternion_to_yaw(yaw_to_quaternion(M_PI)), M_PI);  // (-pi, pi]
  msg::Quaternion zero{};
  zero.w = 0.0;
  EXPECT_EQ(quaternion_to_yaw(zero), 0.0);
  // A 90 degree roll does not change the yaw of a level heading.
  msg::Quaternion roll{};
  roll.x = std::sin(M_PI / 4), roll.w = std::cos(M_PI / 4);
  EXPECT_NEAR(quaternion_to_yaw(roll), 0.0, kAngleTol_rad);
}

TEST(Conversions, PoseHeadingStaysOnTheNearestBranch) {
  const msg::Pose m = to_pose_msg({1.0, -2.0, 10.0});  // 10 rad: wrapped in the quaternion
  EXPECT_EQ(m.position.x, 1.0);
  EXPECT_EQ(m.position.y, -2.0);
  EXPECT_EQ(m.position.z, 0.0);
  EXPECT_NEAR(to_pose2(m).theta_rad, 10.0 - 4 * M_PI, kAngleTol_rad);
  EXPECT_NEAR(to_pose2(m, 9.0).theta_rad, 10.0, kAngleTol_rad);
  // A stream of poses turning 5 full turns comes back unwrapped when each uses the previous heading.
  double theta = 0.0;
  for (int k = 1; k <= 500; ++k) {
    const double truth = k * 0.0628;
    theta = to_pose2(to_pose_msg({0.0, 0.0, truth}), theta).theta_rad;
    ASSERT_NEAR(theta, truth, 1e3 * kAngleTol_rad) << k;
  }
}

TEST(Conversions, OdometryRoundTrip) {
  const PlanarOdometry o{12.25, {1.0, 2.0, -3.0}, {0.4, 0.1}};
  const msg::Odometry m = to_odometry_msg(o);
  EXPECT_EQ(m.header.frame_id, "odom");
  EXPECT_EQ(m.child_frame_id, "base_link");
  EXPECT_EQ(m.header.stamp.sec, 12);
  EXPECT_EQ(m.twist.twist.linear.x, 0.4);
  const PlanarOdometry back = to_planar_odometry(m, -3.0);
  EXPECT_EQ(back.t_s, 12.25);
  EXPECT_EQ(back.pose.x_m, 1.0);
  EXPECT_NEAR(back.pose.theta_rad, -3.0, kAngleTol_rad);
  EXPECT_EQ(back.twist.omega_radps, 0.1);
  EXPECT_EQ(to_odometry_msg(o, {"map", "robot1/base_link"}).child_frame_id, "robot1/base_link");
}

TEST(Conversions, WheelJointsByName) {
  const WheelJoints j{3.5, 1.25, -2.5, {0.5, -0.75}};
  msg::JointState m = to_joint_state_msg(j);
  ASSERT_EQ(m.name.size(), 2u);
  EXPECT_EQ(m.name[0], "left_wheel_joint");
  EXPECT_TRUE(m.effort.empty());
  // Another order and an extra joint: found by name.
  m.name = {"caster", m.name[1], m.name[0]};
  m.position = {9.0, m.position[1], m.position[0]};
  m.velocity = {9.0, m.velocity[1], m.velocity[0]};
  WheelJoints back;
  ASSERT_TRUE(to_wheel_joints(m, {}, &back).ok());
  EXPECT_EQ(back.t_s, 3.5);
  EXPECT_EQ(back.left_rad, 1.25);
  EXPECT_EQ(back.right_rad, -2.5);
  EXPECT_EQ(back.speeds.left_radps, 0.5);
  EXPECT_EQ(back.speeds.right_radps, -0.75);
  const Status missing = to_wheel_joints(m, {"left", "right_wheel_joint"}, &back);
  EXPECT_EQ(missing.code, StatusCode::kBadInput);
  EXPECT_NE(missing.message.find("'left'"), std::string::npos) << missing.message;
  m.velocity.resize(1);
  EXPECT_EQ(to_wheel_joints(m, {}, &back).code, StatusCode::kBadInput);
}

TEST(Conversions, PathOfPlanarPoses) {
  const msg::Path p = to_path_msg(2.0, "map", {{0, 0, 0}, {1, 0, 0.5}, {2, 1, 1.0}});
  ASSERT_EQ(p.poses.size(), 3u);
  EXPECT_EQ(p.header.frame_id, "map");
  EXPECT_EQ(p.poses[2].header.stamp.sec, 2);
  EXPECT_EQ(p.poses[2].header.frame_id, "map");
  EXPECT_EQ(p.poses[1].pose.position.x, 1.0);
  EXPECT_NEAR(quaternion_to_yaw(p.poses[2].pose.orientation), 1.0, kAngleTol_rad);
}

}  // namespace
