#include "huygens/nodes/messages.hpp"

namespace huygens::nodes::msg {

bool operator==(const Time& a, const Time& b) { return a.sec == b.sec && a.nanosec == b.nanosec; }
bool operator==(const Header& a, const Header& b) { return a.stamp == b.stamp && a.frame_id == b.frame_id; }
bool operator==(const Vector3& a, const Vector3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
bool operator==(const Point& a, const Point& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
bool operator==(const Quaternion& a, const Quaternion& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w;
}
bool operator==(const Pose& a, const Pose& b) { return a.position == b.position && a.orientation == b.orientation; }
bool operator==(const PoseStamped& a, const PoseStamped& b) { return a.header == b.header && a.pose == b.pose; }
bool operator==(const PoseWithCovariance& a, const PoseWithCovariance& b) {
  return a.pose == b.pose && a.covariance == b.covariance;
}
bool operator==(const Twist& a, const Twist& b) { return a.linear == b.linear && a.angular == b.angular; }
bool operator==(const TwistStamped& a, const TwistStamped& b) { return a.header == b.header && a.twist == b.twist; }
bool operator==(const TwistWithCovariance& a, const TwistWithCovariance& b) {
  return a.twist == b.twist && a.covariance == b.covariance;
}
bool operator==(const Odometry& a, const Odometry& b) {
  return a.header == b.header && a.child_frame_id == b.child_frame_id && a.pose == b.pose && a.twist == b.twist;
}
bool operator==(const Path& a, const Path& b) { return a.header == b.header && a.poses == b.poses; }
bool operator==(const JointState& a, const JointState& b) {
  return a.header == b.header && a.name == b.name && a.position == b.position && a.velocity == b.velocity &&
         a.effort == b.effort;
}
bool operator==(const Clock& a, const Clock& b) { return a.clock == b.clock; }
bool operator==(const PathParameter& a, const PathParameter& b) {
  return a.header == b.header && a.robot_id == b.robot_id && a.s == b.s && a.s_dot == b.s_dot &&
         a.has_s_dot == b.has_s_dot;
}
bool operator==(const RobotStatus& a, const RobotStatus& b) {
  return a.header == b.header && a.robot_id == b.robot_id && a.state == b.state && a.s == b.s &&
         a.tracking_error == b.tracking_error && a.detail == b.detail;
}

}  // namespace huygens::nodes::msg
