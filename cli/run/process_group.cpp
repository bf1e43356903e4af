// Process supervision of the `launch` commands (process_group.hpp).
#include "run/process_group.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>

#include "huygens/model/csv.hpp"

namespace huygens {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kExitTimeout = 124;  // as timeout(1): the deadline stopped the group
constexpr int kInterruptSignals[] = {SIGINT, SIGTERM, SIGHUP};
static_assert(sizeof(kInterruptSignals) / sizeof(kInterruptSignals[0]) == 3, "ScopedInterruptHandlers::kCount");

std::atomic<int> g_interrupt_signal{0};
std::atomic<bool> g_interrupted{false};

extern "C" void note_interrupt(int signal_number) {
  g_interrupt_signal.store(signal_number);
  g_interrupted.store(true);
}

/// Kills whatever is left in a reaped child's process group (its own children).
void kill_leftovers(pid_t pgid) { ::kill(-pgid, SIGKILL); }

std::string system_reason() { return std::strerror(errno); }

}  // namespace

ScopedInterruptHandlers::ScopedInterruptHandlers() {
  g_interrupt_signal.store(0);
  g_interrupted.store(false);
  struct sigaction action {};
  action.sa_handler = note_interrupt;
  sigemptyset(&action.sa_mask);
  for (int i = 0; i < kCount; ++i) ::sigaction(kInterruptSignals[i], &action, &previous_[i]);
}

ScopedInterruptHandlers::~ScopedInterruptHandlers() {
  for (int i = 0; i < kCount; ++i) ::sigaction(kInterruptSignals[i], &previous_[i], nullptr);
}

int ScopedInterruptHandlers::signal_number() { return g_interrupt_signal.load(); }

const std::atomic<bool>* ScopedInterruptHandlers::flag() { return &g_interrupted; }

bool ProcessGroupOptions::IsValid(std::string* error) const {
  const auto fail = [error](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!(std::isfinite(deadline_s) && deadline_s >= 0.0))
    return fail("deadline " + format_csv_number(deadline_s) + " s must be >= 0");
  if (!(std::isfinite(grace_s) && grace_s > 0.0))
    return fail("grace time " + format_csv_number(grace_s) + " s must be positive");
  if (!(std::isfinite(poll_s) && poll_s > 0.0))
    return fail("poll period " + format_csv_number(poll_s) + " s must be positive");
  return true;
}

int ChildOutcome::exit_code() const {
  if (WIFEXITED(wait_status)) return WEXITSTATUS(wait_status);
  if (WIFSIGNALED(wait_status)) return 128 + WTERMSIG(wait_status);
  return 1;  // stopped or continued: waitpid without WUNTRACED does not report these
}

std::string ChildOutcome::describe() const {
  std::string text = name + " (pid " + std::to_string(pid) + "): ";
  if (WIFSIGNALED(wait_status)) {
    text += "killed by signal " + std::to_string(WTERMSIG(wait_status));
  } else {
    text += "exit " + std::to_string(exit_code());
  }
  return stopped ? text + " (stopped)" : text;
}

const ChildOutcome* ProcessGroupResult::first_failure() const {
  for (const ChildOutcome& c : children) {  // a child that failed by itself is the cause
    if (c.exit_code() != 0 && !c.stopped) return &c;
  }
  if (interrupt_signal != 0 || deadline_hit) return nullptr;  // the group's own reason comes next
  for (const ChildOutcome& c : children) {                    // stopped when another ended, and did not end cleanly
    if (c.exit_code() != 0) return &c;
  }
  return nullptr;
}

int ProcessGroupResult::exit_code() const {
  const ChildOutcome* failed = first_failure();
  if (failed && !failed->stopped) return failed->exit_code();
  if (interrupt_signal != 0) return 128 + interrupt_signal;
  if (deadline_hit) return kExitTimeout;
  return failed ? failed->exit_code() : 0;
}

std::string ProcessGroupResult::message() const {
  const ChildOutcome* failed = first_failure();
  if (failed && !failed->stopped) return failed->describe();
  if (interrupt_signal != 0) return "interrupted by signal " + std::to_string(interrupt_signal);
  if (deadline_hit) return "the deadline stopped the processes";
  return failed ? failed->describe() : "";
}

ProcessGroup::~ProcessGroup() {
  ProcessGroupResult ignored;
  stop_all(0.0, 0.005, &ignored);
}

