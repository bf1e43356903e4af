// BagWriter: sqlite3 storage file and metadata.yaml in a partial folder, renamed into place (bag_writer.hpp).
#include "huygens/rosbag2/bag_writer.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <system_error>

#include "storage.hpp"

namespace huygens::rosbag2 {

namespace fs = std::filesystem;

struct BagWriter::Impl {
  fs::path final_dir, partial_dir;
  std::unique_ptr<SqliteWriter> storage;
  BagMetadata metadata;
  std::map<std::string, std::pair<std::int64_t, std::size_t>> topics;  // name -> (topics.id, index in metadata)
  std::int64_t first_ns = std::numeric_limits<std::int64_t>::max(), last_ns = std::numeric_limits<std::int64_t>::min();
  bool closed = false;

  Status fail(const std::string& what) const { return Status::BadInput(final_dir.string() + ": " + what); }

  /// Counts and times into metadata (ROS 2's convention for an empty bag: start int64 max, duration 0).
  void update_times() {
    const bool empty = metadata.message_count == 0;
    metadata.starting_time_ns = first_ns;
    metadata.duration_ns = empty ? 0 : last_ns - first_ns;
    FileInformation& f = metadata.files.front();
    f.starting_time_ns = metadata.starting_time_ns;
    f.duration_ns = metadata.duration_ns;
    f.message_count = metadata.message_count;
  }
};

BagWriter::BagWriter() : impl_(std::make_unique<Impl>()) {}

BagWriter::~BagWriter() {
  if (!impl_->closed && !impl_->partial_dir.empty()) {
    impl_->storage.reset();
    std::error_code ignored;
    fs::remove_all(impl_->partial_dir, ignored);
  }
}

Status BagWriter::open(const std::string& bag_dir, const BagWriterOptions& options) {
  if (impl_->storage || impl_->closed) return Status::BadInput(bag_dir + ": BagWriter::open called twice");
  Impl& w = *impl_;
  w.final_dir = fs::path(bag_dir);
  const std::string name = w.final_dir.filename().string();
  if (name.empty() || name == "." || name == "..")
    return w.fail("a bag folder needs a name (the storage file is NAME_0.db3)");
  std::error_code ec;
  if (fs::exists(w.final_dir, ec)) return w.fail("already exists (rosbag2 does not write into an existing folder)");
  w.partial_dir = fs::path(bag_dir + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(w.partial_dir, ec);
  if (!fs::create_directories(w.partial_dir, ec)) {
    w.partial_dir.clear();
    return w.fail("cannot create the folder (" + ec.message() + ")");
  }
  const std::string file = name + "_0.db3";
  w.metadata = BagMetadata{};
  w.metadata.storage_identifier = "sqlite3";
  w.metadata.relative_file_paths = {file};
  w.metadata.files = {FileInformation{file, 0, 0, 0}};
  w.update_times();
  return create_sqlite_writer((w.partial_dir / file).string(), options.ros_distro, &w.storage);
}

Status BagWriter::add_topic(const TopicMetadata& topic) {
  Impl& w = *impl_;
  if (!w.storage) return w.fail("add_topic on a bag that is not open");
  if (topic.name.empty() || topic.type.empty())
    return w.fail("topic '" + topic.name + "' of type '" + topic.type + "': name and type are required");
  if (w.topics.count(topic.name)) return w.fail("topic '" + topic.name + "' declared twice");
  TopicMetadata t = topic;
  if (t.offered_qos_profiles.empty()) t.offered_qos_profiles = kDefaultOfferedQos;
  std::int64_t id = 0;
  const Status s = w.storage->add_topic(t, &id);
  if (!s.ok()) return s;
  w.topics[t.name] = {id, w.metadata.topics_with_message_count.size()};
  w.metadata.topics_with_message_count.push_back({t, 0});
  return Status::Ok();
}

Status BagWriter::write(const std::string& topic, std::int64_t receive_time_ns, const std::uint8_t* data,
                        std::size_t size) {
  Impl& w = *impl_;
  if (!w.storage) return w.fail("write on a bag that is not open");
  const auto it = w.topics.find(topic);
  if (it == w.topics.end()) return w.fail("write to topic '" + topic + "', which add_topic did not declare");
  const Status s = w.storage->write(it->second.first, receive_time_ns, data, size);
  if (!s.ok()) return s;
  ++w.metadata.topics_with_message_count[it->second.second].message_count;
  ++w.metadata.message_count;
  w.first_ns = std::min(w.first_ns, receive_time_ns);
  w.last_ns = std::max(w.last_ns, receive_time_ns);
  return Status::Ok();
}

Status BagWriter::close() {
  Impl& w = *impl_;
  if (!w.storage) return w.fail("close on a bag that is not open");
  w.update_times();
  Status s = w.storage->finish(metadata_table_yaml(w.metadata));
  w.storage.reset();
  if (!s.ok()) return s;
  {
    std::ofstream out(metadata_path(w.partial_dir.string()), std::ios::binary);
    out << metadata_yaml(w.metadata);
    if (!out.flush()) return w.fail("cannot write metadata.yaml");
  }
  std::error_code ec;
  if (fs::exists(w.final_dir, ec)) return w.fail("appeared while the bag was written; the bag is not moved there");
  fs::rename(w.partial_dir, w.final_dir, ec);
  if (ec) return w.fail("cannot move " + w.partial_dir.string() + " into place (" + ec.message() + ")");
  w.closed = true;
  return Status::Ok();
}

const BagMetadata& BagWriter::metadata() const { return impl_->metadata; }

}  // namespace huygens::rosbag2
