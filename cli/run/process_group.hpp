#pragma once
// Process supervision for the `launch` commands (docs/ros2.md "launch"): a group of child processes started with
// fork + execv, each in a process group of its own (so that a signal reaches its children too) with its stdout and
// stderr in a log file, dying with the launcher (PR_SET_PDEATHSIG). wait() waits for all of them under an overall
// deadline; SIGINT, SIGTERM or SIGHUP to the launcher while it waits, the deadline, a child that fails, or the end of
// a child marked `ends_group` stop the others: SIGTERM to each child's process group, SIGKILL after a grace time. Every
// child is reaped by its pid, and its process group is killed once it is reaped, so no process is left.
#include <signal.h>
#include <sys/types.h>

#include <atomic>
#include <string>
#include <vector>

#include "huygens/model/status.hpp"

namespace huygens {

/// While one lives, SIGINT, SIGTERM and SIGHUP are noted instead of ending the process; the previous handlers (the
/// output cleanup's, huygens/cli/output.hpp) come back when it is destroyed. The launcher's wait and the nodes' loops.
class ScopedInterruptHandlers {
 public:
  ScopedInterruptHandlers();
  ~ScopedInterruptHandlers();
  ScopedInterruptHandlers(const ScopedInterruptHandlers&) = delete;
  ScopedInterruptHandlers& operator=(const ScopedInterruptHandlers&) = delete;

  /// The last signal noted since the (latest) construction, 0 when none.
  static int signal_number();
  /// Set once a signal is noted: a Deadline's cancellation flag (huygens/model/deadline.hpp).
  static const std::atomic<bool>* flag();

 private:
  static constexpr int kCount = 3;
  struct sigaction previous_[kCount] {};
};

/// One child: what it runs and where its output goes.
struct ProcessSpec {
  std::string name;               ///< for messages ("robot", "track")
  std::vector<std::string> argv;  ///< argv[0] is the program's path (execv: no PATH search)
  std::string log_path;           ///< stdout and stderr of the child, created or truncated
  bool ends_group = false;        ///< when this child exits (with any status) the others are stopped
};

struct ProcessGroupOptions {
  double deadline_s = 0.0;      ///< wall time from wait() after which every child still running is stopped; 0: none
  double grace_s = 3.0;         ///< between SIGTERM and SIGKILL [s], > 0
  double poll_s = 0.005;        ///< period of the wait loop's waitpid(WNOHANG) [s], > 0
  bool stop_on_failure = true;  ///< a child that exits non-zero stops the others

  bool IsValid(std::string* error) const;
};

/// How one child ended.
struct ChildOutcome {
  std::string name;
  pid_t pid = -1;
  int wait_status = 0;   ///< as waitpid returns it
  bool stopped = false;  ///< the group signalled it (deadline, interrupt, a failed or ending child)

  /// The exit code a shell would show: the child's own, or 128 + the signal that ended it.
  int exit_code() const;
  /// "robot (pid 123): exit 0", "track (pid 124): killed by signal 9 (stopped)".
  std::string describe() const;
};

struct ProcessGroupResult {
  std::vector<ChildOutcome> children;  ///< in the order they ended
  bool deadline_hit = false;           ///< the deadline stopped a child still running
  int interrupt_signal = 0;            ///< the signal that interrupted the launcher, 0 when none

  /// Why the group failed, in this order: the first child (in the order they ended) that exited non-zero by itself
  /// (not stopped by the group): its code; else 128 + interrupt_signal when the launcher was interrupted; else 124
  /// (as timeout(1)) when the deadline hit; else the first child stopped (when another ended) that did not exit 0:
  /// its code; else 0.
  int exit_code() const;
  /// That reason in words: the child's describe(), "interrupted by signal 2", ...; empty when exit_code() is 0.
  std::string message() const;
  /// The child exit_code() names, if any (null for an interrupt or the deadline).
  const ChildOutcome* first_failure() const;
};

/// The children started and not reaped yet. The destructor stops and reaps any (SIGKILL at once).
class ProcessGroup {
 public:
  ProcessGroup() = default;
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;
  ~ProcessGroup();

  /// Opens the log, forks and execs. kBadInput naming the log or the system's reason when it cannot start (a
  /// program that does not exist shows as its exit code 127).
  Status start(const ProcessSpec& spec);
  /// Waits for every started child as the options say (SIGINT/SIGTERM/SIGHUP handled only during the call; the
  /// previous handlers are restored). Every child is reaped on return.
  ProcessGroupResult wait(const ProcessGroupOptions& options);

  /// The pids of the children started and not reaped yet.
  std::vector<pid_t> running_pids() const;

 private:
  struct Child {
    ProcessSpec spec;
    pid_t pid = -1;
    bool signalled = false;
  };
  /// SIGTERM to every running child's group (once), then SIGKILL to those alive after `grace_s`; reaps them into
  /// `result`.
  void stop_all(double grace_s, double poll_s, ProcessGroupResult* result);
  /// waitpid(WNOHANG) on each running child; moves those that ended into `result`, returns how many did.
  int reap_ended(ProcessGroupResult* result, bool* group_ending);

  std::vector<Child> children_;  ///< running
};

}  // namespace huygens
