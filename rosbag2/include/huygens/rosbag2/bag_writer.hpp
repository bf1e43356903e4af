#pragma once
// Writing a rosbag2 folder with sqlite3 storage, in ROS 2's layout (docs/rosbag2.md, "Writing"):
//   BAG_DIR/metadata.yaml      version 7 (metadata.hpp), the keys ROS 2 writes
//   BAG_DIR/NAME_0.db3         NAME = BAG_DIR's last component; ROS 2's DDL of schema version 4 (tables schema,
//                              metadata, topics, message_definitions (left empty), messages, index timestamp_idx)
// Everything is written into BAG_DIR.partial-PID and renamed to BAG_DIR by close(), so a failed or abandoned write
// leaves no half-written bag behind (the destructor removes the partial folder). BAG_DIR must not exist. mcap is not
// written.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "huygens/model/status.hpp"
#include "huygens/rosbag2/cdr.hpp"
#include "huygens/rosbag2/metadata.hpp"

namespace huygens::rosbag2 {

/// offered_qos_profiles of a topic written by huygens: one publisher with ROS 2's default QoS as rosbag2 records it
/// (history unknown (3), depth 0, reliable (1), volatile (2), automatic liveliness (1), durations 0 = default).
inline constexpr const char* kDefaultOfferedQos =
    "- history: 3\n  depth: 0\n  reliability: 1\n  durability: 2\n  deadline:\n    sec: 0\n    nsec: 0\n  lifespan:\n"
    "    sec: 0\n    nsec: 0\n  liveliness: 1\n  liveliness_lease_duration:\n    sec: 0\n    nsec: 0\n"
    "  avoid_ros_namespace_conventions: false";

struct BagWriterOptions {
  std::string ros_distro;  ///< the schema table's ros_distro ("" is what ROS 2 writes when $ROS_DISTRO is unset)
};

class BagWriter {
 public:
  BagWriter();
  ~BagWriter();  ///< without a successful close(): removes the partial folder
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  /// Starts the bag `bag_dir`; kBadInput when it exists or cannot be created.
  Status open(const std::string& bag_dir, const BagWriterOptions& options = {});
  /// Declares a topic (name and type required, names unique; an empty offered_qos_profiles becomes
  /// kDefaultOfferedQos).
  Status add_topic(const TopicMetadata& topic);
  /// Writes one serialized message of a declared topic, received at `receive_time_ns` [ns since the epoch].
  Status write(const std::string& topic, std::int64_t receive_time_ns, const std::uint8_t* data, std::size_t size);
  Status write(const std::string& topic, std::int64_t receive_time_ns, const std::vector<std::uint8_t>& data) {
    return write(topic, receive_time_ns, data.data(), data.size());
  }
  /// Encodes (cdr.hpp) and writes a message.
  template <class Message>
  Status write_message(const std::string& topic, std::int64_t receive_time_ns, const Message& message) {
    return write(topic, receive_time_ns, encode_cdr(message));
  }
  /// Writes the metadata (table and metadata.yaml), closes the file and moves the folder to `bag_dir`.
  Status close();

  /// The metadata as it stands (counts, times, files).
  const BagMetadata& metadata() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace huygens::rosbag2
