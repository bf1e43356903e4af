// CDR decoding and encoding with eProsima Fast CDR 1.0 (cdr.hpp; docs/rosbag2.md, "CDR"). Fast CDR does the byte
// order, the alignment (counted from the end of the encapsulation header: read_encapsulation / serialize_encapsulation
// reset its alignment origin there) and the bounds of every primitive read; the counts of strings and sequences are
// checked here against the bytes that remain before anything is allocated.
#include "huygens/rosbag2/cdr.hpp"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>
#include <fastcdr/exceptions/NotEnoughMemoryException.h>

#include <array>
#include <new>
#include <string>
#include <type_traits>

#include "huygens/rosbag2/message_fields.hpp"

namespace huygens::rosbag2 {
namespace {

namespace fc = eprosima::fastcdr;

constexpr std::size_t kEncapsulationBytes = 4;
constexpr std::uint8_t kCdrBigEndian = 0x00, kCdrLittleEndian = 0x01;
constexpr std::size_t kMaxTrailingPadding = 3;  ///< padding to a multiple of 4 after the last field
constexpr std::size_t kInitialEncodeBytes = 512;

template <class T>
constexpr bool kPrimitive = std::is_arithmetic_v<T>;

/// A malformed payload: thrown inside this file only and turned into a Status by decode_cdr.
struct DecodeError {
  std::string message;
};

/// The dotted path of the field being read or written, e.g. "basic_types_values[2].int32_value".
class FieldPath {
 public:
  void push(const char* name) { entries_.push_back({name, -1}); }
  void push_index(long index) { entries_.push_back({nullptr, index}); }
  void pop() { entries_.pop_back(); }
  std::string str() const {
    std::string s;
    for (const Entry& e : entries_) {
      if (e.name) {
        if (!s.empty()) s += '.';
        s += e.name;
      } else {
        s += '[' + std::to_string(e.index) + ']';
      }
    }
    return s.empty() ? "(message)" : s;
  }

 private:
  struct Entry {
    const char* name;
    long index;
  };
  std::vector<Entry> entries_;
};

class Decoder {
 public:
  Decoder(fc::Cdr& cdr, std::size_t size) : cdr_(cdr), size_(size) {}

  template <class T>
  void operator()(const char* name, T& value) {
    path_.push(name);
    read(value);
    path_.pop();
  }

  std::size_t offset() const { return cdr_.getSerializedDataLength(); }
  const FieldPath& path() const { return path_; }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw DecodeError{"field " + path_.str() + " at byte " + std::to_string(offset()) + ": " + what};
  }

  /// Bytes left after aligning to `alignment` (0 when the padding itself does not fit).
  std::size_t remaining_after(std::size_t alignment) const {
    const std::size_t at = offset();
    const std::size_t padded = at + fc::Cdr::alignment(at - kEncapsulationBytes, alignment);
    return padded <= size_ ? size_ - padded : 0;
  }

  /// A string or sequence count of `count` elements of at least `element_bytes` each (aligned to `alignment`).
  void check_count(std::uint32_t count, std::size_t element_bytes, std::size_t alignment, const char* what) const {
    const std::size_t left = remaining_after(alignment);
    if (static_cast<std::uint64_t>(count) * element_bytes > left)
      fail(std::string(what) + " count " + std::to_string(count) + " needs at least " +
           std::to_string(static_cast<std::uint64_t>(count) * element_bytes) + " bytes, " + std::to_string(left) +
           " remain");
  }

  template <class T>
  std::enable_if_t<kPrimitive<T>> read(T& value) {
    cdr_.deserialize(value);  // bool: Fast CDR rejects bytes other than 0 and 1
  }

  void read(std::string& value) {
    std::uint32_t length = 0;
    cdr_.deserialize(length);
    if (length == 0) {  // not what Fast DDS writes for "", but other CDR writers do
      value.clear();
      return;
    }
    check_count(length, 1, 1, "string length");
    value.resize(length);
    cdr_.deserializeArray(&value[0], length);
    if (value.back() != '\0') fail("string of length " + std::to_string(length) + " does not end with NUL");
    value.pop_back();
  }

