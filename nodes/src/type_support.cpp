// Between messages.hpp's C++ structs and the C structs idlc generates from nodes/idl. Writing builds a C sample that
// points into the C++ message (strings and double arrays are not copied; string and struct sequences get pointer
// arrays in a Scratch that lives for the one dds_write); reading copies the loaned C sample out.
#include "type_support.hpp"

#include <algorithm>
#include <cstdint>
#include <deque>
#include <limits>
#include <string>
#include <vector>

#include "builtin_interfaces/msg/Time.h"
#include "geometry_msgs/msg/Point.h"
#include "geometry_msgs/msg/Pose.h"
#include "geometry_msgs/msg/PoseStamped.h"
#include "geometry_msgs/msg/PoseWithCovariance.h"
#include "geometry_msgs/msg/Quaternion.h"
#include "geometry_msgs/msg/Twist.h"
#include "geometry_msgs/msg/TwistStamped.h"
#include "geometry_msgs/msg/TwistWithCovariance.h"
#include "geometry_msgs/msg/Vector3.h"
#include "huygens/nodes/type_support.hpp"
#include "huygens_msgs/msg/PathParameter.h"
#include "huygens_msgs/msg/RobotStatus.h"
#include "nav_msgs/msg/Odometry.h"
#include "nav_msgs/msg/Path.h"
#include "rosgraph_msgs/msg/Clock.h"
#include "sensor_msgs/msg/JointState.h"
#include "std_msgs/msg/Header.h"

