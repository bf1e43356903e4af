// Wrong or malformed data on a topic never crashes a reader and never reaches it as a message. Another process
// (peer/wrong_writer_main.cpp) writes, without type information as ROS 2 Humble's writers do: a "Twist_" of another
// layout (8 bytes where a Twist has 48) and a "NotTwist_" on rt/robot1/cmd_vel, and a "JointState_" whose string
// length points 4 GB past the sample on rt/robot1/joint_states. A correct writer on the same topics still gets through.
#include <gtest/gtest.h>

#include <set>
#include <thread>

#include "huygens/nodes/publisher.hpp"
#include "huygens/nodes/subscription.hpp"
#include "nodes/child_process.hpp"
#include "nodes/dds_test_support.hpp"
#include "nodes/sample_messages.hpp"

namespace {

using namespace huygens;
using namespace huygens::nodes;
using huygens::testing::ChildProcess;
using huygens::testing::kDdsTimeout_s;

/// Time for the wrong writer's samples to reach the reader once discovered (it writes every 20 ms) [s].
constexpr double kExposure_s = 0.5;

class Malformed : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(unsetenv("CYCLONEDDS_URI"), 0);
    ASSERT_TRUE(participant_.Open(huygens::testing::test_participant_options()).ok());
  }
  Participant participant_;
};

TEST_F(Malformed, WrongTypesFromAnotherProcessNeverReachTheReader) {
  Subscription<msg::Twist> cmd;
  Subscription<msg::JointState> joints;
  ASSERT_TRUE(cmd.Open(participant_, "/robot1/cmd_vel").ok());
  ASSERT_TRUE(joints.Open(participant_, "/robot1/joint_states").ok());
  ChildProcess writer;
  ASSERT_TRUE(writer.Start({HUYGENS_NODES_WRONG_WRITER, std::to_string(huygens::testing::test_domain_id()), "60"}));

  // Wait until this participant knows the three wrong writers: from then on their samples come to this process.
  const std::set<std::pair<std::string, std::string>> wrong = {
      {"rt/robot1/cmd_vel", "geometry_msgs::msg::dds_::Twist_"},
      {"rt/robot1/cmd_vel", "huygens_test::msg::dds_::NotTwist_"},
      {"rt/robot1/joint_states", "sensor_msgs::msg::dds_::JointState_"}};
  std::set<std::pair<std::string, std::string>> seen;
  const Deadline discovery = Deadline::after(kDdsTimeout_s);
  while (seen != wrong && !discovery.expired()) {
    for (const DiscoveredPublication& p : participant_.discovered_publications()) {
      if (!p.local) seen.insert({p.dds_topic, p.dds_type});
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(seen, wrong);
  std::this_thread::sleep_for(std::chrono::duration<double>(kExposure_s));
  // What Cyclone did with them (docs/ros2.md): the same type name without type information matches by name, and
  // its samples, which do not deserialise as a Twist or a JointState, are dropped; the other type name never matches.
  std::printf("matched writers: cmd_vel %d, joint_states %d\n", cmd.matched_publications(),
              joints.matched_publications());
  EXPECT_EQ(cmd.matched_publications(), 1);
  EXPECT_EQ(joints.matched_publications(), 1);
  msg::Twist twist;
  msg::JointState state;
  EXPECT_FALSE(cmd.Take(&twist)) << "a wrong sample arrived as the Twist " << twist.linear.x;
  EXPECT_FALSE(joints.Take(&state)) << "a wrong sample arrived as a JointState";
  EXPECT_EQ(::kill(writer.pid(), 0), 0) << "the wrong writer died";

  // The readers are intact: correct samples on the same topics arrive.
  Publisher<msg::Twist> good_cmd;
  Publisher<msg::JointState> good_joints;
  ASSERT_TRUE(good_cmd.Open(participant_, "/robot1/cmd_vel").ok());
  ASSERT_TRUE(good_joints.Open(participant_, "/robot1/joint_states").ok());
  ASSERT_TRUE(good_cmd.WaitForSubscriptions(1, Deadline::after(kDdsTimeout_s)));
  ASSERT_TRUE(good_joints.WaitForSubscriptions(1, Deadline::after(kDdsTimeout_s)));
  ASSERT_TRUE(good_cmd.Publish(huygens::testing::sample<msg::Twist>(4)).ok());
  ASSERT_TRUE(good_joints.Publish(huygens::testing::sample<msg::JointState>(4)).ok());
  ASSERT_TRUE(cmd.Wait(Deadline::after(kDdsTimeout_s)));
  ASSERT_TRUE(cmd.Take(&twist));
  EXPECT_TRUE(twist == huygens::testing::sample<msg::Twist>(4));
  EXPECT_FALSE(cmd.Take(&twist));  // and nothing else
  ASSERT_TRUE(joints.Wait(Deadline::after(kDdsTimeout_s)));
  ASSERT_TRUE(joints.Take(&state));
  EXPECT_TRUE(state == huygens::testing::sample<msg::JointState>(4));

  const pid_t pid = writer.pid();
  const int status = writer.Stop();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  EXPECT_TRUE(ChildProcess::gone(pid));
}

// In one process: a publisher of Odometry on the Twist topic, in the reader's participant or another one, is created
// and does not match the Twist reader.
TEST_F(Malformed, AnotherTypeOnTheTopicInOneProcessDoesNotMatch) {
  Subscription<msg::Twist> cmd;
  ASSERT_TRUE(cmd.Open(participant_, "/robot1/cmd_vel").ok());
  Participant other;
  ASSERT_TRUE(other.Open(huygens::testing::test_participant_options()).ok());
  for (const Participant* p : {&participant_, &other}) {
    SCOPED_TRACE(p == &participant_ ? "same participant" : "another participant");
    Publisher<msg::Odometry> wrong;
    const Status s = wrong.Open(*p, "/robot1/cmd_vel");
    ASSERT_TRUE(s.ok()) << s.message;
    ASSERT_TRUE(wrong.Publish(huygens::testing::sample<msg::Odometry>(1)).ok());
    EXPECT_FALSE(cmd.WaitForPublications(1, Deadline::after(kExposure_s)));
    EXPECT_EQ(wrong.matched_subscriptions(), 0);
    msg::Twist twist;
    EXPECT_FALSE(cmd.Wait(Deadline::after(kExposure_s)));
    EXPECT_FALSE(cmd.Take(&twist));
  }
}

}  // namespace
