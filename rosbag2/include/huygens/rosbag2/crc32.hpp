#pragma once
// CRC-32 as MCAP (and zlib, PNG, gzip) computes it: ISO-HDLC, reflected polynomial 0xEDB88320, initial value and
// final xor 0xFFFFFFFF; check value crc32("123456789") = 0xCBF43926. zlib's crc32() computes it (src/crc32.cpp).
#include <cstddef>
#include <cstdint>

namespace huygens::rosbag2 {

/// The CRC of `size` bytes at `data`, continuing from `crc` (the CRC of the bytes before; 0 to start), as zlib's
/// crc32(crc, data, size).
std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace huygens::rosbag2
