#pragma once
// Status: what every library function returns instead of throwing (see docs/design.md).
// The codes are the toolkit's exit codes, so the CLI maps a status to its exit status directly.
#include <string>
#include <utility>

namespace huygens {

enum class StatusCode : int {
  kOk = 0,            ///< success
  kViolation = 1,     ///< a check found a violation (e.g. `huygens check`)
  kBadInput = 2,      ///< bad file, flag or value
  kNoSolution = 3,    ///< no route, infeasible request
  kNotConverged = 4,  ///< a solver or estimator did not converge (or a controller diverged)
};

struct Status {
  StatusCode code = StatusCode::kOk;
  std::string message;  ///< one line naming the offending item and value; empty when ok

  bool ok() const { return code == StatusCode::kOk; }
  int exit_code() const { return static_cast<int>(code); }

  static Status Ok() { return {}; }
  static Status BadInput(std::string m) { return {StatusCode::kBadInput, std::move(m)}; }
  static Status Violation(std::string m) { return {StatusCode::kViolation, std::move(m)}; }
  static Status NoSolution(std::string m) { return {StatusCode::kNoSolution, std::move(m)}; }
  static Status NotConverged(std::string m) { return {StatusCode::kNotConverged, std::move(m)}; }
};

}  // namespace huygens
