#pragma once
// Shared by tests/rosbag2 and bench/bench_rosbag2.cpp (header-only): where ROS 2's reference bags are, reading a
// whole bag, ROS 2's test fixtures as our structs, and a small MCAP file builder (the format of mcap.dev/spec,
// written independently of rosbag2/src/mcap_reader.cpp; chunks "", "zstd" or "lz4") to make files the reader must
// take or reject.
#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "huygens/rosbag2/bag_reader.hpp"
#include "huygens/rosbag2/bag_writer.hpp"
#include "huygens/rosbag2/crc32.hpp"
#include "huygens/rosbag2/message_fields.hpp"
#include "huygens/rosbag2/messages.hpp"
#include "huygens/rosbag2/metadata.hpp"

namespace huygens::testing {

/// ../shared/data/rosbag2: bags recorded by ROS 2 (README.md there).
inline std::string shared_bags() { return std::string(HUYGENS_SOURCE_DIR) + "/../shared/data/rosbag2"; }

#define HUYGENS_REQUIRE_SHARED_BAGS()                                                             \
  do {                                                                                            \
    if (!std::filesystem::exists(::huygens::testing::shared_bags()))                              \
      GTEST_SKIP() << "ROS 2's reference bags not found at " << ::huygens::testing::shared_bags() \
                   << " (../shared/data/rosbag2 is absent)";                                      \
  } while (0)

/// Every field of a message as (path, value) text, floating-point values by their bits too (so that -0.0 and 0.0
/// differ and NaN equals itself): comparing two dumps compares two messages field by field.
class FieldDump {
 public:
  using Rows = std::vector<std::pair<std::string, std::string>>;

  template <class T>
  void operator()(const char* name, const T& value) {
    const std::size_t size = path_.size();
    path_ += (path_.empty() ? "" : ".") + std::string(name);
    add(value);
    path_.resize(size);
  }
  const Rows& rows() const { return rows_; }

 private:
  template <class T>
  void add(const T& v) {
    if constexpr (std::is_floating_point_v<T>) {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &v, sizeof(T));
      rows_.emplace_back(path_, std::to_string(v) + " (bits " + std::to_string(bits) + ")");
    } else if constexpr (std::is_arithmetic_v<T>) {
      rows_.emplace_back(path_, std::to_string(+v));
    } else if constexpr (std::is_same_v<T, std::string>) {
      rows_.emplace_back(path_, "\"" + v + "\" (" + std::to_string(v.size()) + " bytes)");
    } else {
      fields(*this, const_cast<T&>(v));  // found by argument-dependent lookup in rosbag2::msg
    }
  }
  template <class T>
  void add(const std::vector<T>& v) {
    rows_.emplace_back(path_ + ".size", std::to_string(v.size()));
    elements(v.data(), v.size());
  }
  template <class T, std::size_t N>
  void add(const std::array<T, N>& v) {
    elements(v.data(), N);
  }
  template <class T>
  void elements(const T* v, std::size_t n) {
    const std::size_t size = path_.size();
    for (std::size_t i = 0; i < n; ++i) {
      path_ += "[" + std::to_string(i) + "]";
      add(v[i]);
      path_.resize(size);
    }
  }

  std::string path_;
  Rows rows_;
};

template <class Message>
FieldDump::Rows dump(const Message& m) {
  FieldDump d;
  fields(d, const_cast<Message&>(m));
  return d.rows();
}

/// The fields where `a` and `b` differ, one "path: a vs b" line each ("" when they are equal).
template <class Message>
std::string field_differences(const Message& a, const Message& b) {
  const FieldDump::Rows x = dump(a), y = dump(b);
  std::string out;
  for (std::size_t i = 0; i < std::max(x.size(), y.size()); ++i) {
    const std::string l = i < x.size() ? x[i].first + " = " + x[i].second : "(none)";
    const std::string r = i < y.size() ? y[i].first + " = " + y[i].second : "(none)";
    if (l != r) out += l + "  vs  " + r + "\n";
  }
  return out;
}

/// The contents of the file at `path` ("" when it cannot be read).
inline std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// A message as read, with its topic's name and type copied out.
struct ReadMessage {
  std::string topic, type;
  std::int64_t receive_time_ns = 0;
  std::vector<std::uint8_t> data;
};

/// Every message of the bag (of `topics`, or all); the status of the first failure, if any.
inline Status read_bag(const std::string& dir, std::vector<ReadMessage>* out, std::vector<std::string> topics = {}) {
  out->clear();
  rosbag2::BagReaderOptions o;
  o.topics = std::move(topics);
  rosbag2::BagReader reader;
  Status s = reader.open(dir, o);
  rosbag2::BagMessage m;
  bool has = s.ok();
  while (s.ok() && has) {
    s = reader.next(&m, &has);
    if (s.ok() && has) out->push_back({m.topic->name, m.topic->type, m.receive_time_ns, m.data});
  }
  return s;
}

