#pragma once
// A child process for the two-process tests and bench/bench_dds.cpp (header-only): started with fork + execv, it dies
// with its parent (PR_SET_PDEATHSIG), and Stop() ends it by pid (SIGTERM, then SIGKILL after a grace time) and reaps
// it, so that no process is left behind; the destructor stops it too.
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

namespace huygens::testing {

class ChildProcess {
 public:
  ChildProcess() = default;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() { Stop(); }

  /// Starts argv[0] with the arguments argv; false when fork fails (exec failures show as exit status 127).
  bool Start(const std::vector<std::string>& argv) {
    Stop();
    // Everything the child needs is made before fork: in a process with other threads (Cyclone's), the child may
    // only make async-signal-safe calls until it execs (no allocation).
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) return false;
    if (pid == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(126);  // the parent died before prctl
      ::execv(args[0], args.data());
      ::_exit(127);
    }
    pid_ = pid;
    return true;
  }

  pid_t pid() const { return pid_; }
  bool started() const { return pid_ > 0; }

  /// Waits up to `timeout_s` for the child to exit by itself; true (and its wait status) when it did.
  bool WaitExit(double timeout_s, int* wait_status = nullptr) {
    if (pid_ <= 0) return true;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    for (;;) {
      int status = 0;
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_ || (r < 0 && errno == ECHILD)) {
        pid_ = -1;
        if (wait_status) *wait_status = status;
        return true;
      }
      if (std::chrono::steady_clock::now() >= end) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }

  /// Sends `signal` (SIGTERM by default) and reaps the child, with SIGKILL after `grace_s`. Returns the wait status.
  int Stop(int signal = SIGTERM, double grace_s = 3.0) {
    if (pid_ <= 0) return 0;
    int status = 0;
    ::kill(pid_, signal);
    if (!WaitExit(grace_s, &status)) {
      ::kill(pid_, SIGKILL);
      WaitExit(60.0, &status);
    }
    return status;
  }

  /// True when no process `pid` exists any more (after Stop: it was reaped).
  static bool gone(pid_t pid) { return ::kill(pid, 0) == -1 && errno == ESRCH; }

 private:
  pid_t pid_ = -1;
};

}  // namespace huygens::testing
