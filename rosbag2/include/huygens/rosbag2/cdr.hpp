#pragma once
// CDR (the serialization_format "cdr" of rosbag2, XCDR1 as ROS 2's rmw writes it) of the messages of messages.hpp,
// with eProsima Fast CDR 1.0 (private to rosbag2/src; docs/rosbag2.md, "CDR"):
//   - a payload starts with the 4-byte encapsulation header: 0x00, kind (0x01 CDR little endian, 0x00 CDR big
//     endian; both are read, little endian is written), two option bytes (read and ignored, written 0);
//   - fields follow in .msg order; a primitive of size n (1, 2, 4, 8) is aligned to a multiple of n counted from the
//     first byte after the header; nested messages and fixed arrays add no alignment of their own;
//   - string: uint32 length including the terminating NUL, the bytes, the NUL (an empty string is length 1, as
//     Fast DDS writes it; length 0 is read as empty too); T[]: uint32 element count, then the elements;
//   - bool is one byte 0 or 1 (any other value is an error).
// Decoding is bounds-checked: a payload shorter than its fields, a count larger than the bytes that remain, a bool
// other than 0/1, a string without its NUL, or more than 3 bytes after the last field (3 at most: padding to a
// multiple of 4) give kBadInput naming the type, the field path and the byte offset; nothing is allocated beyond
// what the remaining bytes can hold.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "huygens/model/status.hpp"
#include "huygens/rosbag2/messages.hpp"

namespace huygens::rosbag2 {

/// Decodes `size` bytes at `data` into *out. Defined for every message of messages.hpp (msg::Time ... msg::Log,
/// msg::test_msgs::*); *out is unspecified on error.
template <class Message>
Status decode_cdr(const std::uint8_t* data, std::size_t size, Message* out);

template <class Message>
Status decode_cdr(const std::vector<std::uint8_t>& bytes, Message* out) {
  return decode_cdr(bytes.data(), bytes.size(), out);
}

/// The CDR little-endian payload of `message`, header 00 01 00 00 first, no padding after the last field (the
/// bytes ROS 2's Fast DDS rmw writes for the same message).
template <class Message>
std::vector<std::uint8_t> encode_cdr(const Message& message);

}  // namespace huygens::rosbag2
