// libFuzzer target: the rosbag2 readers (rosbag2/, built only where huygens::rosbag2 exists): every input is decoded
// as the CDR of each message type the library knows, parsed as metadata.yaml, and, when it starts with MCAP's magic,
// read as the mcap storage file of a bag (BagReader over a folder made once in $TMPDIR).
// Asserts: one-line errors; a decoded message that encodes and decodes again to the same bytes.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "fuzz_checks.hpp"
#include "huygens/rosbag2/bag_reader.hpp"
#include "huygens/rosbag2/cdr.hpp"
#include "huygens/rosbag2/messages.hpp"
#include "huygens/rosbag2/metadata.hpp"

namespace {

namespace rb = huygens::rosbag2;
using huygens::fuzz::broken;

constexpr std::size_t kMaxMessagesRead = 1000;  ///< per input: an mcap file of many tiny messages stays fast
constexpr unsigned char kMcapMagic[] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

template <class Message>
void decode(const std::uint8_t* data, std::size_t size, const char* type) {
  Message m;
  const huygens::Status s = rb::decode_cdr(data, size, &m);
  huygens::fuzz::expect_one_line_error(s, type);
  if (!s.ok()) return;
  const std::vector<std::uint8_t> bytes = rb::encode_cdr(m);
  Message again;
  if (const huygens::Status back = rb::decode_cdr(bytes, &again); !back.ok())
    broken("CDR re-encoding decodes", back.message);
  if (rb::encode_cdr(again) != bytes) broken("CDR round trip", type);
}

/// The bag folder whose storage file each mcap input becomes.
const std::string& bag_dir() {
  static const std::string dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string d = std::string(tmp && *tmp ? tmp : "/tmp") + "/huygens_fuzz_rosbag2_" + std::to_string(getpid());
    std::string mkdir = "mkdir -p '" + d + "'";
    if (std::system(mkdir.c_str()) != 0) broken("set-up", "cannot create " + d);
    rb::BagMetadata metadata;
    metadata.storage_identifier = "mcap";
    metadata.relative_file_paths = {"fuzz.mcap"};
    if (std::FILE* f = std::fopen((d + "/metadata.yaml").c_str(), "wb")) {
      const std::string text = rb::metadata_yaml(metadata);
      std::fwrite(text.data(), 1, text.size(), f);
      std::fclose(f);
    }
    return d;
  }();
  return dir;
}

void read_mcap(const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen((bag_dir() + "/fuzz.mcap").c_str(), "wb");
  if (!f) broken("set-up", "cannot write the mcap file");
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  rb::BagReader reader;
  huygens::Status s = reader.open(bag_dir());
  huygens::fuzz::expect_one_line_error(s, "BagReader::open");
  bool more = s.ok();
  for (std::size_t n = 0; more && n < kMaxMessagesRead; ++n) {
    rb::BagMessage message;
    s = reader.next(&message, &more);
    huygens::fuzz::expect_one_line_error(s, "BagReader::next");
    more = more && s.ok();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  decode<rb::msg::JointState>(data, size, "JointState");
  decode<rb::msg::Twist>(data, size, "Twist");
  decode<rb::msg::Odometry>(data, size, "Odometry");
  decode<rb::msg::String>(data, size, "String");
  decode<rb::msg::Log>(data, size, "Log");
  decode<rb::msg::test_msgs::BasicTypes>(data, size, "BasicTypes");
  decode<rb::msg::test_msgs::Arrays>(data, size, "Arrays");

  rb::BagMetadata metadata;
  huygens::fuzz::expect_one_line_error(
      rb::parse_metadata(std::string(reinterpret_cast<const char*>(data), size), "fuzz/metadata.yaml", &metadata),
      "parse_metadata");

  if (size >= sizeof kMcapMagic && std::memcmp(data, kMcapMagic, sizeof kMcapMagic) == 0) read_mcap(data, size);
  return 0;
}
