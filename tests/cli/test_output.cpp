// The atomic output writer: a file is complete or absent, never half-written, and no temporary is left.
#include <gtest/gtest.h>

#include <filesystem>
#include <iterator>

#include "huygens/cli/output.hpp"
#include "support/temp_dir.hpp"

namespace huygens {
namespace {

namespace fs = std::filesystem;

/// Number of entries in directory `d` (to see that no temporary file is left).
std::size_t entries(const fs::path& d) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(d), fs::directory_iterator()));
}

TEST(Output, EnsureDirectoryCreatesParentsAndAcceptsExisting) {
  const testing::TempDir dir("test_output");
  const std::string nested = dir.file("a/b");
  EXPECT_TRUE(ensure_directory(nested).ok());
  EXPECT_TRUE(fs::is_directory(nested));
  EXPECT_TRUE(ensure_directory(nested).ok());
}

TEST(Output, EnsureDirectoryFailsOnAFile) {
  const testing::TempDir dir("test_output");
  const std::string file = dir.write("f", "x");
  const Status s = ensure_directory(file);
  EXPECT_EQ(s.code, StatusCode::kBadInput);
  EXPECT_NE(s.message.find(file), std::string::npos) << s.message;
}

TEST(Output, WritesAndReplacesWithoutTemporaries) {
  const testing::TempDir dir("test_output");
  ASSERT_TRUE(write_file_atomic(dir.file("trajectory.csv"), "first\n").ok());
  ASSERT_TRUE(write_file_atomic(dir.file("trajectory.csv"), "second\n").ok());
  EXPECT_EQ(dir.read("trajectory.csv"), "second\n");
  EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(Output, FailureNamesThePathAndLeavesNothing) {
  const testing::TempDir dir("test_output");
  const std::string path = dir.file("missing/summary.json");  // the parent does not exist
  const Status s = write_file_atomic(path, "{}");
  EXPECT_EQ(s.code, StatusCode::kBadInput);
  EXPECT_EQ(s.message, path + ": cannot write: No such file or directory");
  EXPECT_EQ(entries(dir.path()), 0u);
}

}  // namespace
}  // namespace huygens
