#pragma once
// Between the ROS 2 messages (messages.hpp) and huygens' planar types (model/pose.hpp, model/diff_drive.hpp).
// Frames follow REP-103 (x forward, y left, z up, yaw counter-clockwise) and REP-105 (odom -> base_link).
// A planar pose is (x, y, yaw) with z = 0 and no roll or pitch; a diff drive's twist is (linear.x, angular.z).
#include <string>
#include <vector>

#include "huygens/model/diff_drive.hpp"
#include "huygens/model/pose.hpp"
#include "huygens/model/status.hpp"
#include "huygens/nodes/messages.hpp"

namespace huygens::nodes {

/// Seconds -> builtin_interfaces/Time: sec = floor(t), nanosec = the rest rounded to the nanosecond (a rest that
/// rounds to 1e9 carries into sec). sec is 32-bit: t in [-2^31, 2^31) s (as seconds since the epoch: until 2038);
/// outside, the stamp saturates at the nearest end of that range.
msg::Time to_time_msg(double t_s);
/// builtin_interfaces/Time -> seconds.
double to_seconds(const msg::Time& t);

/// (v, omega) -> linear.x = v, angular.z = omega, the other components 0.
msg::Twist to_twist_msg(const Twist& twist);
/// linear.x and angular.z; the other components, which a diff drive cannot follow, are ignored.
Twist to_twist(const msg::Twist& twist);

/// The rotation about z by `yaw_rad`: (0, 0, sin(yaw/2), cos(yaw/2)).
msg::Quaternion yaw_to_quaternion(double yaw_rad);
/// The yaw of `q` (ZYX Euler angles), in (-pi, pi]; q need not be normalised (a zero quaternion gives 0).
double quaternion_to_yaw(const msg::Quaternion& q);

msg::Pose to_pose_msg(const Pose2& pose);
/// The planar part of `pose`; the heading is the yaw on the branch nearest `theta_near_rad`, so that a stream of
/// poses converted with the previous heading stays unwrapped (Pose2's convention).
Pose2 to_pose2(const msg::Pose& pose, double theta_near_rad = 0.0);

/// What a diff-drive robot's odometry says at one time.
struct PlanarOdometry {
  double t_s = 0.0;
  Pose2 pose;   ///< in the odometry frame
  Twist twist;  ///< in the body frame
};

/// REP-105's frame names, the defaults of ROS 2's diff-drive controller.
struct OdometryFrames {
  std::string frame_id = "odom";             ///< the pose's frame
  std::string child_frame_id = "base_link";  ///< the body frame, the twist's frame
};

/// nav_msgs/Odometry of `odometry` (covariances zero: not estimated).
msg::Odometry to_odometry_msg(const PlanarOdometry& odometry, const OdometryFrames& frames = {});
/// The planar part of `odometry`; the heading as to_pose2 gives it.
PlanarOdometry to_planar_odometry(const msg::Odometry& odometry, double theta_near_rad = 0.0);

/// The two wheel joints of a diff drive at one time.
struct WheelJoints {
  double t_s = 0.0;
  double left_rad = 0.0;   ///< wheel angle, unwrapped
  double right_rad = 0.0;  ///< wheel angle, unwrapped
  WheelSpeeds speeds;      ///< [rad/s]
};

/// The joints' names in sensor_msgs/JointState (ROS 2 diff-drive controller's usual names).
struct WheelJointNames {
  std::string left = "left_wheel_joint";
  std::string right = "right_wheel_joint";
};

/// sensor_msgs/JointState with the two wheels (position, velocity; no effort).
msg::JointState to_joint_state_msg(const WheelJoints& joints, const WheelJointNames& names = {});
/// The wheels of `state`, found by name (any order, other joints ignored). BadInput naming the joint when a name is
/// missing or its position or velocity is absent.
Status to_wheel_joints(const msg::JointState& state, const WheelJointNames& names, WheelJoints* joints);

/// nav_msgs/Path of planar poses, all stamped `t_s` in `frame_id`.
msg::Path to_path_msg(double t_s, const std::string& frame_id, const std::vector<Pose2>& poses);

}  // namespace huygens::nodes
