// metadata.yaml reading (versions 1..9) and writing (version 7) with yaml-cpp (metadata.hpp). The writer builds the
// node as rosbag2_storage's YAML::convert<BagMetadata>::encode does (same keys, same order) and emits it with
// yaml-cpp's default emitter, as ROS 2's MetadataIo::write_metadata does, so the text is ROS 2's own.
#include "huygens/rosbag2/metadata.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "huygens/model/input_text.hpp"

namespace huygens::rosbag2 {
namespace {

constexpr const char* kRoot = "rosbag2_bagfile_information";

struct ParseError {
  std::string message;
};

class MetadataParser {
 public:
  explicit MetadataParser(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const {
    const YAML::Mark mark = at.Mark();
    std::string where = source_;
    if (mark.line >= 0) where += ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
    throw ParseError{where + ": " + message};
  }

  /// parent[key], which must be there; `path` names the parent in messages.
  YAML::Node child(const YAML::Node& parent, const char* key, const std::string& path) const {
    const std::string missing =
        "missing key '" + join(path, key) + "'" + (version_ ? " (bag version " + std::to_string(version_) + ")" : "");
    if (parent.IsNull()) fail(parent, missing);
    if (!parent.IsMap()) fail(parent, "'" + path + "' must be a map");
    YAML::Node node = parent[key];
    if (!node) fail(parent, missing);
    return node;
  }

  template <class T>
  T value(const YAML::Node& parent, const char* key, const std::string& path) const {
    const YAML::Node node = child(parent, key, path);
    try {
      if (!node.IsScalar()) throw YAML::Exception(node.Mark(), "not a scalar");
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(node, "key '" + join(path, key) + "': '" +
                     (node.IsScalar() ? excerpt(node.Scalar()) : std::string("(not a scalar)")) + "' is not a valid " +
                     type_name<T>());
    }
  }

  std::int64_t nanoseconds(const YAML::Node& parent, const char* key, const char* field, const std::string& path) {
    return value<std::int64_t>(child(parent, key, path), field, join(path, key));
  }

  YAML::Node sequence(const YAML::Node& parent, const char* key, const std::string& path) const {
    YAML::Node node = child(parent, key, path);
    if (!node.IsSequence()) fail(node, "key '" + join(path, key) + "' must be a list");
    return node;
  }

  TopicInformation topic(const YAML::Node& node, const std::string& path) const {
    TopicInformation t;
    const YAML::Node m = child(node, "topic_metadata", path);
    const std::string mp = path + ".topic_metadata";
    t.topic_metadata.name = value<std::string>(m, "name", mp);
    t.topic_metadata.type = value<std::string>(m, "type", mp);
    t.topic_metadata.serialization_format = value<std::string>(m, "serialization_format", mp);
    if (version_ >= 9) {
      t.topic_metadata.offered_qos_profiles = YAML::Dump(child(m, "offered_qos_profiles", mp));
    } else if (version_ >= 4) {
      t.topic_metadata.offered_qos_profiles = value<std::string>(m, "offered_qos_profiles", mp);
    }
    if (version_ >= 7) t.topic_metadata.type_description_hash = value<std::string>(m, "type_description_hash", mp);
    t.message_count = value<std::uint64_t>(node, "message_count", path);
    return t;
  }

  BagMetadata parse(const std::string& text) {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      throw ParseError{source_ + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                       ": " + excerpt(e.msg, kExcerptMessageChars)};
    }
    if (!root.IsMap() || !root[kRoot]) fail(root, std::string("missing key '") + kRoot + "'");
    const YAML::Node b = root[kRoot];
    const std::string p = kRoot;
    BagMetadata m;
    version_ = 0;  // until known
    m.version = value<int>(b, "version", p);
    if (m.version < 1 || m.version > kNewestReadBagVersion)
      fail(b["version"],
           "bag version " + std::to_string(m.version) + " is not one of 1.." + std::to_string(kNewestReadBagVersion));
    version_ = m.version;
    m.storage_identifier = value<std::string>(b, "storage_identifier", p);
    m.duration_ns = nanoseconds(b, "duration", "nanoseconds", p);
    m.starting_time_ns = nanoseconds(b, "starting_time", "nanoseconds_since_epoch", p);
    m.message_count = value<std::uint64_t>(b, "message_count", p);
    const YAML::Node topics = sequence(b, "topics_with_message_count", p);
    for (std::size_t i = 0; i < topics.size(); ++i)
      m.topics_with_message_count.push_back(
          topic(topics[i], p + ".topics_with_message_count[" + std::to_string(i) + "]"));
    const YAML::Node paths = sequence(b, "relative_file_paths", p);
    for (std::size_t i = 0; i < paths.size(); ++i) {
      if (!paths[i].IsScalar()) fail(paths[i], "relative_file_paths[" + std::to_string(i) + "] must be a path");
      m.relative_file_paths.push_back(paths[i].Scalar());
    }
    if (version_ >= 3) {
      m.compression_format = value<std::string>(b, "compression_format", p);
      m.compression_mode = value<std::string>(b, "compression_mode", p);
    }
    if (version_ >= 5) {
      const YAML::Node files = sequence(b, "files", p);
      for (std::size_t i = 0; i < files.size(); ++i) {
        const std::string fp = p + ".files[" + std::to_string(i) + "]";
        FileInformation f;
        f.path = value<std::string>(files[i], "path", fp);
        f.starting_time_ns = nanoseconds(files[i], "starting_time", "nanoseconds_since_epoch", fp);
        f.duration_ns = nanoseconds(files[i], "duration", "nanoseconds", fp);
        f.message_count = value<std::uint64_t>(files[i], "message_count", fp);
        m.files.push_back(f);
      }
    }
    if (version_ >= 6) {
      const YAML::Node custom = child(b, "custom_data", p);
      if (!custom.IsNull()) {
        if (!custom.IsMap()) fail(custom, "key '" + p + ".custom_data' must be a map or ~");
        for (const auto& kv : custom) {
          if (!kv.second.IsScalar()) fail(kv.second, "custom_data values must be strings");
          m.custom_data.emplace_back(kv.first.as<std::string>(), kv.second.Scalar());
        }
      }
    }
    if (version_ >= 8) m.ros_distro = value<std::string>(b, "ros_distro", p);
    return m;
  }

