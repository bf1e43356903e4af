// JointState bags <-> WheelLog: exact round trip on the nanosecond grid, stamps or receive times, torque or
// current, joints by name or by the two-joint rule, and every bad message rejected naming bag, topic, index, field.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "huygens/estimation/synthetic_log.hpp"
#include "huygens/model/pose.hpp"
#include "huygens/rosbag2/joint_state_log.hpp"
#include "rosbag2/rosbag2_testing.hpp"
#include "support/identify_cases.hpp"
#include "support/temp_dir.hpp"

namespace huygens::rosbag2 {
namespace {

/// A 5 s synthetic log whose times are whole nanoseconds (t = n / 1e9, as a ROS 2 clock gives them).
WheelLog nanosecond_log(std::uint64_t seed = 3) {
  WheelLog log;
  EXPECT_TRUE(simulate_log(testing::wheel_robot(), testing::log_options(seed, 4096.0, 5.0), &log).ok());
  for (double& t : log.t_s) t = std::round(t * 1e9) / 1e9;
  return log;
}

void expect_same_log(const WheelLog& a, const WheelLog& b) {
  EXPECT_EQ(a.t_s, b.t_s);
  EXPECT_EQ(a.phi_left_rad, b.phi_left_rad);
  EXPECT_EQ(a.phi_right_rad, b.phi_right_rad);
  EXPECT_EQ(a.tau_left_Nm, b.tau_left_Nm);
  EXPECT_EQ(a.tau_right_Nm, b.tau_right_Nm);
}

/// Writes JointStates given as they are (bad ones included) with BagWriter, received in the order given: message k
/// at its stamp + `delay_ns`, or at 1 ms + k us when `delay_ns` < 0.
std::string write_states(const testing::TempDir& tmp, const std::string& name,
                         const std::vector<msg::JointState>& states, std::int64_t delay_ns = -1,
                         const char* type = msg::JointState::kTypeName) {
  const std::string dir = tmp.file(name);
  BagWriter w;
  EXPECT_TRUE(w.open(dir).ok());
  EXPECT_TRUE(w.add_topic({"/joint_states", type, "cdr", "", ""}).ok());
  std::int64_t k = 0;
  for (const msg::JointState& js : states) {
    const std::int64_t received = delay_ns < 0 ? 1000000 + 1000 * k++ : msg::to_nanoseconds(js.header.stamp) + delay_ns;
    EXPECT_TRUE(w.write_message("/joint_states", received, js).ok());
  }
  EXPECT_TRUE(w.close().ok());
  return dir;
}

msg::JointState state(std::int32_t sec, std::uint32_t nanosec, std::vector<std::string> names,
                      std::vector<double> position, std::vector<double> effort) {
  msg::JointState js;
  js.header.stamp = {sec, nanosec};
  js.name = std::move(names);
  js.position = std::move(position);
  js.effort = std::move(effort);
  return js;
}

TEST(JointStateLog, RoundTripIsExactOnTheNanosecondGrid) {
  testing::TempDir tmp("rosbag2_js_round_trip");
  const WheelLog log = nanosecond_log();
  ASSERT_GT(log.size(), 400u);
  for (const std::int64_t origin : {std::int64_t{0}, std::int64_t{1700000000123456789}}) {
    JointStateWriteOptions w;
    w.time_origin_ns = origin;
    const std::string dir = tmp.file("bag" + std::to_string(origin));
    ASSERT_TRUE(write_joint_state_bag(dir, log, w).ok());
    WheelLog back;
    JointStateReadOptions r;
    r.counts_per_rev = 4096.0;
    JointStateLogInfo info;
    const Status s = read_joint_state_log(dir, r, &back, &info);
    ASSERT_TRUE(s.ok()) << s.message;
    expect_same_log(back, log);
    EXPECT_EQ(back.angle_resolution_rad, log.angle_resolution_rad);
    EXPECT_EQ(info.left_joint, "left_wheel_joint");
    EXPECT_EQ(info.right_joint, "right_wheel_joint");
    EXPECT_EQ(info.time_origin_ns, origin);  // the first stamp: t_0 = 0
    EXPECT_EQ(info.messages, log.size());
  }
}

TEST(JointStateLog, TimesOffTheGridMoveByAtMostHalfANanosecond) {
  testing::TempDir tmp("rosbag2_js_off_grid");
  WheelLog log;
  ASSERT_TRUE(simulate_log(testing::wheel_robot(), testing::log_options(4, 4096.0, 5.0), &log).ok());
  ASSERT_TRUE(write_joint_state_bag(tmp.file("bag"), log, {}).ok());
  WheelLog back;
  ASSERT_TRUE(read_joint_state_log(tmp.file("bag"), {}, &back).ok());
  ASSERT_EQ(back.size(), log.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < log.size(); ++k) worst = std::max(worst, std::abs(back.t_s[k] - log.t_s[k]));
  EXPECT_LE(worst, 0.5e-9 + 1e-15);  // the ns rounding, plus the doubles' own rounding at t < 5 s
  EXPECT_GT(worst, 0.0);             // they do move: simulate_log's jittered times are not on the grid
  EXPECT_EQ(back.phi_left_rad, log.phi_left_rad);
  EXPECT_EQ(back.tau_right_Nm, log.tau_right_Nm);
}

TEST(JointStateLog, StampOrReceiveTimeTorqueOrCurrent) {
  testing::TempDir tmp("rosbag2_js_options");
  std::vector<msg::JointState> states;
  for (int k = 0; k < 5; ++k)
    states.push_back(
        state(100, static_cast<std::uint32_t>(k * 10000000), {"l", "r"}, {0.1 * k, -0.1 * k}, {1.0, -2.0}));
  const std::string dir = write_states(tmp, "bag", states, 2500);  // received 2.5 us after the stamp
  JointStateReadOptions o;
  WheelLog log;
  ASSERT_TRUE(read_joint_state_log(dir, o, &log).ok());
  EXPECT_EQ(log.t_s, (std::vector<double>{0.0, 0.01, 0.02, 0.03, 0.04}));
  o.time_source = StampSource::kReceiveTime;
  o.time_origin_ns = std::int64_t{100} * 1000000000;
  ASSERT_TRUE(read_joint_state_log(dir, o, &log).ok());
  EXPECT_EQ(log.t_s[0], 2500e-9);
  EXPECT_EQ(log.t_s[4], 40002500 / 1e9);
  o = {};
  o.effort = EffortUnit::kCurrent;
  o.motor_constant_Nm_per_A = 0.25;
  ASSERT_TRUE(read_joint_state_log(dir, o, &log).ok());
  EXPECT_EQ(log.tau_left_Nm[0], 0.25);
  EXPECT_EQ(log.tau_right_Nm[0], -0.5);
  o.motor_constant_Nm_per_A = 0.0;
  EXPECT_NE(read_joint_state_log(dir, o, &log).message.find("needs motor_constant_Nm_per_A > 0"), std::string::npos);
  o = {};
  o.counts_per_rev = 1024;
  ASSERT_TRUE(read_joint_state_log(dir, o, &log).ok());
  EXPECT_EQ(log.angle_resolution_rad, kTwoPi / 1024);
}

TEST(JointStateLog, JointsByNameInAnyOrderOrByTheTwoJointRule) {
  testing::TempDir tmp("rosbag2_js_names");
  // Three joints, the order changing between messages: picked by name.
  const std::string three = write_states(tmp, "three",
                                         {state(1, 0, {"caster", "wl", "wr"}, {9, 1, 2}, {9, 3, 4}),
                                          state(2, 0, {"wr", "caster", "wl"}, {20, 9, 10}, {40, 9, 30})});
  JointStateReadOptions o;
  o.left_joint = "wl";
  o.right_joint = "wr";
  WheelLog log;
  ASSERT_TRUE(read_joint_state_log(three, o, &log).ok());
  EXPECT_EQ(log.phi_left_rad, (std::vector<double>{1, 10}));
  EXPECT_EQ(log.phi_right_rad, (std::vector<double>{2, 20}));
  EXPECT_EQ(log.tau_left_Nm, (std::vector<double>{3, 30}));
  EXPECT_EQ(log.tau_right_Nm, (std::vector<double>{4, 40}));
  // Without names: exactly two joints, by their names when they say left and right ...
  JointStateLogInfo info;
  const std::string swapped = write_states(tmp, "swapped",
                                           {state(1, 0, {"wheel_right_joint", "wheel_left_joint"}, {2, 1}, {4, 3}),
                                            state(2, 0, {"wheel_right_joint", "wheel_left_joint"}, {2, 1}, {4, 3})});
  ASSERT_TRUE(read_joint_state_log(swapped, {}, &log, &info).ok());
  EXPECT_EQ(info.left_joint, "wheel_left_joint");
  EXPECT_EQ(log.phi_left_rad[0], 1);
  EXPECT_EQ(log.tau_right_Nm[0], 4);
  // ... else in the order [left, right].
  const std::string plain =
      write_states(tmp, "plain", {state(1, 0, {"a", "b"}, {1, 2}, {3, 4}), state(2, 0, {"a", "b"}, {1, 2}, {3, 4})});
  ASSERT_TRUE(read_joint_state_log(plain, {}, &log, &info).ok());
  EXPECT_EQ(info.left_joint, "a");
  EXPECT_EQ(log.phi_right_rad[0], 2);
  const std::string many = write_states(tmp, "many", {state(1, 0, {"a", "b", "c"}, {1, 2, 3}, {4, 5, 6})});
  EXPECT_NE(read_joint_state_log(many, {}, &log).message.find("give the left and right joint names"),
            std::string::npos);
}

TEST(JointStateLog, BadMessagesAreRejectedNamingBagTopicIndexAndField) {
  testing::TempDir tmp("rosbag2_js_bad");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const msg::JointState good0 = state(1, 0, {"l", "r"}, {0, 0}, {0, 0}),
                        good1 = state(1, 10, {"l", "r"}, {0, 0}, {0, 0});
  msg::JointState bad_velocity = state(1, 20, {"l", "r"}, {0, 0}, {0, 0});
  bad_velocity.velocity = {1.0};
  struct Case {
    msg::JointState third;
    const char* where;
  };
  const Case cases[] = {
      {state(1, 20, {"l", "x"}, {0, 0}, {0, 0}), "/joint_states[2].name: joint 'r' missing (joints: 'l', 'x')"},
      {state(1, 20, {"l", "r"}, {0, nan}, {0, 0}), "/joint_states[2].position[1]: value is not finite (nan)"},
      {state(1, 20, {"l", "r"}, {0, 0}, {INFINITY, 0}), "/joint_states[2].effort[0]: value is not finite (inf)"},
      {state(1, 10, {"l", "r"}, {0, 0}, {0, 0}), "/joint_states[2].header.stamp: 1000000010 ns is not after"},
      {state(1, 5, {"l", "r"}, {0, 0}, {0, 0}), "/joint_states[2].header.stamp: 1000000005 ns is not after"},
      {state(1, 20, {"l", "r"}, {0, 0}, {}), "/joint_states[2].effort: 0 values for 2 joints"},
      {state(1, 20, {"l", "r"}, {0}, {0, 0}), "/joint_states[2].position: 1 values for 2 joints"},
      {bad_velocity, "/joint_states[2].velocity: 1 values for 2 joints"},
      {state(1, 1000000000, {"l", "r"}, {0, 0}, {0, 0}), "/joint_states[2].header.stamp.nanosec: 1000000000"},
  };
  int k = 0;
  for (const Case& c : cases) {
    const std::string name = "case" + std::to_string(k++);
    const std::string dir = write_states(tmp, name, {good0, good1, c.third});
    WheelLog log;
    const Status s = read_joint_state_log(dir, {}, &log);
    EXPECT_EQ(s.code, StatusCode::kBadInput);
    EXPECT_EQ(s.message.rfind(dir + ": " + c.where, 0), 0u) << s.message;
    EXPECT_EQ(s.message.find('\n'), std::string::npos);
  }
  WheelLog log;
  const std::string wrong_type = write_states(tmp, "wrong_type", {good0, good1}, -1, msg::Twist::kTypeName);
  EXPECT_NE(read_joint_state_log(wrong_type, {}, &log)
                .message.find("has type 'geometry_msgs/msg/Twist', not sensor_msgs/msg/JointState"),
            std::string::npos);
  JointStateReadOptions other;
  other.topic = "/wheels";
  EXPECT_NE(
      read_joint_state_log(tmp.file("case0"), other, &log).message.find("no topic '/wheels' (topics: '/joint_states')"),
      std::string::npos);
  other = {};
  other.min_rows = 3;
  const std::string two = write_states(tmp, "two", {good0, good1});
  EXPECT_NE(read_joint_state_log(two, other, &log).message.find("2 messages, fewer than the 3"), std::string::npos);
  other = {};
  other.left_joint = "l";
  EXPECT_NE(read_joint_state_log(two, other, &log).message.find("give both or neither"), std::string::npos);
  // A payload that does not decode: the decoder's message, after the bag, topic and index.
  BagWriter w;
  ASSERT_TRUE(w.open(tmp.file("garbage")).ok());
  ASSERT_TRUE(w.add_topic({"/joint_states", msg::JointState::kTypeName, "cdr", "", ""}).ok());
  ASSERT_TRUE(w.write("/joint_states", 1, std::vector<std::uint8_t>{0, 1, 0, 0, 1, 2}).ok());
  ASSERT_TRUE(w.close().ok());
  EXPECT_EQ(read_joint_state_log(tmp.file("garbage"), {}, &log)
                .message.rfind(
                    tmp.file("garbage") + ": /joint_states[0]: sensor_msgs/msg/JointState: field header.stamp.sec", 0),
            0u);
}

TEST(JointStateLog, WritesASecondTwistTopicInTimeOrder) {
  testing::TempDir tmp("rosbag2_js_twist");
  const WheelLog log = nanosecond_log();
  TwistSeries cmd;
  for (int k = 0; k < 50; ++k) {
    cmd.t_s.push_back(0.1 * k + 0.005);
    msg::Twist t;
    t.linear.x = 0.01 * k;
    t.angular.z = -0.02 * k;
    cmd.twist.push_back(t);
  }
  ASSERT_TRUE(write_joint_state_bag(tmp.file("bag"), log, {}, &cmd).ok());
  std::vector<testing::ReadMessage> read;
  ASSERT_TRUE(testing::read_bag(tmp.file("bag"), &read, {"/cmd_vel"}).ok());
  ASSERT_EQ(read.size(), 50u);
  for (int k = 0; k < 50; ++k) {
    msg::Twist t;
    ASSERT_TRUE(decode_cdr(read[k].data, &t).ok());
    EXPECT_EQ(testing::field_differences(t, cmd.twist[k]), "");
    EXPECT_EQ(read[k].receive_time_ns, 100000000LL * k + 5000000);
  }
  ASSERT_TRUE(testing::read_bag(tmp.file("bag"), &read).ok());
  EXPECT_EQ(read.size(), log.size() + 50);
  for (std::size_t i = 1; i < read.size(); ++i) EXPECT_LE(read[i - 1].receive_time_ns, read[i].receive_time_ns);
  WheelLog back;
  ASSERT_TRUE(read_joint_state_log(tmp.file("bag"), {}, &back).ok());
  expect_same_log(back, log);
  cmd.topic = "/joint_states";
  EXPECT_FALSE(write_joint_state_bag(tmp.file("bag2"), log, {}, &cmd).ok());
  EXPECT_FALSE(std::filesystem::exists(tmp.file("bag2")));
}

}  // namespace
}  // namespace huygens::rosbag2
