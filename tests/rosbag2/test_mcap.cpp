// The MCAP reader: files made record by record (tests/rosbag2/rosbag2_testing.hpp's McapBuilder) in every chunk
// compression, and ROS 2's files truncated at every byte and corrupted at random: a Status every time, never a crash.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>

#include "huygens/rosbag2/cdr.hpp"
#include "huygens/rosbag2/crc32.hpp"
#include "rosbag2/rosbag2_testing.hpp"
#include "support/random_cases.hpp"
#include "support/temp_dir.hpp"

namespace huygens::rosbag2 {
namespace {

namespace fs = std::filesystem;
using testing::McapBuilder;
using Bytes = std::vector<std::uint8_t>;

/// Two topics of a few messages with distinct payloads, the second out of time order within the first's.
std::vector<testing::McapTopic> example_topics(int n) {
  testing::McapTopic a{"/chatter", msg::String::kTypeName, {}}, b{"/cmd_vel", msg::Twist::kTypeName, {}};
  for (int i = 0; i < n; ++i) {
    a.messages.push_back({100 + 10 * i, encode_cdr(msg::String{"m" + std::to_string(i)})});
    msg::Twist t;
    t.angular.z = i;
    b.messages.push_back({105 + 10 * i, encode_cdr(t)});
  }
  return {a, b};
}

void write_file(const std::string& path, const Bytes& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

Bytes read_file(const std::string& path) {
  const std::string text = testing::file_text(path);
  return Bytes(text.begin(), text.end());
}

/// A bag folder holding `bytes` as its one mcap file (the metadata of example_topics).
std::string bag_with(const testing::TempDir& tmp, const std::string& name, const Bytes& bytes) {
  const std::string file =
      testing::write_mcap_bag(tmp.file(name), example_topics(1), McapBuilder::Compression::kNone, 1);
  write_file(file, bytes);
  return tmp.file(name);
}

/// An unchunked mcap file: magic, header, the records `body` adds, data end, footer, magic.
Bytes mcap_file(const std::function<void(McapBuilder&)>& body) {
  McapBuilder b;
  b.magic().header();
  body(b);
  b.data_end().footer().magic();
  return b.bytes();
}

TEST(Mcap, ReadsEveryCompressionChunkedOrNotInTimeOrder) {
  testing::TempDir tmp("rosbag2_mcap_kinds");
  const auto topics = example_topics(25);
  int k = 0;
  for (const auto compression :
       {McapBuilder::Compression::kNone, McapBuilder::Compression::kZstd, McapBuilder::Compression::kLz4})
    for (const std::size_t per_chunk : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{1000}}) {
      if (per_chunk == 0 && compression != McapBuilder::Compression::kNone) continue;
      const std::string dir = tmp.file("bag" + std::to_string(k++));
      testing::write_mcap_bag(dir, topics, compression, per_chunk);
      std::vector<testing::ReadMessage> read;
      const Status s = testing::read_bag(dir, &read);
      ASSERT_TRUE(s.ok()) << s.message;
      ASSERT_EQ(read.size(), 50u);
      for (int i = 0; i < 50; ++i) {
        const auto& expected = topics[i % 2].messages[i / 2];
        EXPECT_EQ(read[i].topic, topics[i % 2].name);
        EXPECT_EQ(read[i].type, topics[i % 2].type);
        EXPECT_EQ(read[i].receive_time_ns, expected.first);
        EXPECT_EQ(read[i].data, expected.second);
      }
      ASSERT_TRUE(testing::read_bag(dir, &read, {"/cmd_vel"}).ok());
      EXPECT_EQ(read.size(), 25u);
    }
}

TEST(Mcap, SortsMessagesWithinAChunkByLogTime) {
  testing::TempDir tmp("rosbag2_mcap_order");
  McapBuilder chunk, file;
  chunk.schema(1, msg::String::kTypeName).channel(1, 1, "/s");
  for (const std::uint64_t t : {30, 10, 20, 10}) chunk.message(1, t, encode_cdr(msg::String{std::to_string(t)}));
  file.magic().header().chunk(chunk, McapBuilder::Compression::kZstd).data_end().footer().magic();
  std::vector<testing::ReadMessage> read;
  ASSERT_TRUE(testing::read_bag(bag_with(tmp, "b", file.bytes()), &read).ok());
  ASSERT_EQ(read.size(), 4u);
  std::vector<std::int64_t> times;
  for (const auto& m : read) times.push_back(m.receive_time_ns);
  EXPECT_EQ(times, (std::vector<std::int64_t>{10, 10, 20, 30}));
}

TEST(Mcap, SkipsUnknownRecordsAndRejectsBrokenReferences) {
  testing::TempDir tmp("rosbag2_mcap_refs");
  std::vector<testing::ReadMessage> read;
  // Opcodes readers do not know (0x80+ are user records) and index records are skipped.
  ASSERT_TRUE(
      testing::read_bag(bag_with(tmp, "skip", mcap_file([](McapBuilder& b) {
                                   b.record(0x80, {1, 2, 3}).schema(1, "std_msgs/msg/String").channel(1, 1, "/s");
                                   b.record(0x07, {}).message(1, 5, encode_cdr(msg::String{"x"}));
                                 })),
                        &read)
          .ok());
  EXPECT_EQ(read.size(), 1u);
  struct Case {
    const char* expect;
    std::function<void(McapBuilder&)> body;
  };
  const Case cases[] = {
      {"refers to channel 9", [](McapBuilder& b) { b.message(9, 1, {}); }},
      {"refers to schema 4", [](McapBuilder& b) { b.channel(1, 4, "/s"); }},
      {"Schema id 0 is reserved", [](McapBuilder& b) { b.schema(0, "x"); }},
      {"redefined", [](McapBuilder& b) { b.schema(1, "a").schema(1, "b"); }},
      {"Message record too short",
       [](McapBuilder& b) {
         b.schema(1, "a").channel(1, 1, "/s").record(0x05, {1, 0, 0});
       }},
      {"compression 'bz2' is not supported",
       [](McapBuilder& b) {
         Bytes c(8 * 3 + 4, 0);
         c.insert(c.end(), {3, 0, 0, 0, 'b', 'z', '2', 0, 0, 0, 0, 0, 0, 0, 0});
         b.record(0x06, c);
       }},
  };
  for (const Case& c : cases) {
    const Status s = testing::read_bag(bag_with(tmp, "case", mcap_file(c.body)), &read);
    EXPECT_NE(s.message.find(c.expect), std::string::npos) << c.expect << ": " << s.message;
    fs::remove_all(tmp.file("case"));
  }
}

TEST(Mcap, NamesFromTheFileAreEscapedInTheMessage) {
  // fuzz_rosbag2 found a schema redefined under a name holding a NUL byte, echoed raw into the message (a control
  // byte on the user's terminal): every name the reader quotes from the file goes through excerpt().
  testing::TempDir tmp("rosbag2_mcap_escape");
  const std::string nul("a\0b", 3), bell("/s\x07", 3);
  const std::function<void(McapBuilder&)> bodies[] = {
      [&](McapBuilder& b) { b.schema(1, nul).schema(1, "std_msgs/msg/String"); },
      [&](McapBuilder& b) { b.schema(1, "std_msgs/msg/String").channel(1, 1, bell).channel(1, 1, "/t"); },
      [](McapBuilder& b) {
        Bytes c(8 * 3 + 4, 0);
        c.insert(c.end(), {3, 0, 0, 0, 'z', 0x1b, '2', 0, 0, 0, 0, 0, 0, 0, 0});
        b.record(0x06, c);
      },
  };
  std::vector<testing::ReadMessage> read;
  for (const auto& body : bodies) {
    const Status s = testing::read_bag(bag_with(tmp, "case", mcap_file(body)), &read);
    ASSERT_EQ(s.code, StatusCode::kBadInput) << s.message;
    for (char c : s.message) EXPECT_GE(static_cast<unsigned char>(c), 0x20u) << s.message;
    EXPECT_NE(s.message.find("\\x"), std::string::npos) << s.message;  // the byte, as \xHH
    fs::remove_all(tmp.file("case"));
  }
}

TEST(Mcap, ChecksChunkAndDataSectionCrcs) {
  testing::TempDir tmp("rosbag2_mcap_crc");
  McapBuilder chunk;
  chunk.schema(1, msg::String::kTypeName).channel(1, 1, "/s").message(1, 7, encode_cdr(msg::String{"payload"}));
  for (const bool chunk_crc : {true, false}) {
    McapBuilder file;
    file.magic().header().chunk(chunk, McapBuilder::Compression::kNone, chunk_crc).data_end(false).footer().magic();
    Bytes bytes = file.bytes();
    const std::string needle = "payload";
    const auto at = std::search(bytes.begin(), bytes.end(), needle.begin(), needle.end());
    ASSERT_NE(at, bytes.end());
    *at = 'P';  // corrupt the uncompressed chunk
    std::vector<testing::ReadMessage> read;
    const Status s = testing::read_bag(bag_with(tmp, chunk_crc ? "crc" : "nocrc", bytes), &read);
    if (chunk_crc) {
      EXPECT_NE(s.message.find("Chunk CRC does not match"), std::string::npos) << s.message;
    } else {  // CRC 0 means "not computed": the corruption goes through (and shows in the payload)
      ASSERT_TRUE(s.ok()) << s.message;
      ASSERT_EQ(read.size(), 1u);
      msg::String text;
      ASSERT_TRUE(decode_cdr(read[0].data, &text).ok());
      EXPECT_EQ(text.data, "Payload");
    }
  }
  McapBuilder file;
  file.magic().header().chunk(chunk, McapBuilder::Compression::kLz4).data_end(true).footer().magic();
  std::vector<testing::ReadMessage> read;
  ASSERT_TRUE(testing::read_bag(bag_with(tmp, "data_ok", file.bytes()), &read).ok());
  Bytes bytes = file.bytes();
  bytes[8 + 9 + 4] ^= 0x01;  // "ros2" -> "sos2" in the Header record: only the data-section CRC sees it
  const Status s = testing::read_bag(bag_with(tmp, "data_bad", bytes), &read);
  EXPECT_NE(s.message.find("data section CRC"), std::string::npos) << s.message;
}

TEST(Mcap, Crc32HasTheStandardCheckValue) {
  const std::string check = "123456789";
  const auto* p = reinterpret_cast<const std::uint8_t*>(check.data());
  EXPECT_EQ(crc32(p, check.size()), 0xCBF43926u);
  EXPECT_EQ(crc32(p + 4, 5, crc32(p, 4)), 0xCBF43926u);  // continued
}

TEST(Mcap, LimitsOnRecordAndChunkSizesHold) {
  testing::TempDir tmp("rosbag2_mcap_limits");
  const std::string dir = tmp.file("big");
  testing::write_mcap_bag(dir, example_topics(200), McapBuilder::Compression::kZstd, 400);
  std::vector<testing::ReadMessage> read;
  ASSERT_TRUE(testing::read_bag(dir, &read).ok());
  BagReaderOptions o;
  o.max_chunk_bytes = 4096;  // the one chunk holds 400 messages of about 50 bytes
  BagReader reader;
  ASSERT_TRUE(reader.open(dir, o).ok());
  BagMessage m;
  bool has = false;
  const Status s = reader.next(&m, &has);
  EXPECT_NE(s.message.find("larger than the limit"), std::string::npos) << s.message;
  EXPECT_FALSE(has);
  EXPECT_TRUE(reader.next(&m, &has).ok() && !has);  // after an error the reader is at its end
}

std::vector<std::string> shared_mcap_files() {
  return {testing::shared_bags() + "/mcap/cdr_test/cdr_test_0.mcap",
          testing::shared_bags() + "/mcap/talker/talker.mcap"};
}

TEST(Mcap, Ros2sFilesTruncatedAtEveryByteAreErrors) {
  HUYGENS_REQUIRE_SHARED_BAGS();
  testing::TempDir tmp("rosbag2_mcap_truncated");
  for (const std::string& path : shared_mcap_files()) {
    const Bytes full = read_file(path);
    ASSERT_GT(full.size(), 10000u);
    const std::string dir = tmp.file("t");
    fs::create_directories(dir);
    fs::copy_file(fs::path(path).parent_path() / "metadata.yaml", dir + "/metadata.yaml");
    const std::string target = dir + "/" + fs::path(path).filename().string();
    std::vector<testing::ReadMessage> read;
    write_file(target, full);
    ASSERT_TRUE(testing::read_bag(dir, &read).ok());
    for (std::size_t n = full.size(); n-- > 0;) {  // every prefix, shortest last: cut the same file shorter
      fs::resize_file(target, n);
      const Status s = testing::read_bag(dir, &read);
      ASSERT_EQ(s.code, StatusCode::kBadInput) << path << " cut to " << n << " bytes";
      ASSERT_EQ(s.message.find('\n'), std::string::npos);
    }
    fs::remove_all(dir);
  }
}

TEST(Mcap, Ros2sFilesWithRandomCorruptionGiveAStatusNeverACrash) {
  // Robustness (a crash or sanitizer report is the failure): bytes flipped at random, lengths above all.
  HUYGENS_REQUIRE_SHARED_BAGS();
  testing::TempDir tmp("rosbag2_mcap_corrupt");
  std::mt19937_64 rng(40);
  const int n = testing::random_case_count(300);
  int rejected = 0;
  for (const std::string& path : shared_mcap_files()) {
    const Bytes full = read_file(path);
    std::uniform_int_distribution<std::size_t> where(0, full.size() - 1);
    std::uniform_int_distribution<int> byte(0, 255), flips(1, 4);
    const std::string dir = tmp.file("c");
    fs::create_directories(dir);
    fs::copy_file(fs::path(path).parent_path() / "metadata.yaml", dir + "/metadata.yaml",
                  fs::copy_options::overwrite_existing);
    const std::string target = dir + "/" + fs::path(path).filename().string();
    for (int c = 0; c < n; ++c) {
      Bytes bad = full;
      for (int k = flips(rng); k > 0; --k) bad[where(rng)] = static_cast<std::uint8_t>(byte(rng));
      write_file(target, bad);
      std::vector<testing::ReadMessage> read;
      rejected += !testing::read_bag(dir, &read).ok();
    }
  }
  EXPECT_GT(rejected, 0);
}

}  // namespace
}  // namespace huygens::rosbag2
