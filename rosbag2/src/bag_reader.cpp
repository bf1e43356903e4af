// BagReader: metadata.yaml, then the storage files one after the other (bag_reader.hpp).
#include "huygens/rosbag2/bag_reader.hpp"

#include <filesystem>

#include "huygens/model/input_text.hpp"
#include "storage.hpp"

namespace huygens::rosbag2 {

bool BagReaderOptions::IsValid(std::string* error) const {
  for (const std::string& t : topics)
    if (t.empty()) return *error = "topics: an empty topic name", false;
  if (max_message_bytes == 0) return *error = "max_message_bytes must be > 0", false;
  if (max_chunk_bytes == 0) return *error = "max_chunk_bytes must be > 0", false;
  return true;
}

struct BagReader::Impl {
  std::string bag_dir;
  BagMetadata metadata;
  StorageReadOptions options;
  std::size_t next_file = 0;
  TopicTable topics;
  std::unique_ptr<StorageReader> storage;

  /// The storage file `relative`: BAG_DIR/relative, or BAG_DIR/its file name (bags of early ROS 2 releases put the
  /// folder's name in front).
  std::string file_path(const std::string& relative) const {
    const std::filesystem::path dir(bag_dir), direct = dir / relative;
    if (std::filesystem::exists(direct)) return direct.string();
    const std::filesystem::path by_name = dir / std::filesystem::path(relative).filename();
    return std::filesystem::exists(by_name) ? by_name.string() : direct.string();
  }

  Status open_next() {
    const std::string path = file_path(metadata.relative_file_paths[next_file++]);
    return metadata.storage_identifier == "mcap" ? open_mcap_reader(path, options, &topics, &storage)
                                                 : open_sqlite_reader(path, options, &topics, &storage);
  }
};

BagReader::BagReader() : impl_(std::make_unique<Impl>()) {}
BagReader::~BagReader() = default;
BagReader::BagReader(BagReader&&) noexcept = default;
BagReader& BagReader::operator=(BagReader&&) noexcept = default;

Status BagReader::open(const std::string& bag_dir, const BagReaderOptions& options) {
  impl_ = std::make_unique<Impl>();
  impl_->bag_dir = bag_dir;
  std::string error;
  if (!options.IsValid(&error)) return Status::BadInput("BagReaderOptions: " + error);
  impl_->options.topics.insert(options.topics.begin(), options.topics.end());
  impl_->options.max_message_bytes = options.max_message_bytes;
  impl_->options.max_chunk_bytes = options.max_chunk_bytes;
  Status s = read_metadata(bag_dir, &impl_->metadata);
  if (!s.ok()) return s;
  const BagMetadata& m = impl_->metadata;
  const std::string source = metadata_path(bag_dir);
  if (m.storage_identifier != "sqlite3" && m.storage_identifier != "mcap")
    return Status::BadInput(source + ": storage_identifier '" + excerpt(m.storage_identifier) +
                            "' is not one huygens reads (sqlite3, mcap)");
  if (!m.compression_format.empty())
    return Status::BadInput(source + ": compression_format '" + excerpt(m.compression_format) +
                            "': compressed bags are not read (decompress with `ros2 bag convert`)");
  if (m.relative_file_paths.empty()) return Status::BadInput(source + ": relative_file_paths is empty");
  return impl_->open_next();
}

const BagMetadata& BagReader::metadata() const { return impl_->metadata; }
const std::string& BagReader::bag_dir() const { return impl_->bag_dir; }

Status BagReader::next(BagMessage* message, bool* has_message) {
  *has_message = false;
  while (impl_->storage) {
    const Status s = impl_->storage->next(message, has_message);
    if (!s.ok()) {
      impl_->storage.reset();
      impl_->next_file = impl_->metadata.relative_file_paths.size();
      return s;
    }
    if (*has_message) return Status::Ok();
    impl_->storage.reset();
    if (impl_->next_file < impl_->metadata.relative_file_paths.size()) {
      const Status opened = impl_->open_next();
      if (!opened.ok()) return opened;
    }
  }
  return Status::Ok();
}

}  // namespace huygens::rosbag2