namespace huygens::nodes::detail {
namespace {

using CTime = builtin_interfaces_msg_dds__Time_;
using CHeader = std_msgs_msg_dds__Header_;
using CVector3 = geometry_msgs_msg_dds__Vector3_;
using CPoint = geometry_msgs_msg_dds__Point_;
using CQuaternion = geometry_msgs_msg_dds__Quaternion_;
using CPose = geometry_msgs_msg_dds__Pose_;
using CPoseStamped = geometry_msgs_msg_dds__PoseStamped_;
using CPoseWithCovariance = geometry_msgs_msg_dds__PoseWithCovariance_;
using CTwist = geometry_msgs_msg_dds__Twist_;
using CTwistStamped = geometry_msgs_msg_dds__TwistStamped_;
using CTwistWithCovariance = geometry_msgs_msg_dds__TwistWithCovariance_;
using COdometry = nav_msgs_msg_dds__Odometry_;
using CPath = nav_msgs_msg_dds__Path_;
using CJointState = sensor_msgs_msg_dds__JointState_;
using CClock = rosgraph_msgs_msg_dds__Clock_;
using CPathParameter = huygens_msgs_msg_dds__PathParameter_;
using CRobotStatus = huygens_msgs_msg_dds__RobotStatus_;

/// Storage that a C sample points into while it is written.
struct Scratch {
  std::deque<std::vector<char*>> strings;
  std::deque<std::vector<CPoseStamped>> poses;
  bool too_long = false;  ///< a sequence does not fit in the 32-bit length of CDR
};

char* put_string(const std::string& s) { return const_cast<char*>(s.c_str()); }  // dds_write only reads it
std::string get_string(const char* s) { return s ? std::string(s) : std::string(); }

template <class Seq, class E>
void put_sequence(E* data, std::size_t n, Seq* seq, Scratch& scratch) {
  if (n > std::numeric_limits<std::uint32_t>::max()) {
    scratch.too_long = true;
    n = 0;
  }
  seq->_maximum = seq->_length = static_cast<std::uint32_t>(n);
  seq->_buffer = n > 0 ? data : nullptr;
  seq->_release = false;
}

template <class Seq>
void put_doubles(const std::vector<double>& v, Seq* seq, Scratch& scratch) {
  put_sequence(const_cast<double*>(v.data()), v.size(), seq, scratch);
}

std::vector<double> get_doubles(const dds_sequence_double& seq) {
  return seq._buffer ? std::vector<double>(seq._buffer, seq._buffer + seq._length) : std::vector<double>();
}

// ---- put: C++ -> C (pointing into the C++ message), get: C -> C++ (copies) ----

void put(const msg::Time& m, CTime* c, Scratch&) {
  c->sec = m.sec;
  c->nanosec = m.nanosec;
}
void get(const CTime& c, msg::Time* m) {
  m->sec = c.sec;
  m->nanosec = c.nanosec;
}

void put(const msg::Header& m, CHeader* c, Scratch& s) {
  put(m.stamp, &c->stamp, s);
  c->frame_id = put_string(m.frame_id);
}
void get(const CHeader& c, msg::Header* m) {
  get(c.stamp, &m->stamp);
  m->frame_id = get_string(c.frame_id);
}

template <class M, class C>
void put_xyz(const M& m, C* c) {
  c->x = m.x;
  c->y = m.y;
  c->z = m.z;
}
template <class C, class M>
void get_xyz(const C& c, M* m) {
  m->x = c.x;
  m->y = c.y;
  m->z = c.z;
}

void put(const msg::Vector3& m, CVector3* c, Scratch&) { put_xyz(m, c); }
void get(const CVector3& c, msg::Vector3* m) { get_xyz(c, m); }
void put(const msg::Point& m, CPoint* c, Scratch&) { put_xyz(m, c); }
void get(const CPoint& c, msg::Point* m) { get_xyz(c, m); }

void put(const msg::Quaternion& m, CQuaternion* c, Scratch&) {
  put_xyz(m, c);
  c->w = m.w;
}
void get(const CQuaternion& c, msg::Quaternion* m) {
  get_xyz(c, m);
  m->w = c.w;
}

void put(const msg::Pose& m, CPose* c, Scratch& s) {
  put(m.position, &c->position, s);
  put(m.orientation, &c->orientation, s);
}
void get(const CPose& c, msg::Pose* m) {
  get(c.position, &m->position);
  get(c.orientation, &m->orientation);
}

void put(const msg::PoseStamped& m, CPoseStamped* c, Scratch& s) {
  put(m.header, &c->header, s);
  put(m.pose, &c->pose, s);
}
void get(const CPoseStamped& c, msg::PoseStamped* m) {
  get(c.header, &m->header);
  get(c.pose, &m->pose);
}

void put(const msg::PoseWithCovariance& m, CPoseWithCovariance* c, Scratch& s) {
  put(m.pose, &c->pose, s);
  std::copy(m.covariance.begin(), m.covariance.end(), c->covariance);
}
void get(const CPoseWithCovariance& c, msg::PoseWithCovariance* m) {
  get(c.pose, &m->pose);
  std::copy(c.covariance, c.covariance + 36, m->covariance.begin());
}

void put(const msg::Twist& m, CTwist* c, Scratch& s) {
  put(m.linear, &c->linear, s);
  put(m.angular, &c->angular, s);
}
void get(const CTwist& c, msg::Twist* m) {
  get(c.linear, &m->linear);
  get(c.angular, &m->angular);
}

void put(const msg::TwistStamped& m, CTwistStamped* c, Scratch& s) {
  put(m.header, &c->header, s);
  put(m.twist, &c->twist, s);
}
void get(const CTwistStamped& c, msg::TwistStamped* m) {
  get(c.header, &m->header);
  get(c.twist, &m->twist);
}

void put(const msg::TwistWithCovariance& m, CTwistWithCovariance* c, Scratch& s) {
  put(m.twist, &c->twist, s);
  std::copy(m.covariance.begin(), m.covariance.end(), c->covariance);
}
void get(const CTwistWithCovariance& c, msg::TwistWithCovariance* m) {
  get(c.twist, &m->twist);
  std::copy(c.covariance, c.covariance + 36, m->covariance.begin());
}

void put(const msg::Odometry& m, COdometry* c, Scratch& s) {
  put(m.header, &c->header, s);
  c->child_frame_id = put_string(m.child_frame_id);
  put(m.pose, &c->pose, s);
  put(m.twist, &c->twist, s);
}
void get(const COdometry& c, msg::Odometry* m) {
  get(c.header, &m->header);
  m->child_frame_id = get_string(c.child_frame_id);
  get(c.pose, &m->pose);
  get(c.twist, &m->twist);
}

void put(const msg::Path& m, CPath* c, Scratch& s) {
  put(m.header, &c->header, s);
  std::vector<CPoseStamped>& poses = s.poses.emplace_back(m.poses.size());
  for (std::size_t i = 0; i < m.poses.size(); ++i) put(m.poses[i], &poses[i], s);
  put_sequence(poses.data(), poses.size(), &c->poses, s);
}
void get(const CPath& c, msg::Path* m) {
  get(c.header, &m->header);
  m->poses.assign(c.poses._buffer ? c.poses._length : 0, msg::PoseStamped{});
  for (std::size_t i = 0; i < m->poses.size(); ++i) get(c.poses._buffer[i], &m->poses[i]);
}

void put(const msg::JointState& m, CJointState* c, Scratch& s) {
  put(m.header, &c->header, s);
  std::vector<char*>& names = s.strings.emplace_back();
  for (const std::string& n : m.name) names.push_back(put_string(n));
  put_sequence(names.data(), names.size(), &c->name, s);
  put_doubles(m.position, &c->position, s);
  put_doubles(m.velocity, &c->velocity, s);
  put_doubles(m.effort, &c->effort, s);
}
void get(const CJointState& c, msg::JointState* m) {
  get(c.header, &m->header);
  m->name.clear();
  for (std::uint32_t i = 0; c.name._buffer && i < c.name._length; ++i) m->name.push_back(get_string(c.name._buffer[i]));
  m->position = get_doubles(c.position);
  m->velocity = get_doubles(c.velocity);
  m->effort = get_doubles(c.effort);
}

void put(const msg::Clock& m, CClock* c, Scratch& s) { put(m.clock, &c->clock, s); }
void get(const CClock& c, msg::Clock* m) { get(c.clock, &m->clock); }

void put(const msg::PathParameter& m, CPathParameter* c, Scratch& s) {
  put(m.header, &c->header, s);
  c->robot_id = m.robot_id;
  c->s = m.s;
  c->s_dot = m.s_dot;
  c->has_s_dot = m.has_s_dot;
}
void get(const CPathParameter& c, msg::PathParameter* m) {
  get(c.header, &m->header);
  m->robot_id = c.robot_id;
  m->s = c.s;
  m->s_dot = c.s_dot;
  m->has_s_dot = c.has_s_dot;
}

void put(const msg::RobotStatus& m, CRobotStatus* c, Scratch& s) {
  put(m.header, &c->header, s);
  c->robot_id = m.robot_id;
  c->state = m.state;
  c->s = m.s;
  c->tracking_error = m.tracking_error;
  c->detail = put_string(m.detail);
}
void get(const CRobotStatus& c, msg::RobotStatus* m) {
  get(c.header, &m->header);
  m->robot_id = c.robot_id;
  m->state = c.state;
  m->s = c.s;
  m->tracking_error = c.tracking_error;
  m->detail = get_string(c.detail);
}

/// The TypeSupport of message M with C struct C and topic descriptor `descriptor`.
template <class M, class C>
const TypeSupport& support(const dds_topic_descriptor_t* descriptor) {
  static const TypeSupport s{
      M::kRosType, descriptor,
      [](dds_entity_t writer, const void* message) -> dds_return_t {
        Scratch scratch;
        C sample{};
        put(*static_cast<const M*>(message), &sample, scratch);
        if (scratch.too_long) return DDS_RETCODE_BAD_PARAMETER;
        return dds_write(writer, &sample);
      },
      [](const void* sample, void* message) { get(*static_cast<const C*>(sample), static_cast<M*>(message)); }};
  return s;
}

}  // namespace

const TypeSupport& type_support(const msg::Time*) {
  return support<msg::Time, CTime>(&builtin_interfaces_msg_dds__Time__desc);
}
const TypeSupport& type_support(const msg::Header*) {
  return support<msg::Header, CHeader>(&std_msgs_msg_dds__Header__desc);
}
const TypeSupport& type_support(const msg::Vector3*) {
  return support<msg::Vector3, CVector3>(&geometry_msgs_msg_dds__Vector3__desc);
}
const TypeSupport& type_support(const msg::Point*) {
  return support<msg::Point, CPoint>(&geometry_msgs_msg_dds__Point__desc);
}
const TypeSupport& type_support(const msg::Quaternion*) {
  return support<msg::Quaternion, CQuaternion>(&geometry_msgs_msg_dds__Quaternion__desc);
}
const TypeSupport& type_support(const msg::Pose*) {
  return support<msg::Pose, CPose>(&geometry_msgs_msg_dds__Pose__desc);
}
const TypeSupport& type_support(const msg::PoseStamped*) {
  return support<msg::PoseStamped, CPoseStamped>(&geometry_msgs_msg_dds__PoseStamped__desc);
}
const TypeSupport& type_support(const msg::PoseWithCovariance*) {
  return support<msg::PoseWithCovariance, CPoseWithCovariance>(&geometry_msgs_msg_dds__PoseWithCovariance__desc);
}
const TypeSupport& type_support(const msg::Twist*) {
  return support<msg::Twist, CTwist>(&geometry_msgs_msg_dds__Twist__desc);
}
const TypeSupport& type_support(const msg::TwistStamped*) {
  return support<msg::TwistStamped, CTwistStamped>(&geometry_msgs_msg_dds__TwistStamped__desc);
}
const TypeSupport& type_support(const msg::TwistWithCovariance*) {
  return support<msg::TwistWithCovariance, CTwistWithCovariance>(&geometry_msgs_msg_dds__TwistWithCovariance__desc);
}
const TypeSupport& type_support(const msg::Odometry*) {
  return support<msg::Odometry, COdometry>(&nav_msgs_msg_dds__Odometry__desc);
}
const TypeSupport& type_support(const msg::Path*) { return support<msg::Path, CPath>(&nav_msgs_msg_dds__Path__desc); }
const TypeSupport& type_support(const msg::JointState*) {
  return support<msg::JointState, CJointState>(&sensor_msgs_msg_dds__JointState__desc);
}
const TypeSupport& type_support(const msg::Clock*) {
  return support<msg::Clock, CClock>(&rosgraph_msgs_msg_dds__Clock__desc);
}
const TypeSupport& type_support(const msg::PathParameter*) {
  return support<msg::PathParameter, CPathParameter>(&huygens_msgs_msg_dds__PathParameter__desc);
}
const TypeSupport& type_support(const msg::RobotStatus*) {
  return support<msg::RobotStatus, CRobotStatus>(&huygens_msgs_msg_dds__RobotStatus__desc);
}

}  // namespace huygens::nodes::detail
