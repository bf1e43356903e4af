#pragma once
// The ROS 2 messages huygens reads from and writes to rosbag2 files, as plain structs (no ROS, no Fast CDR here).
// Fields in the order of the .msg files (ROS 2's definitions: ../shared/ros2/msg/, test_msgs:
// ../shared/data/rosbag2/test_msgs/), with the C++ types ROS 2 maps them to: bool -> bool, byte and char -> uint8
// (ROS 2's C++ maps char to uint8), float32/64 -> float/double, intN/uintN -> intN_t/uintN_t, string -> std::string
// (UTF-8 bytes), T[] -> std::vector<T>, T[N] -> std::array<T, N>. Defaults are the .msg defaults (0 otherwise).
// Each struct names its ROS 2 type in kTypeName (the `type` of a rosbag2 topic). CDR: rosbag2/cdr.hpp.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "huygens/model/status.hpp"

namespace huygens::rosbag2::msg {

/// builtin_interfaces/msg/Time: sec [s] and nanosec [ns] in [0, 1e9).
struct Time {
  static constexpr const char* kTypeName = "builtin_interfaces/msg/Time";
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
};

/// std_msgs/msg/Header.
struct Header {
  static constexpr const char* kTypeName = "std_msgs/msg/Header";
  Time stamp;
  std::string frame_id;
};

/// sensor_msgs/msg/JointState: per joint `name`, and position [rad or m], velocity [rad/s or m/s], effort [N m or
/// N]; each of the three arrays is empty or as long as `name`.
struct JointState {
  static constexpr const char* kTypeName = "sensor_msgs/msg/JointState";
  Header header;
  std::vector<std::string> name;
  std::vector<double> position, velocity, effort;
};

/// geometry_msgs/msg/Vector3.
struct Vector3 {
  static constexpr const char* kTypeName = "geometry_msgs/msg/Vector3";
  double x = 0.0, y = 0.0, z = 0.0;
};

/// geometry_msgs/msg/Twist: linear [m/s], angular [rad/s].
struct Twist {
  static constexpr const char* kTypeName = "geometry_msgs/msg/Twist";
  Vector3 linear, angular;
};

/// geometry_msgs/msg/Point [m].
struct Point {
  static constexpr const char* kTypeName = "geometry_msgs/msg/Point";
  double x = 0.0, y = 0.0, z = 0.0;
};

/// geometry_msgs/msg/Quaternion (default: identity, w = 1 as in Quaternion.msg).
struct Quaternion {
  static constexpr const char* kTypeName = "geometry_msgs/msg/Quaternion";
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
};

/// geometry_msgs/msg/Pose.
struct Pose {
  static constexpr const char* kTypeName = "geometry_msgs/msg/Pose";
  Point position;
  Quaternion orientation;
};

/// geometry_msgs/msg/PoseWithCovariance: row-major 6x6 covariance of (x, y, z, rot x, rot y, rot z).
struct PoseWithCovariance {
  static constexpr const char* kTypeName = "geometry_msgs/msg/PoseWithCovariance";
  Pose pose;
  std::array<double, 36> covariance{};
};

/// geometry_msgs/msg/TwistWithCovariance.
struct TwistWithCovariance {
  static constexpr const char* kTypeName = "geometry_msgs/msg/TwistWithCovariance";
  Twist twist;
  std::array<double, 36> covariance{};
};

/// nav_msgs/msg/Odometry: pose in header.frame_id, twist in child_frame_id.
struct Odometry {
  static constexpr const char* kTypeName = "nav_msgs/msg/Odometry";
  Header header;
  std::string child_frame_id;
  PoseWithCovariance pose;
  TwistWithCovariance twist;
};

/// std_msgs/msg/String.
struct String {
  static constexpr const char* kTypeName = "std_msgs/msg/String";
  std::string data;
};

/// rcl_interfaces/msg/Log (what /rosout carries; in the shared talker bags).
struct Log {
  static constexpr const char* kTypeName = "rcl_interfaces/msg/Log";
  Time stamp;
  std::uint8_t level = 0;
  std::string name, msg, file, function;
  std::uint32_t line = 0;
};

/// test_msgs (ros2/test_interface_files): the types of ROS 2's own conformance bags.
namespace test_msgs {

/// test_msgs/msg/BasicTypes.
struct BasicTypes {
  static constexpr const char* kTypeName = "test_msgs/msg/BasicTypes";
  bool bool_value = false;
  std::uint8_t byte_value = 0;
  std::uint8_t char_value = 0;
  float float32_value = 0.0f;
  double float64_value = 0.0;
  std::int8_t int8_value = 0;
  std::uint8_t uint8_value = 0;
  std::int16_t int16_value = 0;
  std::uint16_t uint16_value = 0;
  std::int32_t int32_value = 0;
  std::uint32_t uint32_value = 0;
  std::int64_t int64_value = 0;
  std::uint64_t uint64_value = 0;
};

/// test_msgs/msg/Constants: constants only, so no field; ROS 2's IDL gives an empty message the one member
/// `uint8 structure_needs_at_least_one_member` (0), and that byte is on the wire.
struct Constants {
  static constexpr const char* kTypeName = "test_msgs/msg/Constants";
  std::uint8_t structure_needs_at_least_one_member = 0;
};

/// test_msgs/msg/Defaults, with the defaults of Defaults.msg.
struct Defaults {
  static constexpr const char* kTypeName = "test_msgs/msg/Defaults";
  bool bool_value = true;
  std::uint8_t byte_value = 50;
  std::uint8_t char_value = 100;
  float float32_value = 1.125f;
  double float64_value = 1.125;
  std::int8_t int8_value = -50;
  std::uint8_t uint8_value = 200;
  std::int16_t int16_value = -1000;
  std::uint16_t uint16_value = 2000;
  std::int32_t int32_value = -30000;
  std::uint32_t uint32_value = 60000;
  std::int64_t int64_value = -40000000;
  std::uint64_t uint64_value = 50000000;
};

/// test_msgs/msg/Arrays, with the defaults of Arrays.msg for the *_default fields.
struct Arrays {
  static constexpr const char* kTypeName = "test_msgs/msg/Arrays";
  std::array<bool, 3> bool_values{};
  std::array<std::uint8_t, 3> byte_values{};
  std::array<std::uint8_t, 3> char_values{};
  std::array<float, 3> float32_values{};
  std::array<double, 3> float64_values{};
  std::array<std::int8_t, 3> int8_values{};
  std::array<std::uint8_t, 3> uint8_values{};
  std::array<std::int16_t, 3> int16_values{};
  std::array<std::uint16_t, 3> uint16_values{};
  std::array<std::int32_t, 3> int32_values{};
  std::array<std::uint32_t, 3> uint32_values{};
  std::array<std::int64_t, 3> int64_values{};
  std::array<std::uint64_t, 3> uint64_values{};
  std::array<std::string, 3> string_values{};
  std::array<BasicTypes, 3> basic_types_values{};
  std::array<Constants, 3> constants_values{};
  std::array<Defaults, 3> defaults_values{};
  std::array<bool, 3> bool_values_default{false, true, false};
  std::array<std::uint8_t, 3> byte_values_default{0, 1, 255};
  std::array<std::uint8_t, 3> char_values_default{0, 1, 127};
  std::array<float, 3> float32_values_default{1.125f, 0.0f, -1.125f};
  std::array<double, 3> float64_values_default{3.1415, 0.0, -3.1415};
  std::array<std::int8_t, 3> int8_values_default{0, 127, -128};
  std::array<std::uint8_t, 3> uint8_values_default{0, 1, 255};
  std::array<std::int16_t, 3> int16_values_default{0, 32767, -32768};
  std::array<std::uint16_t, 3> uint16_values_default{0, 1, 65535};
  std::array<std::int32_t, 3> int32_values_default{0, 2147483647, -2147483647 - 1};
  std::array<std::uint32_t, 3> uint32_values_default{0, 1, 4294967295u};
  std::array<std::int64_t, 3> int64_values_default{0, 9223372036854775807LL, -9223372036854775807LL - 1};
  std::array<std::uint64_t, 3> uint64_values_default{0, 1, 18446744073709551615ULL};
  std::array<std::string, 3> string_values_default{"", "max value", "min value"};
  std::int32_t alignment_check = 0;
};

}  // namespace test_msgs

/// ROS time in nanoseconds: sec 1e9 + nanosec.
std::int64_t to_nanoseconds(const Time& time);
/// The Time of `ns` nanoseconds (sec = floor(ns / 1e9), nanosec the rest in [0, 1e9)); kBadInput when sec leaves
/// int32 (before 1901-12-13 or after 2038-01-19 as epoch time).
Status time_from_nanoseconds(std::int64_t ns, Time* out);

}  // namespace huygens::rosbag2::msg