 private:
  static std::string join(const std::string& path, const char* key) { return path + "." + key; }
  template <class T>
  static const char* type_name() {
    if constexpr (std::is_same_v<T, std::string>) return "string";
    if constexpr (std::is_same_v<T, int>) return "integer";
    return "non-negative integer";
  }

  std::string source_;
  int version_ = 0;  ///< the bag's version, once read
};

YAML::Node nanoseconds_node(const char* field, std::int64_t ns) {
  YAML::Node n;
  n[field] = ns;
  return n;
}

YAML::Node metadata_node(const BagMetadata& m) {
  YAML::Node b;
  b["version"] = kWrittenBagVersion;
  b["storage_identifier"] = m.storage_identifier;
  b["duration"] = nanoseconds_node("nanoseconds", m.duration_ns);
  b["starting_time"] = nanoseconds_node("nanoseconds_since_epoch", m.starting_time_ns);
  b["message_count"] = m.message_count;
  YAML::Node topics(YAML::NodeType::Sequence);
  for (const TopicInformation& t : m.topics_with_message_count) {
    YAML::Node tm;
    tm["name"] = t.topic_metadata.name;
    tm["type"] = t.topic_metadata.type;
    tm["serialization_format"] = t.topic_metadata.serialization_format;
    tm["offered_qos_profiles"] = t.topic_metadata.offered_qos_profiles;
    tm["type_description_hash"] = t.topic_metadata.type_description_hash;
    YAML::Node ti;
    ti["topic_metadata"] = tm;
    ti["message_count"] = t.message_count;
    topics.push_back(ti);
  }
  b["topics_with_message_count"] = topics;
  b["compression_format"] = m.compression_format;
  b["compression_mode"] = m.compression_mode;
  YAML::Node paths(YAML::NodeType::Sequence);
  for (const std::string& p : m.relative_file_paths) paths.push_back(p);
  b["relative_file_paths"] = paths;
  YAML::Node files(YAML::NodeType::Sequence);
  for (const FileInformation& f : m.files) {
    YAML::Node fi;
    fi["path"] = f.path;
    fi["starting_time"] = nanoseconds_node("nanoseconds_since_epoch", f.starting_time_ns);
    fi["duration"] = nanoseconds_node("nanoseconds", f.duration_ns);
    fi["message_count"] = f.message_count;
    files.push_back(fi);
  }
  b["files"] = files;
  YAML::Node custom;  // null (emitted ~) when empty, as rosbag2 writes an empty map
  for (const auto& kv : m.custom_data) custom[kv.first] = kv.second;
  b["custom_data"] = custom;
  return b;
}

std::string emit(const YAML::Node& node) {
  std::ostringstream out;
  out << node;
  return out.str();
}

}  // namespace

const TopicInformation* BagMetadata::topic(const std::string& name) const {
  for (const TopicInformation& t : topics_with_message_count)
    if (t.topic_metadata.name == name) return &t;
  return nullptr;
}

Status parse_metadata(const std::string& yaml_text, const std::string& source, BagMetadata* out) {
  try {
    *out = MetadataParser(source).parse(yaml_text);
  } catch (const ParseError& e) {
    return Status::BadInput(e.message);
  } catch (const YAML::Exception& e) {
    return Status::BadInput(source + ": " + excerpt(e.what(), kExcerptMessageChars));
  }
  return Status::Ok();
}

std::string metadata_path(const std::string& bag_dir) {
  return (std::filesystem::path(bag_dir) / "metadata.yaml").string();
}

Status read_metadata(const std::string& bag_dir, BagMetadata* out) {
  const std::string path = metadata_path(bag_dir);
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::BadInput(path + ": cannot open (a rosbag2 folder holds metadata.yaml and its storage files)");
  std::stringstream text;
  text << in.rdbuf();
  return parse_metadata(text.str(), path, out);
}

std::string metadata_yaml(const BagMetadata& metadata) {
  YAML::Node root;
  root[kRoot] = metadata_node(metadata);
  return emit(root);
}

std::string metadata_table_yaml(const BagMetadata& metadata) { return emit(metadata_node(metadata)); }

}  // namespace huygens::rosbag2
