#pragma once
// The storage plugins behind BagReader (bag_reader.hpp): one reader per storage file.
#include <deque>
#include <memory>
#include <set>
#include <string>

#include "huygens/rosbag2/bag_reader.hpp"

namespace huygens::rosbag2 {

struct StorageReadOptions {
  std::set<std::string> topics;  ///< empty: every topic
  std::size_t max_message_bytes = 0;
  std::size_t max_chunk_bytes = 0;

  bool selected(const std::string& topic) const { return topics.empty() || topics.count(topic) > 0; }
};

/// The topics of every file a BagReader opened, at stable addresses (BagMessage::topic points here).
class TopicTable {
 public:
  const TopicMetadata* intern(TopicMetadata topic) {
    for (const TopicMetadata& t : topics_)
      if (t.name == topic.name && t.type == topic.type && t.serialization_format == topic.serialization_format &&
          t.offered_qos_profiles == topic.offered_qos_profiles &&
          t.type_description_hash == topic.type_description_hash)
        return &t;
    topics_.push_back(std::move(topic));
    return &topics_.back();
  }

 private:
  std::deque<TopicMetadata> topics_;
};

class StorageReader {
 public:
  virtual ~StorageReader() = default;
  /// The next message of a selected topic (BagReader::next's contract, for one file).
  virtual Status next(BagMessage* message, bool* has_message) = 0;
};

/// Opens one storage file; its topics go into *topics, which must outlive the reader's messages.
Status open_sqlite_reader(const std::string& path, const StorageReadOptions& options, TopicTable* topics,
                          std::unique_ptr<StorageReader>* out);
Status open_mcap_reader(const std::string& path, const StorageReadOptions& options, TopicTable* topics,
                        std::unique_ptr<StorageReader>* out);

/// One sqlite3 storage file being written with ROS 2's DDL (schema version 4): every insert inside one transaction,
/// committed by finish().
class SqliteWriter {
 public:
  virtual ~SqliteWriter() = default;
  /// Inserts the topic; *topic_id is its row id.
  virtual Status add_topic(const TopicMetadata& topic, std::int64_t* topic_id) = 0;
  virtual Status write(std::int64_t topic_id, std::int64_t receive_time_ns, const std::uint8_t* data,
                       std::size_t size) = 0;
  /// Inserts the metadata row (the metadata.yaml map, metadata_table_yaml), commits and closes the file.
  virtual Status finish(const std::string& metadata_yaml) = 0;
};

/// Creates the file `path` (which must not exist) with ROS 2's tables; `ros_distro` goes into the schema table.
Status create_sqlite_writer(const std::string& path, const std::string& ros_distro, std::unique_ptr<SqliteWriter>* out);

}  // namespace huygens::rosbag2
