// Publish and subscribe in one process: every message type arrives as it was sent, under ROS 2's topic and type names
// on the wire, and waits end on data or at their deadline.
#include <gtest/gtest.h>

#include <thread>

#include "huygens/nodes/names.hpp"
#include "huygens/nodes/publisher.hpp"
#include "huygens/nodes/subscription.hpp"
#include "huygens/nodes/wait_set.hpp"
#include "nodes/dds_test_support.hpp"
#include "nodes/sample_messages.hpp"

namespace {

using namespace huygens;
using namespace huygens::nodes;
using huygens::testing::kDdsTimeout_s;

class PubSub : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(unsetenv("CYCLONEDDS_URI"), 0);
    const Status s = writer_side_.Open(huygens::testing::test_participant_options());
    ASSERT_TRUE(s.ok()) << s.message;
    const Status r = reader_side_.Open(huygens::testing::test_participant_options());
    ASSERT_TRUE(r.ok()) << r.message;
  }
  Participant writer_side_, reader_side_;
};

// Three samples of every type through a publisher and a subscription of two participants: equal field by field.
TEST_F(PubSub, EveryMessageTypeArrivesAsSent) {
  huygens::testing::for_each_message_type([&](auto tag) {
    using M = typename decltype(tag)::type;
    SCOPED_TRACE(M::kRosType);
    const std::string topic = "/roundtrip/" + huygens::testing::short_type_name(M::kRosType);
    Publisher<M> pub;
    Subscription<M> sub;
    ASSERT_TRUE(pub.Open(writer_side_, topic).ok());
    ASSERT_TRUE(sub.Open(reader_side_, topic).ok());
    ASSERT_TRUE(pub.WaitForSubscriptions(1, Deadline::after(kDdsTimeout_s)));
    ASSERT_TRUE(sub.WaitForPublications(1, Deadline::after(kDdsTimeout_s)));
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(pub.Publish(huygens::testing::sample<M>(k)).ok());
    for (int k = 0; k < 3; ++k) {
      M got;
      SampleInfo info;
      ASSERT_TRUE(sub.Wait(Deadline::after(kDdsTimeout_s))) << "sample " << k;
      ASSERT_TRUE(sub.Take(&got, &info)) << "sample " << k;
      EXPECT_TRUE(got == huygens::testing::sample<M>(k)) << "sample " << k;
      EXPECT_GT(info.source_stamp_s, 1.6e9);  // the writer's wall clock, seconds since the epoch
    }
    M none;
    EXPECT_FALSE(sub.Take(&none));
  });
}

