// CRC-32 (crc32.hpp) with zlib's crc32(), which computes the same CRC several bytes at a time.
#include "huygens/rosbag2/crc32.hpp"

#include <zlib.h>

#include <algorithm>
#include <limits>

namespace huygens::rosbag2 {

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc) {
  uLong c = crc;
  constexpr std::size_t kMaxBlock = std::numeric_limits<uInt>::max();  // zlib takes uInt lengths
  for (std::size_t done = 0; done < size;) {
    const std::size_t n = std::min(size - done, kMaxBlock);
    c = ::crc32(c, data + done, static_cast<uInt>(n));
    done += n;
  }
  return static_cast<std::uint32_t>(c);
}

}  // namespace huygens::rosbag2
