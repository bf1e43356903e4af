#pragma once
// The wire type of one message struct: its ROS 2 name, the topic descriptor idlc generated, and the conversions
// between the C++ struct (messages.hpp) and the generated C struct.
#include <dds/dds.h>

namespace huygens::nodes::detail {

struct TypeSupport {
  const char* ros_type;                      ///< "geometry_msgs/msg/Twist"
  const dds_topic_descriptor_t* descriptor;  ///< its m_typename is "geometry_msgs::msg::dds_::Twist_"
  /// Writes the C++ message `message` with `writer`: DDS_RETCODE_BAD_PARAMETER when a sequence does not fit in
  /// 32 bits, else dds_write's result.
  dds_return_t (*write)(dds_entity_t writer, const void* message);
  /// Copies the C sample `sample` into the C++ message `message`.
  void (*read)(const void* sample, void* message);
};

}  // namespace huygens::nodes::detail
