// Malformed bags give one-line errors naming the file: truncated or corrupted .db3 files, metadata.yaml with a key
// missing or a bad value, a missing storage file, an unknown storage identifier or a compressed bag.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <regex>

#include "rosbag2/rosbag2_testing.hpp"
#include "support/random_cases.hpp"
#include "support/temp_dir.hpp"

namespace huygens::rosbag2 {
namespace {

namespace fs = std::filesystem;

/// A copy of ROS 2's sqlite3/cdr_test bag in `tmp`, to damage.
std::string copy_of_cdr_test(const testing::TempDir& tmp, const std::string& name) {
  const std::string dir = tmp.file(name);
  fs::copy(testing::shared_bags() + "/sqlite3/cdr_test", dir);
  for (const auto& e : fs::directory_iterator(dir))
    fs::permissions(e.path(), fs::perms::owner_write, fs::perm_options::add);
  return dir;
}

Status read_status(const std::string& dir) {
  std::vector<testing::ReadMessage> read;
  return testing::read_bag(dir, &read);
}

void expect_error(const Status& s, const std::string& contains) {
  EXPECT_EQ(s.code, StatusCode::kBadInput) << contains;
  EXPECT_NE(s.message.find(contains), std::string::npos) << s.message;
  EXPECT_EQ(s.message.find('\n'), std::string::npos) << s.message;
}

TEST(MalformedBags, TruncatedDb3FilesAreErrors) {
  HUYGENS_REQUIRE_SHARED_BAGS();
  testing::TempDir tmp("rosbag2_db3_truncated");
  const std::string dir = copy_of_cdr_test(tmp, "bag"), db = dir + "/cdr_test_0.db3";
  const auto full = fs::file_size(db);  // 7 pages of 4096 bytes
  ASSERT_TRUE(read_status(dir).ok());
  for (std::uintmax_t n = full; n-- > 0;) {
    if (n % 512 != 0 && n > 64) continue;  // every 512 bytes, and each of the first 64
    fs::resize_file(db, n);
    const Status s = read_status(dir);
    ASSERT_EQ(s.code, StatusCode::kBadInput) << "cut to " << n << " bytes";
    EXPECT_NE(s.message.find(db), std::string::npos) << s.message;
  }
}

TEST(MalformedBags, CorruptedDb3FilesGiveAStatus) {
  HUYGENS_REQUIRE_SHARED_BAGS();
  testing::TempDir tmp("rosbag2_db3_corrupt");
  const std::string dir = copy_of_cdr_test(tmp, "bag"), db = dir + "/cdr_test_0.db3";
  const std::string text = testing::file_text(db);
  std::mt19937_64 rng(50);
  std::uniform_int_distribution<std::size_t> where(0, text.size() - 1);
  std::uniform_int_distribution<int> byte(0, 255);
  const int n = testing::random_case_count(200);
  for (int c = 0; c < n; ++c) {  // robustness: a Status, never a crash
    std::string bad = text;
    for (int k = 0; k < 8; ++k) bad[where(rng)] = static_cast<char>(byte(rng));
    std::ofstream(db, std::ios::binary | std::ios::trunc) << bad;
    read_status(dir);
  }
  std::ofstream(db, std::ios::binary | std::ios::trunc) << "not a database at all, but long enough to look like one";
  expect_error(read_status(dir), db);
}

TEST(MalformedBags, EveryMissingMetadataKeyIsNamed) {
  HUYGENS_REQUIRE_SHARED_BAGS();
  testing::TempDir tmp("rosbag2_metadata_keys");
  const std::string text = testing::file_text(testing::shared_bags() + "/sqlite3/cdr_test/metadata.yaml");
  BagMetadata m;
  ASSERT_TRUE(parse_metadata(text, "metadata.yaml", &m).ok());
  // Drop each "key:" line that holds a scalar (a version-7 key) and expect its name in the error.
  const std::regex line(R"(^( *)(- )?([a-z_]+): (.+)$)");
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  int dropped = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::smatch match;
    if (!std::regex_match(lines[i], match, line) || match[2].matched) continue;  // "- key:" starts a list item
    std::string cut;
    for (std::size_t j = 0; j < lines.size(); ++j)
      if (j != i) cut += lines[j] + "\n";
    const Status s = parse_metadata(cut, "metadata.yaml", &m);
    expect_error(s, "missing key");
    EXPECT_NE(s.message.find("." + match[3].str() + "'"), std::string::npos) << s.message;
    EXPECT_EQ(s.message.rfind("metadata.yaml:", 0), 0u) << s.message;
    ++dropped;
  }
  EXPECT_GE(dropped, 20);
  expect_error(parse_metadata("rosbag2_bagfile_information:\n  version: x\n", "m.yaml", &m),
               "'x' is not a valid integer");
  expect_error(parse_metadata("rosbag2_bagfile_information:\n  version: 10\n", "m.yaml", &m), "bag version 10");
  expect_error(parse_metadata("other: 1\n", "m.yaml", &m), "missing key 'rosbag2_bagfile_information'");
  expect_error(parse_metadata("a: [\n", "m.yaml", &m), "m.yaml:");
}

// Found by fuzz_rosbag2: yaml-cpp quotes the offending byte in its message ("unknown escape character: " and a NUL);
// the message must stay one printable line (docs/reliability.md, "One-line errors").
TEST(MalformedBags, ControlBytesInMetadataAreEscapedInTheMessage) {
  BagMetadata m;
  const std::string text = std::string("a: \"\\") + '\0' + "\"\n\x1b[31m: 1\n";
  const Status s = parse_metadata(text, "m.yaml", &m);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message.find("m.yaml:1:"), std::string::npos) << s.message;
  for (const char c : s.message) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << "byte " << int(c) << " in: " << s.message;
  EXPECT_NE(s.message.find("\\x00"), std::string::npos) << s.message;
}

TEST(MalformedBags, BagLevelErrorsNameTheProblem) {
  HUYGENS_REQUIRE_SHARED_BAGS();
  testing::TempDir tmp("rosbag2_bag_errors");
  auto edited = [&](const std::string& name, const std::string& from, const std::string& to) {
    const std::string dir = copy_of_cdr_test(tmp, name);
    std::string text = testing::file_text(dir + "/metadata.yaml");
    text.replace(text.find(from), from.size(), to);
    std::ofstream(dir + "/metadata.yaml", std::ios::binary | std::ios::trunc) << text;
    return dir;
  };
  expect_error(read_status(edited("id", "storage_identifier: sqlite3", "storage_identifier: cassette")),
               "storage_identifier 'cassette'");
  expect_error(read_status(edited("zip", "compression_format: \"\"", "compression_format: zstd")),
               "compressed bags are not read");
  const std::string missing = copy_of_cdr_test(tmp, "missing");
  fs::remove(missing + "/cdr_test_0.db3");
  expect_error(read_status(missing), "no such storage file");
  expect_error(read_status(tmp.file("nothing_here")), "metadata.yaml: cannot open");
  const std::string no_topics = copy_of_cdr_test(tmp, "no_topics");
  std::ofstream(no_topics + "/cdr_test_0.db3", std::ios::binary | std::ios::trunc);  // an empty database
  expect_error(read_status(no_topics), "no table 'topics'");
}

}  // namespace
}  // namespace huygens::rosbag2