  template <class T>
  void read_elements(T* first, std::size_t n) {
    if constexpr (kPrimitive<T> && !std::is_same_v<T, bool>) {
      cdr_.deserializeArray(first, n);
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        path_.push_index(static_cast<long>(i));
        read(first[i]);
        path_.pop();
      }
    }
  }

  template <class T>
  void read(std::vector<T>& values) {
    std::uint32_t count = 0;
    cdr_.deserialize(count);
    if constexpr (kPrimitive<T>) {
      check_count(count, sizeof(T), sizeof(T), "sequence");
    } else if constexpr (std::is_same_v<T, std::string>) {
      check_count(count, sizeof(std::uint32_t), sizeof(std::uint32_t), "string sequence");
    } else {
      check_count(count, 1, 1, "sequence");
    }
    values.resize(count);
    read_elements(values.data(), values.size());
  }

  template <class T, std::size_t N>
  void read(std::array<T, N>& values) {
    read_elements(values.data(), N);
  }

  template <class T>
  std::enable_if_t<std::is_class_v<T>> read(T& message) {
    fields(*this, message);
  }

  fc::Cdr& cdr_;
  std::size_t size_;
  FieldPath path_;
};

class Encoder {
 public:
  explicit Encoder(fc::Cdr& cdr) : cdr_(cdr) {}

  template <class T>
  void operator()(const char*, const T& value) {
    write(value);
  }

 private:
  template <class T>
  std::enable_if_t<kPrimitive<T>> write(const T& value) {
    cdr_.serialize(value);
  }

  void write(const std::string& value) {  // length with the NUL, the bytes, the NUL (also for "": length 1)
    cdr_.serialize(static_cast<std::uint32_t>(value.size() + 1));
    if (!value.empty()) cdr_.serializeArray(value.data(), value.size());
    cdr_.serialize('\0');
  }

  template <class T>
  void write_elements(const T* first, std::size_t n) {
    if constexpr (kPrimitive<T> && !std::is_same_v<T, bool>) {
      if (n > 0) cdr_.serializeArray(first, n);
    } else {
      for (std::size_t i = 0; i < n; ++i) write(first[i]);
    }
  }

  template <class T>
  void write(const std::vector<T>& values) {
    cdr_.serialize(static_cast<std::uint32_t>(values.size()));
    write_elements(values.data(), values.size());
  }

  template <class T, std::size_t N>
  void write(const std::array<T, N>& values) {
    write_elements(values.data(), N);
  }

  template <class T>
  std::enable_if_t<std::is_class_v<T>> write(const T& message) {
    fields(*this, const_cast<T&>(message));  // the field lists take T&; the encoder only reads
  }

  fc::Cdr& cdr_;
};

}  // namespace

template <class Message>
Status decode_cdr(const std::uint8_t* data, std::size_t size, Message* out) {
  const std::string type = Message::kTypeName;
  if (size < kEncapsulationBytes)
    return Status::BadInput(type + ": CDR payload of " + std::to_string(size) +
                            " bytes is shorter than its 4-byte encapsulation header");
  if (data[0] != 0 || (data[1] != kCdrBigEndian && data[1] != kCdrLittleEndian))
    return Status::BadInput(type + ": encapsulation header " + std::to_string(data[0]) + " " + std::to_string(data[1]) +
                            " is not plain CDR (0 0 big endian or 0 1 little endian)");
  // Fast CDR reads through a char*; it never writes to a buffer it deserializes from.
  fc::FastBuffer buffer(reinterpret_cast<char*>(const_cast<std::uint8_t*>(data)), size);
  fc::Cdr cdr(buffer, fc::Cdr::DEFAULT_ENDIAN, fc::Cdr::DDS_CDR);
  Decoder decoder(cdr, size);
  try {
    cdr.read_encapsulation();
    fields(decoder, *out);
  } catch (const DecodeError& e) {
    return Status::BadInput(type + ": " + e.message);
  } catch (const fc::exception::Exception& e) {
    return Status::BadInput(type + ": field " + decoder.path().str() + " at byte " + std::to_string(decoder.offset()) +
                            " of " + std::to_string(size) + ": " + e.what());
  } catch (const std::bad_alloc&) {
    return Status::BadInput(type + ": field " + decoder.path().str() + ": out of memory");
  }
  const std::size_t trailing = size - decoder.offset();
  if (trailing > kMaxTrailingPadding)
    return Status::BadInput(type + ": " + std::to_string(trailing) + " bytes after the last field (payload of " +
                            std::to_string(size) + " bytes, fields end at byte " + std::to_string(decoder.offset()) +
                            ")");
  return Status::Ok();
}

