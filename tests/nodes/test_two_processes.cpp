// Two processes on loopback with the shipped configuration: a peer (tests/nodes/peer/peer_main.cpp) started and
// ended by pid. Every message type crosses the process boundary both ways; the cmd_vel -> odom echo works; a killed
// writer's liveliness runs out after its lease; and no peer process is left behind.
#include <gtest/gtest.h>

#include "huygens/nodes/publisher.hpp"
#include "huygens/nodes/subscription.hpp"
#include "nodes/child_process.hpp"
#include "nodes/dds_test_support.hpp"
#include "nodes/echo_loop.hpp"
#include "nodes/peer/peer_modes.hpp"
#include "nodes/sample_messages.hpp"

namespace {

using namespace huygens;
using namespace huygens::nodes;
using huygens::testing::ChildProcess;
using huygens::testing::kDdsTimeout_s;

/// Longest life of a peer [s]: it exits by itself even if the test never stops it.
constexpr double kPeerLifetime_s = 60.0;
/// How often a round trip sends its message again until the answer comes [s].
constexpr double kResend_s = 0.1;

/// Sends `sent` with `out` until `back` returns something for which `answers(got)` holds, or the deadline.
/// Discovery is not symmetric in time: when this side sees both matches, the peer may not yet have matched this
/// side's reader, and a volatile sample it sends before that reaches nobody. So the message is sent again.
template <class Out, class Back, class M, class In, class F>
bool round_trip(Out& out, Back& back, const M& sent, In* got, F answers) {
  const Deadline deadline = Deadline::after(kDdsTimeout_s);
  while (!deadline.expired()) {
    if (!out.Publish(sent).ok()) return false;
    const Deadline resend = deadline.within(kResend_s);
    while (back.Wait(resend)) {
      while (back.Take(got)) {
        if (answers(*got)) return true;
      }
    }
  }
  return false;
}

class TwoProcesses : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(unsetenv("CYCLONEDDS_URI"), 0);
    const Status s = participant_.Open(huygens::testing::test_participant_options());
    ASSERT_TRUE(s.ok()) << s.message;
  }
  void StartPeer(const std::string& mode) {
    ASSERT_TRUE(peer_.Start({huygens::testing::peer_executable(), mode,
                             std::to_string(huygens::testing::test_domain_id()), std::to_string(kPeerLifetime_s)}));
  }
  /// Stops the peer by pid (SIGTERM); it must exit 0 and be gone.
  void StopPeer() {
    const pid_t pid = peer_.pid();
    const int status = peer_.Stop();
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "peer wait status " << status;
    EXPECT_TRUE(ChildProcess::gone(pid)) << "peer " << pid << " left behind";
  }
  Participant participant_;
  ChildProcess peer_;
};

TEST_F(TwoProcesses, EveryMessageTypeCrossesBothWays) {
  StartPeer("mirror");
  huygens::testing::for_each_message_type([&](auto tag) {
    using M = typename decltype(tag)::type;
    SCOPED_TRACE(M::kRosType);
    const std::string name = huygens::testing::short_type_name(M::kRosType);
    Publisher<M> out;
    Subscription<M> back;
    ASSERT_TRUE(out.Open(participant_, huygens::testing::kMirrorIn + name).ok());
    ASSERT_TRUE(back.Open(participant_, huygens::testing::kMirrorOut + name).ok());
    ASSERT_TRUE(out.WaitForSubscriptions(1, Deadline::after(kDdsTimeout_s)));
    ASSERT_TRUE(back.WaitForPublications(1, Deadline::after(kDdsTimeout_s)));
    for (int k = 0; k < 2; ++k) {
      const M sent = huygens::testing::sample<M>(k);
      M got;
      EXPECT_TRUE(round_trip(out, back, sent, &got, [&](const M& m) { return m == sent; })) << "sample " << k;
    }
  });
  StopPeer();
}

// The command stream is reliable, the odometry best effort (sensor data): the two match as in ROS 2.
TEST_F(TwoProcesses, CmdVelComesBackAsOdometry) {
  StartPeer("echo");
  Publisher<msg::Twist> cmd;
  Subscription<msg::Odometry> odom;
  ASSERT_TRUE(cmd.Open(participant_, huygens::testing::kEchoCommandTopic, Qos::Default()).ok());
  ASSERT_TRUE(odom.Open(participant_, huygens::testing::kEchoOdometryTopic, Qos::SensorData()).ok());
  ASSERT_TRUE(cmd.WaitForSubscriptions(1, Deadline::after(kDdsTimeout_s)));
  ASSERT_TRUE(odom.WaitForPublications(1, Deadline::after(kDdsTimeout_s)));
  for (int k = 0; k < 20; ++k) {
    const msg::Twist twist = to_twist_msg({0.1 * k, -0.05 * k});
    msg::Odometry got;
    ASSERT_TRUE(round_trip(cmd, odom, twist, &got, [&](const msg::Odometry& o) { return o.twist.twist == twist; }))
        << "command " << k;
    EXPECT_EQ(got.header.frame_id, "odom");
    EXPECT_EQ(got.child_frame_id, "base_link");
  }
  StopPeer();
}

// A writer with a liveliness lease that dies (SIGKILL: no goodbye on the wire) stops counting as alive while it is
// still matched: the lease (0.2 s), not the participant's discovery lease (Cyclone's 10 s), tells the reader.
TEST_F(TwoProcesses, KilledWritersLivelinessRunsOut) {
  StartPeer("alive");
  Subscription<msg::PathParameter> s;
  ASSERT_TRUE(s.Open(participant_, huygens::testing::kAliveTopic, huygens::testing::alive_qos()).ok());
  ASSERT_TRUE(s.Wait(Deadline::after(kDdsTimeout_s)));
  msg::PathParameter m;
  ASSERT_TRUE(s.Take(&m));
  EXPECT_EQ(m.robot_id, 2u);
  EXPECT_EQ(s.alive_publications(), 1);
  const pid_t pid = peer_.pid();
  peer_.Stop(SIGKILL);
  EXPECT_TRUE(ChildProcess::gone(pid));
  const Deadline deadline = Deadline::after(2 * kDdsTimeout_s);
  while (s.alive_publications() > 0 && !deadline.expired()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(s.alive_publications(), 0);
  EXPECT_EQ(s.matched_publications(), 1) << "the writer was no longer matched: its lease did not end its liveliness";
}

TEST_F(TwoProcesses, PeerStopsByItselfAtItsLifetime) {
  ASSERT_TRUE(peer_.Start(
      {huygens::testing::peer_executable(), "echo", std::to_string(huygens::testing::test_domain_id()), "0.3"}));
  int status = -1;
  ASSERT_TRUE(peer_.WaitExit(kDdsTimeout_s, &status));
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  ChildProcess bad;
  ASSERT_TRUE(bad.Start(
      {huygens::testing::peer_executable(), "no-such-mode", std::to_string(huygens::testing::test_domain_id()), "1"}));
  ASSERT_TRUE(bad.WaitExit(kDdsTimeout_s, &status));
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << status;
}

}  // namespace
