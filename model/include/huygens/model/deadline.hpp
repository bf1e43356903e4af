#pragma once
// One cooperative time budget for every anytime algorithm (after OMPL's PlannerTerminationCondition): the caller
// makes a Deadline, passes it down (route search, refinement, tuning, identification, the fleet and the closed
// loops), and each algorithm polls expired() at its natural checkpoints (an iteration, a cost evaluation, a block
// of rows) and says in its result whether it stopped there (the `hit_deadline` / termination fields of the results).
//
// Time is the wall clock (std::chrono::steady_clock), so a budget of 5 s means 5 s as a user waits for them. A
// deadline may also carry a cancellation flag (Ctrl-C in the CLI, KeyboardInterrupt in Python): once the flag is set,
// the deadline has expired whatever the time.
#include <atomic>
#include <chrono>
#include <limits>

namespace huygens {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  /// Never expires (unless cancelled).
  Deadline() = default;
  /// Expires `budget_s` seconds from now (infinity: never; <= 0: already expired).
  static Deadline after(double budget_s, const std::atomic<bool>* cancel = nullptr) {
    Deadline d;
    d.cancel_ = cancel;
    if (budget_s < std::numeric_limits<double>::infinity()) {
      d.finite_ = true;
      d.end_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double>(budget_s > 0.0 ? budget_s : 0.0));
    }
    return d;
  }
  /// The earlier of this and `budget_s` from now, with the same cancellation flag.
  Deadline within(double budget_s) const {
    Deadline d = after(budget_s, cancel_);
    if (finite_ && (!d.finite_ || end_ < d.end_)) {
      d.finite_ = true;
      d.end_ = end_;
    }
    return d;
  }

  /// True once the time is up or the cancellation flag is set.
  bool expired() const {
    if (cancelled()) return true;
    return finite_ && Clock::now() >= end_;
  }
  bool cancelled() const { return cancel_ != nullptr && cancel_->load(std::memory_order_relaxed); }
  /// Seconds left (infinity without a budget, 0 once expired).
  double remaining_s() const {
    if (cancelled()) return 0.0;
    if (!finite_) return std::numeric_limits<double>::infinity();
    const double left = std::chrono::duration<double>(end_ - Clock::now()).count();
    return left > 0.0 ? left : 0.0;
  }
  bool has_budget() const { return finite_; }

 private:
  bool finite_ = false;
  Clock::time_point end_{};
  const std::atomic<bool>* cancel_ = nullptr;
};

}  // namespace huygens
