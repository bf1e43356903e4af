#pragma once
// Reading a rosbag2 folder (docs/rosbag2.md): metadata.yaml, then its storage files in relative_file_paths order,
// one message at a time (memory: one row, or for mcap one chunk, at a time; never the whole bag).
//   sqlite3 (libsqlite3): ROS 2's tables `topics` and `messages` (schema versions 1..4: `schema`, `metadata` and
//     `message_definitions` are not needed), rows in (timestamp, id) order as ROS 2 reads them, the topic filter
//     in the query.
//   mcap (our reader, rosbag2/src/mcap_reader.cpp: the format of mcap.dev/spec, records bounds-checked, chunks
//     uncompressed, "zstd" or "lz4", their CRC checked when set): messages in file order, each chunk's messages
//     sorted by log time (ROS 2's writer writes chunks in time order); the file must end with its footer and magic.
// The receive time is sqlite3's messages.timestamp, mcap's Message.log_time [ns since the epoch].
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "huygens/model/status.hpp"
#include "huygens/rosbag2/metadata.hpp"

namespace huygens::rosbag2 {

struct BagMessage {
  const TopicMetadata* topic = nullptr;  ///< the storage's record of the topic; valid while the reader lives
  std::int64_t receive_time_ns = 0;
  std::vector<std::uint8_t> data;  ///< the serialized message (CDR: 4-byte encapsulation header first)
  std::string file;                ///< the storage file it came from (for messages)
};

struct BagReaderOptions {
  std::vector<std::string> topics;                       ///< read only these; empty: every topic
  std::size_t max_message_bytes = std::size_t{1} << 28;  ///< a larger message is an error (256 MiB)
  std::size_t max_chunk_bytes = std::size_t{1} << 30;    ///< mcap: a larger (uncompressed) chunk is an error

  bool IsValid(std::string* error) const;
};

class BagReader {
 public:
  BagReader();
  ~BagReader();
  BagReader(BagReader&&) noexcept;
  BagReader& operator=(BagReader&&) noexcept;

  /// Opens the bag folder `bag_dir`; kBadInput (naming the file) when metadata.yaml or a storage file is missing
  /// or malformed, or the storage identifier is neither sqlite3 nor mcap, or compressed (compression_format set).
  Status open(const std::string& bag_dir, const BagReaderOptions& options = {});

  const BagMetadata& metadata() const;
  const std::string& bag_dir() const;

  /// The next message of the selected topics into *message; *has_message false at the end of the bag (then
  /// *message is left as it was). kBadInput on a malformed storage file (the reader is then at its end).
  Status next(BagMessage* message, bool* has_message);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace huygens::rosbag2
