// A reader of MCAP files (the format of mcap.dev/spec, version "0"), written here because Debian 12 has no MCAP
// library (docs/rosbag2.md, "mcap"). Reading only.
//   file    = magic, records, magic; magic = 0x89 "MCAP" 0x30 "\r\n"
//   record  = opcode (uint8), content length (uint64), content; integers little endian; string = uint32 length +
//             bytes; a map = uint32 byte length + (key string, value string) pairs; unknown opcodes are skipped
//   data section: Header first; Schema, Channel, Message and Chunk records (a Chunk holds Schema, Channel and Message
//             records, compressed "" / "zstd" / "lz4" frame), index records (skipped); Data End closes it; the
//             summary section (skipped) and the Footer follow, then the magic.
// Every length is checked against the bytes that remain before anything is read or allocated; a record larger than
// max_chunk_bytes, a chunk whose uncompressed size is, a CRC that does not match (chunk CRC and data-section CRC
// where the file sets them; 0 means "not computed"), or a file that ends before its footer and magic is an error
// naming the file and the byte offset.
#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <vector>

#include "huygens/model/input_text.hpp"
#include "huygens/rosbag2/crc32.hpp"
#include "storage.hpp"

namespace huygens::rosbag2 {
namespace {

constexpr std::array<std::uint8_t, 8> kMagic = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
constexpr std::size_t kRecordHeaderBytes = 9;  // opcode + uint64 length

enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kDataEnd = 0x0F,
};

/// Bounds-checked little-endian reads over [data, data + size); every read returns false instead of overrunning.
class Cursor {
 public:
  Cursor(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  template <class T>
  bool integer(T* out) {
    if (remaining() < sizeof(T)) return false;
    T v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) v = static_cast<T>(v | static_cast<T>(T(data_[at_ + i]) << (8 * i)));
    at_ += sizeof(T);
    *out = v;
    return true;
  }
  /// uint32 length + bytes, as a view.
  bool bytes(const std::uint8_t** out, std::size_t* n) {
    std::uint32_t length = 0;
    if (!integer(&length) || remaining() < length) return false;
    *out = data_ + at_;
    *n = length;
    at_ += length;
    return true;
  }
  bool string(std::string* out) {
    const std::uint8_t* p = nullptr;
    std::size_t n = 0;
    if (!bytes(&p, &n)) return false;
    out->assign(reinterpret_cast<const char*>(p), n);
    return true;
  }
  /// uint32 byte length + (key, value) string pairs.
  bool string_map(std::map<std::string, std::string>* out) {
    const std::uint8_t* p = nullptr;
    std::size_t n = 0;
    if (!bytes(&p, &n)) return false;
    Cursor inner(p, n);
    while (inner.remaining() > 0) {
      std::string key, value;
      if (!inner.string(&key) || !inner.string(&value)) return false;
      (*out)[key] = value;
    }
    return true;
  }
  bool skip(std::size_t n) {
    if (remaining() < n) return false;
    at_ += n;
    return true;
  }
  std::size_t remaining() const { return size_ - at_; }
  std::size_t offset() const { return at_; }
  const std::uint8_t* here() const { return data_ + at_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

class McapReader : public StorageReader {
 public:
  McapReader(std::string path, const StorageReadOptions& options, TopicTable* table)
      : path_(std::move(path)), options_(options), table_(table) {}

  Status open() {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path_, ec);
    if (ec) return Status::BadInput(path_ + ": no such storage file");
    file_size_ = size;
    file_.reset(std::fopen(path_.c_str(), "rb"));
    if (!file_) return Status::BadInput(path_ + ": cannot open");
    std::array<std::uint8_t, kMagic.size()> magic{};
    if (file_size_ < 2 * kMagic.size() || !read_exact(magic.data(), magic.size()) || magic != kMagic)
      return fail(0, "not an MCAP file (no MCAP magic at its start)");
    return Status::Ok();
  }

  Status next(BagMessage* message, bool* has_message) override {
    *has_message = false;
    while (!done_) {
      if (pending_ < chunk_messages_.size()) {
        const ChunkMessage& m = chunk_messages_[pending_++];
        emit(m.channel, m.log_time, chunk_.data() + m.offset, m.size, message);
        *has_message = true;
        return Status::Ok();
      }
      const Status s = read_record(message, has_message);
      if (!s.ok()) {
        done_ = true;
        return s;
      }
      if (*has_message) return Status::Ok();
    }
    return Status::Ok();
  }

 private:
  struct Channel {
    const TopicMetadata* topic;  // in *table_
    bool selected;
  };
  struct ChunkMessage {
    std::int64_t log_time;
    const Channel* channel;
    std::size_t offset, size;  // in chunk_
  };

  Status fail(std::uint64_t at, const std::string& what) const {
    return Status::BadInput(path_ + ": byte " + std::to_string(at) + ": " + what);
  }

  bool read_exact(std::uint8_t* out, std::size_t n) {
    if (n > 0 && std::fread(out, 1, n, file_.get()) != n) return false;
    if (!in_summary_) data_crc_ = crc32(out, n, data_crc_);
    position_ += n;
    return true;
  }

  void emit(const Channel* channel, std::int64_t log_time, const std::uint8_t* data, std::size_t size,
            BagMessage* message) {
    message->topic = channel->topic;
    message->receive_time_ns = log_time;
    message->data.assign(data, data + size);
    if (message->file != path_) message->file = path_;
  }

  /// Reads the next record of the file; a Message record of a selected topic outside chunks is emitted at once.
  Status read_record(BagMessage* message, bool* has_message) {
    const std::uint64_t at = position_;
    const std::uint64_t left = file_size_ - position_;
    if (left < kRecordHeaderBytes) return fail(at, "file ends without a Footer record (truncated)");
    std::array<std::uint8_t, kRecordHeaderBytes> header{};
    const std::uint32_t crc_before = data_crc_;
    if (!read_exact(header.data(), header.size())) return fail(at, "read error");
    Cursor h(header.data() + 1, 8);
    std::uint64_t length = 0;
    h.integer(&length);
    const std::uint8_t op = header[0];
    if (length > left - kRecordHeaderBytes)
      return fail(at, "record opcode " + std::to_string(op) + " of " + std::to_string(length) +
                          " bytes runs past the end of the file (" + std::to_string(left - kRecordHeaderBytes) +
                          " bytes left: truncated)");
    if (length > options_.max_chunk_bytes)
      return fail(at, "record of " + std::to_string(length) + " bytes is larger than the limit of " +
                          std::to_string(options_.max_chunk_bytes));
    if (op == kDataEnd) in_summary_ = true;  // its own bytes are not part of the data-section CRC
    record_.resize(length);
    if (!read_exact(record_.data(), record_.size())) return fail(at, "read error");
    if (first_record_ && op != kHeader)
      return fail(at, "the first record is opcode " + std::to_string(op) + ", not a Header");
    first_record_ = false;
    Cursor c(record_.data(), record_.size());
    switch (op) {
      case kFooter:
        return finish(at);
      case kDataEnd: {
        std::uint32_t crc = 0;
        if (!c.integer(&crc)) return fail(at, "Data End record too short");
        if (crc != 0 && crc != crc_before)
          return fail(at, "data section CRC " + std::to_string(crc_before) + " does not match the recorded " +
                              std::to_string(crc));
        return Status::Ok();
      }
      case kSchema:
      case kChannel:
        return in_summary_ ? Status::Ok() : definition(op, c, at);
      case kMessage: {
        if (in_summary_) return Status::Ok();
        const Channel* channel = nullptr;
        std::int64_t log_time = 0;
        Status s = message_header(c, at, &channel, &log_time);
        if (s.ok() && channel->selected) {
          emit(channel, log_time, c.here(), c.remaining(), message);
          *has_message = true;
        }
        return s;
      }
      case kChunk:
        return in_summary_ ? Status::Ok() : chunk(c, at);
      default:
        return Status::Ok();  // header, indexes, statistics, attachments, metadata: not needed
    }
  }

  Status finish(std::uint64_t at) {
    std::array<std::uint8_t, kMagic.size()> magic{};
    if (file_size_ - position_ < kMagic.size() || !read_exact(magic.data(), magic.size()) || magic != kMagic)
      return fail(at, "no MCAP magic after the Footer (truncated or corrupt)");
    if (!in_summary_) return fail(at, "Footer before the Data End record");
    done_ = true;
    return Status::Ok();
  }

  /// A Schema or Channel record (in the data section or a chunk).
  Status definition(std::uint8_t op, Cursor& c, std::uint64_t at) {
    if (op == kSchema) {
      std::uint16_t id = 0;
      std::string name, encoding;
      const std::uint8_t* data = nullptr;
      std::size_t n = 0;
      if (!c.integer(&id) || !c.string(&name) || !c.string(&encoding) || !c.bytes(&data, &n))
        return fail(at, "Schema record too short");
      if (id == 0) return fail(at, "Schema id 0 is reserved");
      const auto [it, added] = schemas_.emplace(id, name);
      if (!added && it->second != name)
        return fail(at, "Schema " + std::to_string(id) + " redefined as '" + excerpt(name) + "' (was '" +
                            excerpt(it->second) + "')");
      return Status::Ok();
    }
    std::uint16_t id = 0, schema_id = 0;
    std::string topic, encoding;
    std::map<std::string, std::string> metadata;
    if (!c.integer(&id) || !c.integer(&schema_id) || !c.string(&topic) || !c.string(&encoding) ||
        !c.string_map(&metadata))
      return fail(at, "Channel record too short or its metadata malformed");
    const auto schema = schemas_.find(schema_id);
    if (schema_id != 0 && schema == schemas_.end())
      return fail(at, "Channel " + std::to_string(id) + " refers to schema " + std::to_string(schema_id) +
                          ", which no Schema record defined before it");
    const TopicMetadata t{topic, schema_id ? schema->second : std::string(), encoding, metadata["offered_qos_profiles"],
                          metadata["topic_type_hash"]};
    const TopicMetadata* interned = table_->intern(t);
    const auto [it, added] = channels_.emplace(id, Channel{interned, options_.selected(topic)});
    if (!added && it->second.topic != interned)
      return fail(at, "Channel " + std::to_string(id) + " redefined as '" + excerpt(topic) + "' (was '" +
                          excerpt(it->second.topic->name) + "')");
    return Status::Ok();
  }

  Status message_header(Cursor& c, std::uint64_t at, const Channel** channel, std::int64_t* log_time) {
    std::uint16_t channel_id = 0;
    std::uint32_t sequence = 0;
    std::uint64_t log = 0, publish = 0;
    if (!c.integer(&channel_id) || !c.integer(&sequence) || !c.integer(&log) || !c.integer(&publish))
      return fail(at, "Message record too short");
    const auto it = channels_.find(channel_id);
    if (it == channels_.end())
      return fail(at, "Message refers to channel " + std::to_string(channel_id) +
                          ", which no Channel record defined before it");
    if (log > static_cast<std::uint64_t>(INT64_MAX)) return fail(at, "Message log time beyond int64 nanoseconds");
    if (c.remaining() > options_.max_message_bytes)
      return fail(at, "Message of " + std::to_string(c.remaining()) + " bytes is larger than the limit");
    *channel = &it->second;
    *log_time = static_cast<std::int64_t>(log);
    return Status::Ok();
  }

  Status chunk(Cursor& c, std::uint64_t at) {
    std::uint64_t start = 0, end = 0, uncompressed_size = 0, records_length = 0;
    std::uint32_t crc = 0;
    std::string compression;
    if (!c.integer(&start) || !c.integer(&end) || !c.integer(&uncompressed_size) || !c.integer(&crc) ||
        !c.string(&compression) || !c.integer(&records_length))
      return fail(at, "Chunk record too short");
    if (records_length != c.remaining())
      return fail(at, "Chunk records length " + std::to_string(records_length) + " is not the " +
                          std::to_string(c.remaining()) + " bytes the record has left");
    if (uncompressed_size > options_.max_chunk_bytes)
      return fail(at, "Chunk of " + std::to_string(uncompressed_size) + " uncompressed bytes is larger than the limit");
    Status s = decompress(compression, c.here(), c.remaining(), uncompressed_size, at);
    if (!s.ok()) return s;
    if (crc != 0 && crc32(chunk_.data(), chunk_.size()) != crc)
      return fail(at, "Chunk CRC does not match its uncompressed records (corrupt)");
    chunk_messages_.clear();
    pending_ = 0;
    Cursor records(chunk_.data(), chunk_.size());
    while (records.remaining() > 0) {
      const std::uint64_t inner_at = records.offset();
      std::uint8_t op = 0;
      std::uint64_t length = 0;
      if (!records.integer(&op) || !records.integer(&length) || length > records.remaining())
        return fail(at, "Chunk record at uncompressed byte " + std::to_string(inner_at) + " runs past the chunk's end");
      Cursor r(records.here(), static_cast<std::size_t>(length));
      const std::size_t content = records.offset();
      records.skip(static_cast<std::size_t>(length));
      if (op == kSchema || op == kChannel) {
        s = definition(op, r, at);
      } else if (op == kMessage) {
        const Channel* channel = nullptr;
        std::int64_t log_time = 0;
        s = message_header(r, at, &channel, &log_time);
        if (s.ok() && channel->selected)
          chunk_messages_.push_back({log_time, channel, content + r.offset(), r.remaining()});
      }
      if (!s.ok()) return s;
    }
    std::stable_sort(chunk_messages_.begin(), chunk_messages_.end(),
                     [](const ChunkMessage& a, const ChunkMessage& b) { return a.log_time < b.log_time; });
    return Status::Ok();
  }

  Status decompress(const std::string& compression, const std::uint8_t* src, std::size_t n, std::uint64_t size,
                    std::uint64_t at) {
    chunk_.resize(static_cast<std::size_t>(size));
    if (compression.empty()) {
      if (n != size)
        return fail(at, "uncompressed Chunk of " + std::to_string(n) + " bytes declares " + std::to_string(size));
      if (n > 0) std::memcpy(chunk_.data(), src, n);
      return Status::Ok();
    }
    if (compression == "zstd") {
      const std::size_t got = ZSTD_decompress(chunk_.data(), chunk_.size(), src, n);
      if (ZSTD_isError(got)) return fail(at, std::string("zstd Chunk: ") + ZSTD_getErrorName(got));
      if (got != size)
        return fail(at, "zstd Chunk gives " + std::to_string(got) + " bytes, declares " + std::to_string(size));
      return Status::Ok();
    }
    if (compression == "lz4") return lz4_frame(src, n, at);
    return fail(at, "Chunk compression '" + excerpt(compression) + "' is not supported (\"\", zstd, lz4)");
  }

  Status lz4_frame(const std::uint8_t* src, std::size_t n, std::uint64_t at) {
    LZ4F_dctx* raw = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&raw, LZ4F_VERSION))) return fail(at, "lz4: out of memory");
    std::unique_ptr<LZ4F_dctx, decltype(&LZ4F_freeDecompressionContext)> ctx(raw, &LZ4F_freeDecompressionContext);
    std::size_t in = 0, out = 0;
    for (;;) {
      std::size_t src_n = n - in, dst_n = chunk_.size() - out;
      const std::size_t hint = LZ4F_decompress(ctx.get(), chunk_.data() + out, &dst_n, src + in, &src_n, nullptr);
      if (LZ4F_isError(hint)) return fail(at, std::string("lz4 Chunk: ") + LZ4F_getErrorName(hint));
      in += src_n;
      out += dst_n;
      if (hint == 0) break;  // end of the frame
      if (src_n == 0 && dst_n == 0)
        return fail(at,
                    "lz4 Chunk ends early or holds more than its declared " + std::to_string(chunk_.size()) + " bytes");
    }
    if (out != chunk_.size() || in != n)
      return fail(at, "lz4 Chunk gives " + std::to_string(out) + " bytes, declares " + std::to_string(chunk_.size()));
    return Status::Ok();
  }

  std::string path_;
  StorageReadOptions options_;
  std::unique_ptr<std::FILE, FileCloser> file_;
  std::uint64_t file_size_ = 0, position_ = 0;
  std::uint32_t data_crc_ = 0;  // of the data section read so far
  bool first_record_ = true, in_summary_ = false, done_ = false;
  std::map<std::uint16_t, std::string> schemas_;
  TopicTable* table_;
  std::map<std::uint16_t, Channel> channels_;  // std::map: stable addresses for ChunkMessage::channel
  std::vector<std::uint8_t> record_, chunk_;
  std::vector<ChunkMessage> chunk_messages_;
  std::size_t pending_ = 0;
};

}  // namespace

Status open_mcap_reader(const std::string& path, const StorageReadOptions& options, TopicTable* topics,
                        std::unique_ptr<StorageReader>* out) {
  auto reader = std::make_unique<McapReader>(path, options, topics);
  const Status s = reader->open();
  if (s.ok()) *out = std::move(reader);
  return s;
}

}  // namespace huygens::rosbag2
