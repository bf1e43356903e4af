// The atomic output writer: a file is complete or absent, never half-written, and no temporary is left.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <thread>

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

// Issue 23: a device, FIFO or symlink given as the output must not be replaced by a rename.
TEST(Output, WritesThroughADeviceAndReportsItsErrors) {
  EXPECT_TRUE(write_file_atomic("/dev/null", "x\n").ok());
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  if (fs::exists("/dev/full")) {
    const Status s = write_file_atomic("/dev/full", std::string(1 << 16, 'x'));
    EXPECT_EQ(s.code, StatusCode::kBadInput);
    EXPECT_EQ(s.message, "/dev/full: cannot write: No space left on device");
    EXPECT_TRUE(fs::is_character_file("/dev/full"));  // still the device, not a CSV
  }
}

TEST(Output, WritesThroughAFifo) {
  const testing::TempDir dir("test_output");
  const std::string fifo = dir.file("pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] {
    std::ifstream in(fifo);
    received.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  });
  const Status s = write_file_atomic(fifo, "t,tau\n0,1\n");
  reader.join();
  EXPECT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(received, "t,tau\n0,1\n");
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(Output, ReplacesTheTargetOfASymlinkAndKeepsTheLink) {
  const testing::TempDir dir("test_output");
  dir.write("real.csv", "old\n");
  fs::create_symlink(dir.file("real.csv"), dir.file("link.csv"));
  ASSERT_TRUE(write_file_atomic(dir.file("link.csv"), "new\n").ok());
  EXPECT_TRUE(fs::is_symlink(dir.file("link.csv")));
  EXPECT_EQ(dir.read("real.csv"), "new\n");
  fs::create_symlink(dir.file("absent.csv"), dir.file("dangling.csv"));
  ASSERT_TRUE(write_file_atomic(dir.file("dangling.csv"), "made\n").ok());
  EXPECT_TRUE(fs::is_symlink(dir.file("dangling.csv")));
  EXPECT_EQ(dir.read("absent.csv"), "made\n");
  EXPECT_EQ(entries(dir.path()), 4u);  // no temporaries
}

TEST(Output, DashIsStandardOutputAndADirectoryIsAnError) {
  ::testing::internal::CaptureStdout();
  const Status s = write_file_atomic("-", "a,b\n1,2\n");
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "a,b\n1,2\n");
  EXPECT_TRUE(s.ok()) << s.message;
  const testing::TempDir dir("test_output");
  const Status d = write_file_atomic(dir.path().string(), "x");
  EXPECT_EQ(d.message, dir.path().string() + ": cannot write: is a directory");
  EXPECT_TRUE(fs::is_directory(dir.path()));
}

// Ctrl-C or SIGTERM while a command writes: the temporaries and the folders it created are removed, exit 128 + signal.
TEST(OutputDeathTest, SignalsRemoveTemporariesAndCreatedFolders) {
  const testing::TempDir dir("test_output");
  for (int sig : {SIGTERM, SIGINT}) {
    EXPECT_EXIT(
        {
          install_output_cleanup_on_signals();
          OutputDir out(dir.file("new/run"));
          if (!out.stage("linear/tracking.csv", "a\n").ok()) std::_Exit(1);
          if (!write_file_atomic(dir.file("other.csv"), "b\n").ok()) std::_Exit(1);  // committed: stays
          std::raise(sig);
          std::_Exit(2);
        },
        ::testing::ExitedWithCode(128 + sig), "");
    EXPECT_FALSE(fs::exists(dir.file("new"))) << "signal " << sig;
    EXPECT_EQ(entries(dir.path()), 1u);  // other.csv only: no .tmp.PID left
  }
}

}  // namespace
}  // namespace huygens
