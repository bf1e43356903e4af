#pragma once
// ROS 2's names on the wire (rmw_cyclonedds, Humble): the ROS topic "/ns/name" is the DDS topic "rt/ns/name", the
// ROS type "pkg/msg/Name" is the DDS type "pkg::msg::dds_::Name_". Topic names follow rmw's rules
// (rmw/validate_full_topic_name.c): absolute, tokens of [A-Za-z0-9_] that do not start with a digit, no "//", no
// trailing '/', at most kMaxTopicNameLength characters. Private names ("~/x") and substitutions ("{node}") are not
// supported.
#include <cstddef>
#include <string>

#include "huygens/model/status.hpp"

namespace huygens::nodes {

/// The prefix rmw_cyclonedds puts before a ROS topic (ROS_TOPIC_PREFIX in its namespace_prefix.hpp).
inline constexpr const char* kRosTopicPrefix = "rt";
/// rmw's RMW_TOPIC_MAX_NAME_LENGTH: 255 less 8 reserved for prefixes.
inline constexpr std::size_t kMaxTopicNameLength = 255 - 8;

/// Ok when `name` is a valid fully qualified ROS 2 topic name; else BadInput naming the name and the rule it breaks.
Status validate_topic_name(const std::string& name);
/// Ok when `ns` is a valid namespace: "" or "/" (the root), or a valid topic name such as "/robot1".
Status validate_namespace(const std::string& ns);
/// `name` resolved in namespace `ns`: "cmd_vel" in "/robot1" is "/robot1/cmd_vel"; an absolute name stays as it is.
Status resolve_topic_name(const std::string& ns, const std::string& name, std::string* resolved);
/// "/robot1/cmd_vel" -> "rt/robot1/cmd_vel" (the name is not checked).
std::string dds_topic_name(const std::string& ros_topic);
/// "geometry_msgs/msg/Twist" -> "geometry_msgs::msg::dds_::Twist_"; "" when `ros_type` is not "pkg/msg/Name".
std::string dds_type_name(const std::string& ros_type);

}  // namespace huygens::nodes
