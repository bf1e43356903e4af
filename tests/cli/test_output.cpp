// The atomic output writer: a file is complete or absent, never half-written, and no temporary is left.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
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

TEST(OutputDir, CommitsEveryStagedFileTogether) {
  const testing::TempDir dir("test_output");
  OutputDir out(dir.file("run"));
  ASSERT_TRUE(out.stage("a.csv", "a\n").ok());
  const auto written_by_a_library = [](const std::string& tmp) {
    std::ofstream(tmp) << "b\n";
    return Status::Ok();
  };
  ASSERT_TRUE(out.stage_with("b.png", written_by_a_library).ok());
  EXPECT_FALSE(fs::exists(dir.file("run/a.csv")));  // nothing under its name before commit()
  ASSERT_TRUE(out.commit().ok());
  EXPECT_EQ(dir.read("run/a.csv"), "a\n");
  EXPECT_EQ(dir.read("run/b.png"), "b\n");
  EXPECT_EQ(entries(dir.file("run")), 2u);
}

// A file an earlier run wrote and this one does not (warm_start.csv after a plan without --refine) is removed on
// commit, one it stages again is kept, a file of another name is untouched, and a run that fails removes nothing.
TEST(OutputDir, SupersededFilesOfAnEarlierRunGoOnCommitOnly) {
  const testing::TempDir dir("test_output");
  {
    OutputDir first(dir.file("run"));
    for (const char* name : {"trajectory.csv", "warm_start.csv", "notes.txt"})
      ASSERT_TRUE(first.stage(name, "old\n").ok());
    ASSERT_TRUE(first.commit().ok());
  }
  {
    OutputDir failed(dir.file("run"));
    failed.supersede("warm_start.csv");
    ASSERT_TRUE(failed.stage("trajectory.csv", "new\n").ok());
  }  // no commit
  EXPECT_TRUE(fs::exists(dir.file("run/warm_start.csv")));
  OutputDir second(dir.file("run"));
  second.supersede("warm_start.csv");
  second.supersede("trajectory.csv");
  ASSERT_TRUE(second.stage("trajectory.csv", "new\n").ok());
  ASSERT_TRUE(second.commit().ok());
  EXPECT_FALSE(fs::exists(dir.file("run/warm_start.csv")));
  EXPECT_EQ(dir.read("run/trajectory.csv"), "new\n");
  EXPECT_EQ(dir.read("run/notes.txt"), "old\n");
}

TEST(OutputDir, WithoutCommitLeavesNothingBehind) {
  const testing::TempDir dir("test_output");
  {
    OutputDir out(dir.file("new/nested"));
    ASSERT_TRUE(out.stage("a.csv", "a\n").ok());
    const Status failed = out.stage_with("b.png", [](const std::string& tmp) {
      std::ofstream(tmp) << "half";
      return Status::BadInput("b.png: cannot plot: test");
    });
    EXPECT_EQ(failed.message, "b.png: cannot plot: test");
  }
  EXPECT_EQ(entries(dir.path()), 0u);  // temporaries and the directories it created are gone
}

TEST(OutputDir, StagesFilesInSubdirectories) {
  const testing::TempDir dir("test_output");
  {
    OutputDir out(dir.file("run"));
    ASSERT_TRUE(out.stage("linear/a.csv", "a\n").ok());
    ASSERT_TRUE(out.stage("bang_bang/deeper/b.csv", "b\n").ok());
    ASSERT_TRUE(out.commit().ok());
  }
  EXPECT_EQ(dir.read("run/linear/a.csv"), "a\n");
  EXPECT_EQ(dir.read("run/bang_bang/deeper/b.csv"), "b\n");
  EXPECT_EQ(entries(dir.file("run/linear")), 1u);  // no temporaries
  {
    OutputDir out(dir.file("failed"));
    ASSERT_TRUE(out.stage("linear/a.csv", "a\n").ok());
    ASSERT_TRUE(out.stage("pure_pursuit/a.csv", "a\n").ok());
  }  // no commit: the subdirectories it created go too
  EXPECT_FALSE(fs::exists(dir.file("failed")));
}

TEST(OutputDir, KeepsADirectoryThatExisted) {
  const testing::TempDir dir("test_output");
  dir.write("old.txt", "keep");
  { OutputDir(dir.path().string()).stage("a.csv", "a\n"); }
  EXPECT_EQ(entries(dir.path()), 1u);
  EXPECT_EQ(dir.read("old.txt"), "keep");
}

}  // namespace
}  // namespace huygens
