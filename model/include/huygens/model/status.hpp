#pragma once
// Status: what every library function returns instead of throwing, with a one-line message naming the item and the
// value. The codes are kinds of error, nothing more: which exit status a command returns for each is the CLI's
// business (cli/commands/exit_codes.hpp holds the one map), and an algorithm's kinds of success (an exact or an
// approximate route, refined or not) are its result's termination enum.
#include <string>
#include <utility>

namespace huygens {

enum class StatusCode {
  kOk,            ///< success
  kViolation,     ///< a check found a violation (e.g. `huygens check`)
  kBadInput,      ///< bad file, flag or value
  kNoSolution,    ///< no route, infeasible request
  kNotConverged,  ///< a solver or estimator did not converge (or a controller diverged)
  kInternal,  ///< a result failed the library's own check of it (a bug): e.g. a planned trajectory the checker rejects
};

struct Status {
  StatusCode code = StatusCode::kOk;
  std::string message;  ///< one line naming the offending item and value; empty when ok

  bool ok() const { return code == StatusCode::kOk; }

  static Status Ok() { return {}; }
  static Status BadInput(std::string m) { return {StatusCode::kBadInput, std::move(m)}; }
  static Status Violation(std::string m) { return {StatusCode::kViolation, std::move(m)}; }
  static Status NoSolution(std::string m) { return {StatusCode::kNoSolution, std::move(m)}; }
  static Status NotConverged(std::string m) { return {StatusCode::kNotConverged, std::move(m)}; }
  static Status Internal(std::string m) { return {StatusCode::kInternal, std::move(m)}; }
};

}  // namespace huygens
