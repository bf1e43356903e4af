// ProcessGroup (cli/run/process_group.hpp): children that exit 0, one that fails, one that hangs past the deadline,
// one that ignores SIGTERM, the launcher interrupted; after each, no process is left (by pid: reaped, and a
// grandchild killed with its process group).
#include "run/process_group.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

#include "support/temp_dir.hpp"

namespace huygens {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The child was reaped: waitpid knows it no more and no process has its pid.
bool reaped(pid_t pid) {
  int status = 0;
  return ::waitpid(pid, &status, WNOHANG) == -1 && errno == ECHILD && ::kill(pid, 0) == -1 && errno == ESRCH;
}

/// A process that is not our child (a grandchild, reparented) is gone; its new parent may take a moment to reap it.
bool gone_within(pid_t pid, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (::kill(pid, 0) == -1 && errno == ESRCH) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

ProcessSpec shell(const std::string& name, const std::string& script, const std::string& dir) {
  return {name, {"/bin/sh", "-c", script}, dir + "/" + name + ".log", false};
}

void expect_all_reaped(const ProcessGroupResult& result) {
  for (const ChildOutcome& c : result.children) EXPECT_TRUE(reaped(c.pid)) << c.describe();
}

const ChildOutcome* find(const ProcessGroupResult& result, const std::string& name) {
  for (const ChildOutcome& c : result.children)
    if (c.name == name) return &c;
  return nullptr;
}

TEST(ProcessGroup, ChildrenThatExitZeroGiveZeroAndTheirLogs) {
  testing::TempDir dir("process_group_ok");
  ProcessGroup group;
  ASSERT_TRUE(group.start(shell("a", "echo out-a; echo err-a >&2", dir.path().string())).ok());
  ASSERT_TRUE(group.start(shell("b", "sleep 0.2; echo out-b", dir.path().string())).ok());
  ProcessGroupOptions options;
  options.deadline_s = 60.0;
  const ProcessGroupResult result = group.wait(options);
  ASSERT_EQ(result.children.size(), 2u);
  EXPECT_EQ(result.exit_code(), 0) << result.message();
  EXPECT_TRUE(result.message().empty());
  EXPECT_EQ(result.children[0].name, "a");  // in the order they ended
  for (const ChildOutcome& c : result.children) EXPECT_FALSE(c.stopped) << c.describe();
  EXPECT_EQ(read_text(dir.path().string() + "/a.log"), "out-a\nerr-a\n");
  EXPECT_EQ(read_text(dir.path().string() + "/b.log"), "out-b\n");
  EXPECT_TRUE(group.running_pids().empty());
  expect_all_reaped(result);
}

TEST(ProcessGroup, AFailingChildGivesItsCodeAndStopsTheOthers) {
  testing::TempDir dir("process_group_fail");
  ProcessGroup group;
  ASSERT_TRUE(group.start(shell("sleeper", "exec sleep 60", dir.path().string())).ok());
  ASSERT_TRUE(group.start(shell("failing", "sleep 0.1; exit 3", dir.path().string())).ok());
  ProcessGroupOptions options;
  options.deadline_s = 60.0;
  const ProcessGroupResult result = group.wait(options);
  EXPECT_EQ(result.exit_code(), 3) << result.message();
  EXPECT_NE(result.message().find("failing (pid"), std::string::npos) << result.message();
  const ChildOutcome* sleeper = find(result, "sleeper");
  ASSERT_NE(sleeper, nullptr);
  EXPECT_TRUE(sleeper->stopped);
  EXPECT_EQ(sleeper->exit_code(), 128 + SIGTERM);
  EXPECT_FALSE(result.deadline_hit);
  expect_all_reaped(result);
}

TEST(ProcessGroup, AProgramThatDoesNotExistExits127) {
  testing::TempDir dir("process_group_missing");
  ProcessGroup group;
  ASSERT_TRUE(
      group.start({"missing", {dir.path().string() + "/no-such-program"}, dir.path().string() + "/missing.log", false})
          .ok());
  const ProcessGroupResult result = group.wait({});
  ASSERT_EQ(result.children.size(), 1u);
  EXPECT_EQ(result.exit_code(), 127);
  expect_all_reaped(result);
}

TEST(ProcessGroup, ALogThatCannotBeWrittenIsBadInput) {
  ProcessGroup group;
  const Status s = group.start({"x", {"/bin/true"}, "/nonexistent-dir/x.log", false});
  EXPECT_EQ(s.code, StatusCode::kBadInput);
  EXPECT_NE(s.message.find("/nonexistent-dir/x.log"), std::string::npos) << s.message;
  EXPECT_TRUE(group.running_pids().empty());
}

TEST(ProcessGroup, AChildHangingPastTheDeadlineIsStopped) {
  testing::TempDir dir("process_group_deadline");
  ProcessGroup group;
  ASSERT_TRUE(group.start(shell("hang", "exec sleep 60", dir.path().string())).ok());
  ProcessGroupOptions options;
  options.deadline_s = 0.3;
  const ProcessGroupResult result = group.wait(options);
  EXPECT_TRUE(result.deadline_hit);
  ASSERT_EQ(result.children.size(), 1u);
  EXPECT_TRUE(result.children[0].stopped);
  EXPECT_EQ(result.children[0].exit_code(), 128 + SIGTERM);
  EXPECT_EQ(result.exit_code(), 124);  // the deadline is the reason
  expect_all_reaped(result);
}

TEST(ProcessGroup, AChildIgnoringSigtermIsKilledWithItsOwnChildren) {
  testing::TempDir dir("process_group_kill");
  const std::string pid_file = dir.path().string() + "/grandchild.pid";
  ProcessGroup group;
  // The shell and its sleep ignore SIGTERM; the sleep is a grandchild of the launcher.
  ASSERT_TRUE(
      group.start(shell("stubborn", "trap '' TERM; sleep 60 & echo $! > " + pid_file + "; wait", dir.path().string()))
          .ok());
  ProcessGroupOptions options;
  options.deadline_s = 0.5;
  options.grace_s = 0.3;
  const ProcessGroupResult result = group.wait(options);
  ASSERT_EQ(result.children.size(), 1u);
  EXPECT_EQ(result.children[0].exit_code(), 128 + SIGKILL) << result.message();
  EXPECT_EQ(result.exit_code(), 124);
  expect_all_reaped(result);
  const pid_t grandchild = static_cast<pid_t>(std::stol(read_text(pid_file)));
  EXPECT_TRUE(gone_within(grandchild, 10.0)) << "grandchild " << grandchild;
}

TEST(ProcessGroup, AnEndingChildStopsTheGroup) {
  testing::TempDir dir("process_group_end");
  ProcessGroup group;
  // The other child ends cleanly on SIGTERM, as the nodes do.
  ASSERT_TRUE(group.start(shell("server", "trap 'exit 0' TERM; sleep 60 & wait", dir.path().string())).ok());
  ProcessSpec client = shell("client", "sleep 0.2", dir.path().string());
  client.ends_group = true;
  ASSERT_TRUE(group.start(client).ok());
  ProcessGroupOptions options;
  options.deadline_s = 60.0;
  const ProcessGroupResult result = group.wait(options);
  EXPECT_EQ(result.exit_code(), 0) << result.message();
  const ChildOutcome* server = find(result, "server");
  ASSERT_NE(server, nullptr);
  EXPECT_TRUE(server->stopped);
  EXPECT_FALSE(result.deadline_hit);
  expect_all_reaped(result);
}

TEST(ProcessGroup, AChildStoppedWhenAnotherEndsMustEndCleanly) {
  testing::TempDir dir("process_group_end_unclean");
  ProcessGroup group;
  ASSERT_TRUE(group.start(shell("server", "exec sleep 60", dir.path().string())).ok());  // dies of the SIGTERM
  ProcessSpec client = shell("client", "sleep 0.2", dir.path().string());
  client.ends_group = true;
  ASSERT_TRUE(group.start(client).ok());
  const ProcessGroupResult result = group.wait({});
  EXPECT_EQ(result.exit_code(), 128 + SIGTERM) << result.message();
  EXPECT_NE(result.message().find("server (pid"), std::string::npos) << result.message();
  expect_all_reaped(result);
}

TEST(ProcessGroup, AnInterruptedLauncherStopsEveryChild) {
  testing::TempDir dir("process_group_interrupt");
  ProcessGroup group;
  ASSERT_TRUE(group.start(shell("a", "exec sleep 60", dir.path().string())).ok());
  ASSERT_TRUE(group.start(shell("b", "trap 'exit 0' TERM; sleep 60 & wait", dir.path().string())).ok());
  std::thread interrupter([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    ::kill(::getpid(), SIGINT);  // the handler wait() installed notes it
  });
  ProcessGroupOptions options;
  options.deadline_s = 60.0;
  const ProcessGroupResult result = group.wait(options);
  interrupter.join();
  EXPECT_EQ(result.interrupt_signal, SIGINT);
  EXPECT_FALSE(result.deadline_hit);
  ASSERT_EQ(result.children.size(), 2u);
  for (const ChildOutcome& c : result.children) EXPECT_TRUE(c.stopped) << c.describe();
  EXPECT_EQ(find(result, "b")->exit_code(), 0);
  EXPECT_EQ(find(result, "a")->exit_code(), 128 + SIGTERM);
  EXPECT_EQ(result.exit_code(), 128 + SIGINT);  // the interrupt is the reason, not what stopping did to a
  EXPECT_EQ(result.message(), "interrupted by signal " + std::to_string(SIGINT));
  expect_all_reaped(result);
}

TEST(ProcessGroup, OptionsAreChecked) {
  std::string why;
  EXPECT_TRUE(ProcessGroupOptions{}.IsValid(&why));
  ProcessGroupOptions o;
  o.grace_s = 0.0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("grace"), std::string::npos);
  o = {};
  o.deadline_s = -1.0;
  EXPECT_FALSE(o.IsValid(&why));
}

}  // namespace
}  // namespace huygens
