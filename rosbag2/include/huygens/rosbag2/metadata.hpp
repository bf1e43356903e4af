#pragma once
// metadata.yaml of a rosbag2 folder (docs/rosbag2.md, "metadata.yaml"): the map `rosbag2_bagfile_information` with
// the keys of the bag's `version`, as ROS 2's rosbag2_storage reads them:
//   all:  version, storage_identifier, duration.nanoseconds, starting_time.nanoseconds_since_epoch, message_count,
//         topics_with_message_count[] {topic_metadata {name, type, serialization_format}, message_count},
//         relative_file_paths[]
//   >= 3: compression_format, compression_mode      >= 4: topic_metadata.offered_qos_profiles (a YAML string)
//   >= 5: files[] {path, starting_time, duration, message_count}     >= 6: custom_data (a map, or ~)
//   >= 7: topic_metadata.type_description_hash     >= 8: ros_distro     9: offered_qos_profiles as a YAML list
// Versions 1..9 are read (a key the version needs and the file lacks is an error naming it); keys the version does
// not have are ignored. Written: version 7 (kWrittenBagVersion), the version of ROS 2's reference bags in
// ../shared/data/rosbag2 (so that what we write can be compared key by key with what ROS 2 wrote). ROS 2's reader
// uses `version` only to choose the keys it reads; 8 adds only ros_distro, and 9 turns offered_qos_profiles into
// a YAML list, which the readers of ROS 2 releases before it (they read a string) cannot parse.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "huygens/model/status.hpp"

namespace huygens::rosbag2 {

inline constexpr int kWrittenBagVersion = 7;
inline constexpr int kNewestReadBagVersion = 9;

struct TopicMetadata {
  std::string name;  ///< e.g. /joint_states
  std::string type;  ///< e.g. sensor_msgs/msg/JointState
  std::string serialization_format = "cdr";
  std::string offered_qos_profiles;   ///< YAML text (version 9's list is kept as its YAML text)
  std::string type_description_hash;  ///< RIHS01_... or "" (huygens writes "")
};

struct TopicInformation {
  TopicMetadata topic_metadata;
  std::uint64_t message_count = 0;
};

struct FileInformation {
  std::string path;  ///< relative to the bag folder
  std::int64_t starting_time_ns = 0;
  std::int64_t duration_ns = 0;
  std::uint64_t message_count = 0;
};

struct BagMetadata {
  int version = kWrittenBagVersion;
  std::string storage_identifier;     ///< sqlite3 | mcap
  std::int64_t duration_ns = 0;       ///< last minus first receive time
  std::int64_t starting_time_ns = 0;  ///< first receive time, ns since the epoch
  std::uint64_t message_count = 0;
  std::vector<TopicInformation> topics_with_message_count;
  std::string compression_format, compression_mode;  ///< "" (huygens neither reads nor writes compressed files)
  std::vector<std::string> relative_file_paths;
  std::vector<FileInformation> files;
  std::vector<std::pair<std::string, std::string>> custom_data;  ///< in file order
  std::string ros_distro;                                        ///< version >= 8

  /// The topic called `name`, or nullptr.
  const TopicInformation* topic(const std::string& name) const;
};

/// Parses metadata.yaml text; `source` names the file in messages ("FILE: key 'x' ...").
Status parse_metadata(const std::string& yaml_text, const std::string& source, BagMetadata* out);
/// Reads BAG_DIR/metadata.yaml.
Status read_metadata(const std::string& bag_dir, BagMetadata* out);

/// The metadata.yaml text of `metadata` as ROS 2 writes it (yaml-cpp's emitter, keys in rosbag2_storage's order,
/// the keys of version kWrittenBagVersion; metadata.version is ignored).
std::string metadata_yaml(const BagMetadata& metadata);
/// The same map without the `rosbag2_bagfile_information` wrapper: what the sqlite3 `metadata` table holds.
std::string metadata_table_yaml(const BagMetadata& metadata);

/// Where a bag's metadata file is: BAG_DIR/metadata.yaml.
std::string metadata_path(const std::string& bag_dir);

}  // namespace huygens::rosbag2
