// Output targets that are not plain new files (issue 23): `-o -`, devices, FIFOs, symbolic links, and signals while a
// command waits to write. The writer itself is tested in test_output.cpp; here the `huygens` executable end to end.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "run_huygens.hpp"

namespace huygens {
namespace {

namespace fs = std::filesystem;
using testing::run_huygens;

constexpr const char* kExcite = "excite --excitation steps --duration 1 --rate 10 --seed 3";

TEST(OutputTargets, DashWritesTheCsvToStandardOutputAndTheSummaryToStderr) {
  const testing::TempDir dir("test_output_targets");
  const testing::RunResult r = run_huygens(dir, std::string(kExcite) + " -o -");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("t,tau_left,tau_right\n", 0), 0u) << r.out;
  ASSERT_EQ(run_huygens(dir, std::string(kExcite) + " -o " + dir.file("file.csv")).exit_code, 0);
  EXPECT_EQ(r.out, dir.read("file.csv"));  // the same bytes as the file
  EXPECT_NE(r.err.find("excite: steps"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.file("-")));
}

TEST(OutputTargets, ADeviceStaysADeviceAndItsErrorIsReported) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const testing::TempDir dir("test_output_targets");
  const testing::RunResult r = run_huygens(dir, std::string(kExcite) + " -o /dev/full");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "/dev/full: cannot write: No space left on device\n");
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
  EXPECT_EQ(run_huygens(dir, std::string(kExcite) + " -o /dev/null").exit_code, 0);
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST(OutputTargets, ASymlinkKeepsPointingAtTheNewFile) {
  const testing::TempDir dir("test_output_targets");
  dir.write("real.csv", "old\n");
  fs::create_symlink(dir.file("real.csv"), dir.file("link.csv"));
  EXPECT_EQ(run_huygens(dir, std::string(kExcite) + " -o " + dir.file("link.csv")).exit_code, 0);
  EXPECT_TRUE(fs::is_symlink(dir.file("link.csv")));
  EXPECT_EQ(dir.read("real.csv").rfind("t,tau_left,tau_right\n", 0), 0u);
}

// `excite -o FIFO` with no reader blocks in open(); SIGTERM then ends it with 143 and leaves the FIFO as it was.
TEST(OutputTargets, SigtermWhileWaitingToWriteExits143) {
  const testing::TempDir dir("test_output_targets");
  const std::string fifo = dir.file("pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl(HUYGENS_EXE, HUYGENS_EXE, "excite", "--duration", "1", "--rate", "10", "-o", fifo.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // long enough to reach open(); shorter is fine too
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status) << " instead of exiting";
  EXPECT_EQ(WEXITSTATUS(status), 143);
  EXPECT_TRUE(fs::is_fifo(fifo));
}

}  // namespace
}  // namespace huygens