// What `ros2 topic list -t` reads: the writers' DDS topic and type names, here as a second participant discovers them.
TEST_F(PubSub, TopicAndTypeNamesAreRos2s) {
  Publisher<msg::Twist> cmd;
  Publisher<msg::Odometry> odom;
  Publisher<msg::PathParameter> s;
  ASSERT_TRUE(cmd.Open(writer_side_, "/robot1/cmd_vel").ok());
  ASSERT_TRUE(odom.Open(writer_side_, "/robot1/odom", Qos::SensorData()).ok());
  ASSERT_TRUE(s.Open(writer_side_, "/fleet/robot1/path_parameter").ok());
  EXPECT_EQ(cmd.topic_name(), "/robot1/cmd_vel");
  EXPECT_EQ(cmd.dds_topic_name(), "rt/robot1/cmd_vel");
  EXPECT_EQ(cmd.dds_type_name(), "geometry_msgs::msg::dds_::Twist_");
  EXPECT_EQ(odom.dds_type_name(), "nav_msgs::msg::dds_::Odometry_");
  EXPECT_EQ(s.dds_type_name(), "huygens_msgs::msg::dds_::PathParameter_");

  const std::set<std::pair<std::string, std::string>> expected = {
      {"rt/robot1/cmd_vel", "geometry_msgs::msg::dds_::Twist_"},
      {"rt/robot1/odom", "nav_msgs::msg::dds_::Odometry_"},
      {"rt/fleet/robot1/path_parameter", "huygens_msgs::msg::dds_::PathParameter_"}};
  std::set<std::pair<std::string, std::string>> seen;
  const Deadline deadline = Deadline::after(kDdsTimeout_s);
  while (seen != expected && !deadline.expired()) {
    seen.clear();
    for (const DiscoveredPublication& p : reader_side_.discovered_publications()) {
      if (!p.local) seen.insert({p.dds_topic, p.dds_type});
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(seen, expected);
}

// The DDS type name of every message is ROS 2's mapping of its ROS type, as idlc generated it from nodes/idl.
TEST_F(PubSub, EveryTypeHasRos2sDdsTypeName) {
  huygens::testing::for_each_message_type([&](auto tag) {
    using M = typename decltype(tag)::type;
    Publisher<M> pub;
    ASSERT_TRUE(pub.Open(writer_side_, "/names/" + huygens::testing::short_type_name(M::kRosType)).ok());
    EXPECT_EQ(pub.dds_type_name(), dds_type_name(M::kRosType));
    EXPECT_EQ(pub.dds_type_name().find("::msg::dds_::"), std::string(M::kRosType).find('/')) << M::kRosType;
  });
}

TEST_F(PubSub, WaitEndsAtTheDeadlineWithoutData) {
  Subscription<msg::Twist> sub;
  ASSERT_TRUE(sub.Open(reader_side_, "/quiet/cmd_vel").ok());
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(sub.Wait(Deadline::after(0.2)));
  EXPECT_GE(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(200));
  std::atomic<bool> cancel{true};
  EXPECT_FALSE(sub.Wait(Deadline::after(kDdsTimeout_s, &cancel)));  // cancelled: returns at once
}

// A WaitSet over two subscriptions wakes on data in the second, and on Wake() from another thread.
TEST_F(PubSub, WaitSetWakesOnAnySubscriptionAndOnWake) {
  Subscription<msg::Twist> a;
  Subscription<msg::Odometry> b;
  Publisher<msg::Odometry> pb;
  ASSERT_TRUE(a.Open(reader_side_, "/ws/a").ok());
  ASSERT_TRUE(b.Open(reader_side_, "/ws/b").ok());
  ASSERT_TRUE(pb.Open(writer_side_, "/ws/b").ok());
  WaitSet ws;
  ASSERT_TRUE(ws.Attach(a).ok());
  ASSERT_TRUE(ws.Attach(b).ok());
  EXPECT_EQ(ws.Wait(Deadline::after(0.05)), 0);
  ASSERT_TRUE(pb.WaitForSubscriptions(1, Deadline::after(kDdsTimeout_s)));
  ASSERT_TRUE(pb.Publish(huygens::testing::sample<msg::Odometry>(1)).ok());
  EXPECT_EQ(ws.Wait(Deadline::after(kDdsTimeout_s)), 1);
  msg::Odometry got;
  EXPECT_TRUE(b.Take(&got));
  std::thread waker([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ws.Wake();
  });
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(ws.Wait(Deadline::after(kDdsTimeout_s)), 0);
  waker.join();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::duration<double>(kDdsTimeout_s));
}

TEST_F(PubSub, BadTopicsAndClosedEndpointsAreBadInput) {
  Publisher<msg::Twist> pub;
  EXPECT_EQ(pub.Open(writer_side_, "robot1/cmd_vel").code, StatusCode::kBadInput);  // relative
  EXPECT_EQ(pub.Open(writer_side_, "/robot1/cmd vel").code, StatusCode::kBadInput);
  EXPECT_EQ(pub.Publish(msg::Twist{}).code, StatusCode::kBadInput);  // not open
  Participant closed;
  Subscription<msg::Twist> sub;
  EXPECT_EQ(sub.Open(closed, "/robot1/cmd_vel").code, StatusCode::kBadInput);
  Qos bad;
  bad.depth = 0;
  EXPECT_EQ(sub.Open(writer_side_, "/robot1/cmd_vel", bad).code, StatusCode::kBadInput);
  msg::Twist m;
  EXPECT_FALSE(sub.Take(&m));
  EXPECT_FALSE(sub.Wait(Deadline::after(0.0)));
}

}  // namespace