/// test_msgs' get_messages_basic_types() (message_fixtures.hpp): the four BasicTypes of ROS 2's fixtures.
inline std::vector<rosbag2::msg::test_msgs::BasicTypes> fixture_basic_types() {
  using L8 = std::numeric_limits<std::int8_t>;
  using L16 = std::numeric_limits<std::int16_t>;
  using L32 = std::numeric_limits<std::int32_t>;
  using L64 = std::numeric_limits<std::int64_t>;
  std::vector<rosbag2::msg::test_msgs::BasicTypes> m(4);
  // [0]: every field 0 / false (the default).
  m[1] = {true,
          255,
          255,
          1.125f,
          1.125,
          L8::max(),
          255,
          L16::max(),
          65535,
          L32::max(),
          4294967295u,
          L64::max(),
          std::numeric_limits<std::uint64_t>::max()};
  m[2] = {false, 0, 0, -2.125f, -2.125, L8::min(), 0, L16::min(), 0, L32::min(), 0, L64::min(), 0};
  m[3] = {true, 1, 1, 1.0f, 1.0, 1, 1, 1, 1, 1, 1, 1, 1};
  return m;
}

/// test_msgs' get_messages_arrays()[0] (message_fixtures.hpp); the *_default fields keep Arrays.msg's defaults.
inline rosbag2::msg::test_msgs::Arrays fixture_arrays() {
  using L8 = std::numeric_limits<std::int8_t>;
  using L16 = std::numeric_limits<std::int16_t>;
  using L32 = std::numeric_limits<std::int32_t>;
  using L64 = std::numeric_limits<std::int64_t>;
  rosbag2::msg::test_msgs::Arrays m;
  m.bool_values = {false, true, false};
  m.byte_values = {0, 0xff, 0};
  m.char_values = {0, 255, 0};
  m.float32_values = {0.0f, 1.125f, -2.125f};
  m.float64_values = {0, 1.125, -2.125};
  m.int8_values = {0, L8::max(), L8::min()};
  m.uint8_values = {0, 255, 0};
  m.int16_values = {0, L16::max(), L16::min()};
  m.uint16_values = {0, 65535, 0};
  m.int32_values = {0, L32::max(), L32::min()};
  m.uint32_values = {0, 4294967295u, 0};
  m.int64_values = {0, L64::max(), L64::min()};
  m.uint64_values = {0, std::numeric_limits<std::uint64_t>::max(), 0};
  m.string_values = {"", "max value", "min value"};
  const auto basic = fixture_basic_types();
  m.basic_types_values = {basic[0], basic[1], basic[2]};
  return m;
}

/// Builds an MCAP file record by record (little endian; string = uint32 length + bytes).
class McapBuilder {
 public:
  enum class Compression { kNone, kZstd, kLz4 };

