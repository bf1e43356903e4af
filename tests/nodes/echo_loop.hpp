#pragma once
// The cmd_vel -> odom echo of the two-process tests and bench/bench_dds.cpp (header-only): every Twist taken from
// /robot1/cmd_vel (default QoS, as a command stream) goes back at once as the twist of an Odometry on /robot1/odom
// (sensor-data QoS, as odometry), stamped with the time it left. Runs until `until` expires; returns the messages
// echoed, or -1 when an endpoint cannot be opened.
#include <chrono>

#include "huygens/model/deadline.hpp"
#include "huygens/nodes/conversions.hpp"
#include "huygens/nodes/publisher.hpp"
#include "huygens/nodes/subscription.hpp"

namespace huygens::testing {

inline constexpr const char* kEchoCommandTopic = "/robot1/cmd_vel";
inline constexpr const char* kEchoOdometryTopic = "/robot1/odom";

inline long run_echo(const huygens::nodes::Participant& participant, const Deadline& until) {
  namespace n = huygens::nodes;
  n::Subscription<n::msg::Twist> cmd;
  n::Publisher<n::msg::Odometry> odom;
  if (!cmd.Open(participant, kEchoCommandTopic, n::Qos::Default()).ok()) return -1;
  if (!odom.Open(participant, kEchoOdometryTopic, n::Qos::SensorData()).ok()) return -1;
  long echoed = 0;
  n::msg::Twist twist;
  n::msg::Odometry out;
  out.header.frame_id = "odom";
  out.child_frame_id = "base_link";
  while (!until.expired()) {
    if (!cmd.Wait(until)) continue;
    while (cmd.Take(&twist)) {
      const double now_s = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
      out.header.stamp = n::to_time_msg(now_s);
      out.twist.twist = twist;
      if (odom.Publish(out).ok()) ++echoed;
    }
  }
  return echoed;
}

}  // namespace huygens::testing