template <class Message>
std::vector<std::uint8_t> encode_cdr(const Message& message) {
  // Into zeroed memory of our own: Fast CDR skips alignment padding without writing it, and ROS 2's payloads have
  // zero padding. A buffer too small throws before anything is lost; then it is doubled and the message encoded again.
  std::vector<std::uint8_t> out(kInitialEncodeBytes, 0);
  for (;;) {
    fc::FastBuffer buffer(reinterpret_cast<char*>(out.data()), out.size());
    fc::Cdr cdr(buffer, fc::Cdr::LITTLE_ENDIANNESS, fc::Cdr::DDS_CDR);
    try {
      cdr.serialize_encapsulation();
      Encoder encoder(cdr);
      fields(encoder, const_cast<Message&>(message));
      out.resize(cdr.getSerializedDataLength());
      return out;
    } catch (const fc::exception::NotEnoughMemoryException&) {
      out.assign(2 * out.size(), 0);
    }
  }
}

#define HUYGENS_ROSBAG2_CDR(Type)                                                          \
  template Status decode_cdr<Type>(const std::uint8_t* data, std::size_t size, Type* out); \
  template std::vector<std::uint8_t> encode_cdr<Type>(const Type& message);

HUYGENS_ROSBAG2_CDR(msg::Time)
HUYGENS_ROSBAG2_CDR(msg::Header)
HUYGENS_ROSBAG2_CDR(msg::JointState)
HUYGENS_ROSBAG2_CDR(msg::Vector3)
HUYGENS_ROSBAG2_CDR(msg::Twist)
HUYGENS_ROSBAG2_CDR(msg::Point)
HUYGENS_ROSBAG2_CDR(msg::Quaternion)
HUYGENS_ROSBAG2_CDR(msg::Pose)
HUYGENS_ROSBAG2_CDR(msg::PoseWithCovariance)
HUYGENS_ROSBAG2_CDR(msg::TwistWithCovariance)
HUYGENS_ROSBAG2_CDR(msg::Odometry)
HUYGENS_ROSBAG2_CDR(msg::String)
HUYGENS_ROSBAG2_CDR(msg::Log)
HUYGENS_ROSBAG2_CDR(msg::test_msgs::BasicTypes)
HUYGENS_ROSBAG2_CDR(msg::test_msgs::Constants)
HUYGENS_ROSBAG2_CDR(msg::test_msgs::Defaults)
HUYGENS_ROSBAG2_CDR(msg::test_msgs::Arrays)
#undef HUYGENS_ROSBAG2_CDR

namespace msg {

std::int64_t to_nanoseconds(const Time& time) {
  return static_cast<std::int64_t>(time.sec) * 1000000000 + static_cast<std::int64_t>(time.nanosec);
}

Status time_from_nanoseconds(std::int64_t ns, Time* out) {
  constexpr std::int64_t kNsPerS = 1000000000;
  std::int64_t sec = ns / kNsPerS, rest = ns % kNsPerS;
  if (rest < 0) rest += kNsPerS, --sec;  // floor division
  if (sec < INT32_MIN || sec > INT32_MAX)
    return Status::BadInput("time " + std::to_string(ns) + " ns: " + std::to_string(sec) +
                            " s does not fit builtin_interfaces/Time's int32 sec");
  out->sec = static_cast<std::int32_t>(sec);
  out->nanosec = static_cast<std::uint32_t>(rest);
  return Status::Ok();
}

}  // namespace msg
}  // namespace huygens::rosbag2