Status ProcessGroup::start(const ProcessSpec& spec) {
  if (spec.argv.empty()) return Status::BadInput(spec.name + ": no program to start");
  // Everything the child needs is made before fork: the launcher may have other threads (Cyclone's), so the child
  // makes only async-signal-safe calls until it execs.
  std::vector<char*> args;
  for (const std::string& a : spec.argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int log = ::open(spec.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log < 0) return Status::BadInput(spec.log_path + ": cannot write: " + system_reason());
  const int null_in = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(126);  // the launcher died before prctl
    if (null_in >= 0) ::dup2(null_in, STDIN_FILENO);
    ::dup2(log, STDOUT_FILENO);
    ::dup2(log, STDERR_FILENO);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  const std::string reason = pid < 0 ? system_reason() : "";
  ::close(log);
  if (null_in >= 0) ::close(null_in);
  if (pid < 0) return Status::BadInput(spec.name + ": cannot start " + spec.argv[0] + ": " + reason);
  ::setpgid(pid, pid);  // also here, so that no signal to the group can come before the child's own call
  children_.push_back({spec, pid, false});
  return Status::Ok();
}

std::vector<pid_t> ProcessGroup::running_pids() const {
  std::vector<pid_t> pids;
  for (const Child& c : children_) pids.push_back(c.pid);
  return pids;
}

int ProcessGroup::reap_ended(ProcessGroupResult* result, bool* group_ending) {
  int ended = 0;
  for (auto it = children_.begin(); it != children_.end();) {
    int status = 0;
    const pid_t r = ::waitpid(it->pid, &status, WNOHANG);
    if (r == 0 || (r < 0 && errno == EINTR)) {
      ++it;
      continue;
    }
    // r == pid, or ECHILD (someone else reaped it: there is no status to report, count it as failed)
    ChildOutcome outcome{it->spec.name, it->pid, r == it->pid ? status : (1 << 8), it->signalled};
    kill_leftovers(it->pid);
    if (group_ending && it->spec.ends_group) *group_ending = true;
    result->children.push_back(outcome);
    it = children_.erase(it);
    ++ended;
  }
  return ended;
}

void ProcessGroup::stop_all(double grace_s, double poll_s, ProcessGroupResult* result) {
  for (Child& c : children_) {
    if (!c.signalled) ::kill(-c.pid, SIGTERM);
    c.signalled = true;
  }
  const auto end = Clock::now() + std::chrono::duration<double>(grace_s);
  while (!children_.empty() && Clock::now() < end) {
    reap_ended(result, nullptr);
    if (!children_.empty()) std::this_thread::sleep_for(std::chrono::duration<double>(poll_s));
  }
  for (Child& c : children_) ::kill(-c.pid, SIGKILL);
  for (Child& c : children_) {
    int status = 0;
    pid_t r;
    do {
      r = ::waitpid(c.pid, &status, 0);
    } while (r < 0 && errno == EINTR);
    kill_leftovers(c.pid);
    result->children.push_back({c.spec.name, c.pid, r == c.pid ? status : (1 << 8), true});
  }
  children_.clear();
}

ProcessGroupResult ProcessGroup::wait(const ProcessGroupOptions& options) {
  ProcessGroupResult result;
  const ScopedInterruptHandlers handlers;
  const bool has_deadline = options.deadline_s > 0.0;
  const auto deadline = Clock::now() + std::chrono::duration<double>(options.deadline_s);
  while (!children_.empty()) {
    bool group_ending = false;
    const std::size_t before = result.children.size();
    reap_ended(&result, &group_ending);
    bool failed = false;
    for (std::size_t i = before; i < result.children.size(); ++i) failed |= result.children[i].exit_code() != 0;
    if (children_.empty()) break;
    if (const int sig = ScopedInterruptHandlers::signal_number(); sig != 0) {
      result.interrupt_signal = sig;
      break;
    }
    if (has_deadline && Clock::now() >= deadline) {
      result.deadline_hit = true;
      break;
    }
    if (group_ending || (failed && options.stop_on_failure)) break;
    std::this_thread::sleep_for(std::chrono::duration<double>(options.poll_s));
  }
  stop_all(options.grace_s, options.poll_s, &result);
  return result;
}

}  // namespace huygens