  McapBuilder& magic() { return raw({0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'}); }
  McapBuilder& header(const std::string& profile = "ros2") {
    Bytes c;
    str(c, profile);
    str(c, "huygens tests");
    return record(0x01, c);
  }
  McapBuilder& schema(std::uint16_t id, const std::string& name) {
    Bytes c;
    put(c, id);
    str(c, name);
    str(c, "ros2msg");
    str(c, "");  // definition text (bytes): not needed by readers of CDR
    return record(0x03, c);
  }
  McapBuilder& channel(std::uint16_t id, std::uint16_t schema_id, const std::string& topic,
                       const std::string& qos = rosbag2::kDefaultOfferedQos) {
    Bytes c, meta;
    put(c, id);
    put(c, schema_id);
    str(c, topic);
    str(c, "cdr");
    str(meta, "offered_qos_profiles");
    str(meta, qos);
    put(c, static_cast<std::uint32_t>(meta.size()));
    c.insert(c.end(), meta.begin(), meta.end());
    return record(0x04, c);
  }
  McapBuilder& message(std::uint16_t channel_id, std::uint64_t log_time_ns, const std::vector<std::uint8_t>& data) {
    Bytes c;
    put(c, channel_id);
    put(c, std::uint32_t{0});  // sequence
    put(c, log_time_ns);
    put(c, log_time_ns);  // publish time
    c.insert(c.end(), data.begin(), data.end());
    return record(0x05, c);
  }
  /// A Chunk of the records `inner` built (without magic), compressed; crc false writes 0 ("not computed").
  McapBuilder& chunk(const McapBuilder& inner, Compression compression, bool crc = true) {
    const Bytes& u = inner.bytes_;
    Bytes packed;
    std::string name;
    if (compression == Compression::kNone) {
      packed = u;
    } else if (compression == Compression::kZstd) {
      name = "zstd";
      packed.resize(ZSTD_compressBound(u.size()));
      packed.resize(ZSTD_compress(packed.data(), packed.size(), u.data(), u.size(), 3));
    } else {
      name = "lz4";
      packed.resize(LZ4F_compressFrameBound(u.size(), nullptr));
      packed.resize(LZ4F_compressFrame(packed.data(), packed.size(), u.data(), u.size(), nullptr));
    }
    Bytes c;
    put(c, std::uint64_t{0});  // message start time (not read)
    put(c, std::uint64_t{0});  // message end time
    put(c, static_cast<std::uint64_t>(u.size()));
    put(c, crc ? rosbag2::crc32(u.data(), u.size()) : std::uint32_t{0});
    str(c, name);
    put(c, static_cast<std::uint64_t>(packed.size()));
    c.insert(c.end(), packed.begin(), packed.end());
    return record(0x06, c);
  }
  /// Data End with the CRC of everything so far (the data section), or 0.
  McapBuilder& data_end(bool crc = true) {
    Bytes c;
    put(c, crc ? rosbag2::crc32(bytes_.data(), bytes_.size()) : std::uint32_t{0});
    return record(0x0F, c);
  }
  McapBuilder& footer() {
    Bytes c;
    put(c, std::uint64_t{0});  // no summary section
    put(c, std::uint64_t{0});
    put(c, std::uint32_t{0});
    return record(0x02, c);
  }
  /// Any record (e.g. an opcode readers must skip).
  McapBuilder& record(std::uint8_t op, const std::vector<std::uint8_t>& content) {
    bytes_.push_back(op);
    put(bytes_, static_cast<std::uint64_t>(content.size()));
    bytes_.insert(bytes_.end(), content.begin(), content.end());
    return *this;
  }
  McapBuilder& raw(const std::vector<std::uint8_t>& b) {
    bytes_.insert(bytes_.end(), b.begin(), b.end());
    return *this;
  }

  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  using Bytes = std::vector<std::uint8_t>;
  template <class T>
  static void put(Bytes& b, T v) {
    for (std::size_t i = 0; i < sizeof(T); ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  static void str(Bytes& b, const std::string& s) {
    put(b, static_cast<std::uint32_t>(s.size()));
    b.insert(b.end(), s.begin(), s.end());
  }
  Bytes bytes_;
};

/// A topic of an MCAP bag to make: its messages (receive time, payload).
struct McapTopic {
  std::string name, type;
  std::vector<std::pair<std::int64_t, std::vector<std::uint8_t>>> messages;
};

/// Writes BAG_DIR/metadata.yaml and BAG_DIR/NAME_0.mcap with `topics`, merged in time order, in chunks of
/// `per_chunk` messages (0: no chunks, messages in the data section). Returns the .mcap path.
inline std::string write_mcap_bag(const std::string& dir, const std::vector<McapTopic>& topics,
                                  McapBuilder::Compression compression, std::size_t per_chunk) {
  std::filesystem::create_directories(dir);
  const std::string name = std::filesystem::path(dir).filename().string() + "_0.mcap";
  rosbag2::BagMetadata meta;
  meta.storage_identifier = "mcap";
  meta.relative_file_paths = {name};
  McapBuilder file, chunk;
  file.magic().header();
  std::multimap<std::int64_t, std::pair<std::uint16_t, const std::vector<std::uint8_t>*>> all;
  for (std::size_t i = 0; i < topics.size(); ++i) {
    const auto id = static_cast<std::uint16_t>(i + 1);
    file.schema(id, topics[i].type).channel(id, id, topics[i].name);
    meta.topics_with_message_count.push_back(
        {{topics[i].name, topics[i].type, "cdr", rosbag2::kDefaultOfferedQos, ""}, topics[i].messages.size()});
    for (const auto& [t, data] : topics[i].messages) all.emplace(t, std::make_pair(id, &data));
  }
  std::size_t in_chunk = 0;
  for (const auto& [t, m] : all) {
    (per_chunk ? chunk : file).message(m.first, static_cast<std::uint64_t>(t), *m.second);
    if (per_chunk && ++in_chunk == per_chunk) file.chunk(chunk, compression), chunk = McapBuilder(), in_chunk = 0;
  }
  if (in_chunk) file.chunk(chunk, compression);
  file.data_end().footer().magic();
  meta.message_count = all.size();
  meta.starting_time_ns = all.empty() ? 0 : all.begin()->first;
  meta.duration_ns = all.empty() ? 0 : all.rbegin()->first - all.begin()->first;
  meta.files = {{name, meta.starting_time_ns, meta.duration_ns, meta.message_count}};
  std::ofstream(rosbag2::metadata_path(dir), std::ios::binary) << rosbag2::metadata_yaml(meta);
  const std::string path = (std::filesystem::path(dir) / name).string();
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(file.bytes().data()), static_cast<std::streamsize>(file.bytes().size()));
  return path;
}

}  // namespace huygens::testing
