#include "huygens/nodes/conversions.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

namespace huygens::nodes {
namespace {

constexpr double kNanosecondsPerSecond = 1e9;

msg::Header header(double t_s, const std::string& frame_id) {
  msg::Header h;
  h.stamp = to_time_msg(t_s);
  h.frame_id = frame_id;
  return h;
}

/// The index of `name` in `names`, or -1.
long find_joint(const std::vector<std::string>& names, const std::string& name) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<long>(i);
  }
  return -1;
}

}  // namespace

msg::Time to_time_msg(double t_s) {
  constexpr double kFirst = std::numeric_limits<std::int32_t>::min(), kLast = std::numeric_limits<std::int32_t>::max();
  if (!(t_s >= kFirst)) return {std::numeric_limits<std::int32_t>::min(), 0};  // and NaN
  if (t_s >= kLast + 1.0) return {std::numeric_limits<std::int32_t>::max(), 999999999u};
  double sec = std::floor(t_s);
  double nanosec = std::round((t_s - sec) * kNanosecondsPerSecond);
  if (nanosec >= kNanosecondsPerSecond) {
    if (sec >= kLast) return {std::numeric_limits<std::int32_t>::max(), 999999999u};
    sec += 1.0;
    nanosec -= kNanosecondsPerSecond;
  }
  msg::Time t;
  t.sec = static_cast<std::int32_t>(sec);
  t.nanosec = static_cast<std::uint32_t>(nanosec);
  return t;
}

double to_seconds(const msg::Time& t) { return static_cast<double>(t.sec) + static_cast<double>(t.nanosec) * 1e-9; }

msg::Twist to_twist_msg(const Twist& twist) {
  msg::Twist m;
  m.linear.x = twist.v_mps;
  m.angular.z = twist.omega_radps;
  return m;
}

Twist to_twist(const msg::Twist& twist) { return {twist.linear.x, twist.angular.z}; }

msg::Quaternion yaw_to_quaternion(double yaw_rad) {
  msg::Quaternion q;
  q.z = std::sin(0.5 * yaw_rad);
  q.w = std::cos(0.5 * yaw_rad);
  return q;
}

double quaternion_to_yaw(const msg::Quaternion& q) {
  // ZYX Euler yaw: atan2(2 (w z + x y), 1 - 2 (y^2 + z^2)); for an unnormalised q, 1 becomes |q|^2.
  const double n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  if (n2 == 0.0) return 0.0;
  const double yaw = std::atan2(2.0 * (q.w * q.z + q.x * q.y), n2 - 2.0 * (q.y * q.y + q.z * q.z));
  return yaw == -M_PI ? M_PI : yaw;  // (-pi, pi]
}

msg::Pose to_pose_msg(const Pose2& pose) {
  msg::Pose m;
  m.position.x = pose.x_m;
  m.position.y = pose.y_m;
  m.orientation = yaw_to_quaternion(pose.theta_rad);
  return m;
}

Pose2 to_pose2(const msg::Pose& pose, double theta_near_rad) {
  const double yaw = quaternion_to_yaw(pose.orientation);
  return {pose.position.x, pose.position.y, theta_near_rad + wrap_angle(yaw - theta_near_rad)};
}

msg::Odometry to_odometry_msg(const PlanarOdometry& odometry, const OdometryFrames& frames) {
  msg::Odometry m;
  m.header = header(odometry.t_s, frames.frame_id);
  m.child_frame_id = frames.child_frame_id;
  m.pose.pose = to_pose_msg(odometry.pose);
  m.twist.twist = to_twist_msg(odometry.twist);
  return m;
}

PlanarOdometry to_planar_odometry(const msg::Odometry& odometry, double theta_near_rad) {
  return {to_seconds(odometry.header.stamp), to_pose2(odometry.pose.pose, theta_near_rad),
          to_twist(odometry.twist.twist)};
}

msg::JointState to_joint_state_msg(const WheelJoints& joints, const WheelJointNames& names) {
  msg::JointState m;
  m.header = header(joints.t_s, "");
  m.name = {names.left, names.right};
  m.position = {joints.left_rad, joints.right_rad};
  m.velocity = {joints.speeds.left_radps, joints.speeds.right_radps};
  return m;
}

Status to_wheel_joints(const msg::JointState& state, const WheelJointNames& names, WheelJoints* joints) {
  const long left = find_joint(state.name, names.left);
  const long right = find_joint(state.name, names.right);
  for (const auto& [index, name] : {std::make_pair(left, names.left), std::make_pair(right, names.right)}) {
    if (index < 0) return Status::BadInput("joint state: no joint named '" + name + "'");
    if (static_cast<std::size_t>(index) >= state.position.size()) {
      return Status::BadInput("joint state: joint '" + name + "' has no position");
    }
    if (static_cast<std::size_t>(index) >= state.velocity.size()) {
      return Status::BadInput("joint state: joint '" + name + "' has no velocity");
    }
  }
  const auto l = static_cast<std::size_t>(left), r = static_cast<std::size_t>(right);
  joints->t_s = to_seconds(state.header.stamp);
  joints->left_rad = state.position[l];
  joints->right_rad = state.position[r];
  joints->speeds = {state.velocity[l], state.velocity[r]};
  return Status::Ok();
}

msg::Path to_path_msg(double t_s, const std::string& frame_id, const std::vector<Pose2>& poses) {
  msg::Path m;
  m.header = header(t_s, frame_id);
  m.poses.reserve(poses.size());
  for (const Pose2& p : poses) m.poses.push_back({m.header, to_pose_msg(p)});
  return m;
}

}  // namespace huygens::nodes
