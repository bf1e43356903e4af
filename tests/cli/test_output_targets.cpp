// Output targets that are not plain new files (issue 23): `-o -`, devices, FIFOs, symbolic links, and signals while a
// command waits to write. The writer itself is tested in test_output.cpp; here the `huygens` executable end to end.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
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
  // Wait until the child blocks in open() on the FIFO (the kernel names that wait "wait_for_partner"), by which time
  // main() has installed its signal handlers; a fixed sleep raced with a slow start on a loaded machine.
  const std::string wchan = "/proc/" + std::to_string(pid) + "/wchan";
  bool blocked = false;
  for (int i = 0; i < 2000 && !blocked; ++i) {  // at most 20 s
    std::ifstream in(wchan);
    std::string where;
    std::getline(in, where);
    blocked = where == "wait_for_partner";
    if (!blocked) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (!blocked) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    FAIL() << "huygens excite did not reach open() on the FIFO within 20 s";
  }
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status) << " instead of exiting";
  EXPECT_EQ(WEXITSTATUS(status), 143);
  EXPECT_TRUE(fs::is_fifo(fifo));
}

}  // namespace
}  // namespace huygens
