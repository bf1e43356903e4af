#pragma once
// One distinctive sample of every message type (header-only), for the round trips in one process and between two:
// every field differs from its default, doubles take values that a lossy conversion would change (thirds, tiny and
// huge magnitudes, negative zero), strings are empty or UTF-8, sequences are empty, short or long. `k` varies the
// sample so that successive messages differ.
#include <cmath>
#include <limits>
#include <string>

#include "huygens/nodes/messages.hpp"

namespace huygens::testing {

namespace m = huygens::nodes::msg;

inline double value(int k, int i) { return (k + 1) / 3.0 + i * 1e-7 - (i % 2 ? 1e300 * 1e-290 : 0.0); }

inline void fill(m::Time* x, int k) {
  x->sec = -2 + k;
  x->nanosec = 999999999u - static_cast<unsigned>(k);
}
inline void fill(m::Header* x, int k) {
  fill(&x->stamp, k);
  x->frame_id = k % 2 ? "odom" : "carte_\xc3\xa9t\xc3\xa9";  // UTF-8
}
inline void fill(m::Vector3* x, int k) { *x = {value(k, 1), -0.0, std::numeric_limits<double>::denorm_min()}; }
inline void fill(m::Point* x, int k) { *x = {value(k, 2), 1e308, -value(k, 3)}; }
inline void fill(m::Quaternion* x, int k) { *x = {value(k, 4), value(k, 5), value(k, 6), -value(k, 7)}; }
inline void fill(m::Pose* x, int k) {
  fill(&x->position, k);
  fill(&x->orientation, k + 1);
}
inline void fill(m::PoseStamped* x, int k) {
  fill(&x->header, k);
  fill(&x->pose, k + 2);
}
inline void fill(m::PoseWithCovariance* x, int k) {
  fill(&x->pose, k);
  for (int i = 0; i < 36; ++i) x->covariance[static_cast<std::size_t>(i)] = value(k, i) * (i % 7 ? 1 : -1);
}
inline void fill(m::Twist* x, int k) {
  fill(&x->linear, k);
  x->angular = {value(k, 8), value(k, 9), -value(k, 10)};
}
inline void fill(m::TwistStamped* x, int k) {
  fill(&x->header, k + 1);
  fill(&x->twist, k);
}
inline void fill(m::TwistWithCovariance* x, int k) {
  fill(&x->twist, k);
  for (int i = 0; i < 36; ++i) x->covariance[static_cast<std::size_t>(i)] = -value(k, i + 36);
}
inline void fill(m::Odometry* x, int k) {
  fill(&x->header, k);
  x->child_frame_id = "base_link_" + std::to_string(k);
  fill(&x->pose, k + 1);
  fill(&x->twist, k + 2);
}
inline void fill(m::Path* x, int k) {
  fill(&x->header, k);
  x->poses.resize(static_cast<std::size_t>(3 + 100 * (k % 2)));  // 3 or 103 poses
  for (std::size_t i = 0; i < x->poses.size(); ++i) fill(&x->poses[i], k + static_cast<int>(i));
}
inline void fill(m::JointState* x, int k) {
  fill(&x->header, k);
  x->name = {"left_wheel_joint", "", "right_wheel_joint_" + std::to_string(k)};
  x->position = {value(k, 1), value(k, 2), value(k, 3)};
  x->velocity = {-value(k, 4), 0.5, -0.0};
  x->effort.clear();  // an empty sequence
}
inline void fill(m::Clock* x, int k) { fill(&x->clock, k + 7); }
inline void fill(m::PathParameter* x, int k) {
  fill(&x->header, k);
  x->robot_id = 3u + static_cast<unsigned>(k);
  x->s = value(k, 11);
  x->s_dot = -value(k, 12);
  x->has_s_dot = true;
}
inline void fill(m::RobotStatus* x, int k) {
  fill(&x->header, k);
  x->robot_id = 7u + static_cast<unsigned>(k);
  x->state = m::RobotStatus::STATE_FAULT;
  x->s = value(k, 13);
  x->tracking_error = value(k, 14);
  x->detail = "wheel current limit " + std::to_string(k);
}

template <class M>
M sample(int k) {
  M x;
  fill(&x, k);
  return x;
}

template <class M>
struct Tag {
  using type = M;
};

/// Calls f(Tag<M>{}) for every message type of messages.hpp.
template <class F>
void for_each_message_type(F&& f) {
  f(Tag<m::Time>{});
  f(Tag<m::Header>{});
  f(Tag<m::Vector3>{});
  f(Tag<m::Point>{});
  f(Tag<m::Quaternion>{});
  f(Tag<m::Pose>{});
  f(Tag<m::PoseStamped>{});
  f(Tag<m::PoseWithCovariance>{});
  f(Tag<m::Twist>{});
  f(Tag<m::TwistStamped>{});
  f(Tag<m::TwistWithCovariance>{});
  f(Tag<m::Odometry>{});
  f(Tag<m::Path>{});
  f(Tag<m::JointState>{});
  f(Tag<m::Clock>{});
  f(Tag<m::PathParameter>{});
  f(Tag<m::RobotStatus>{});
}

/// "geometry_msgs/msg/Twist" -> "Twist".
inline std::string short_type_name(const std::string& ros_type) { return ros_type.substr(ros_type.rfind('/') + 1); }

}  // namespace huygens::testing
