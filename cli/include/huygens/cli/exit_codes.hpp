#pragma once
// The exit codes of every `huygens` command (docs/cli.md, "Exit codes and errors") and the one map from a library
// Status kind to them. The library's StatusCode names kinds of error; only the CLI decides what a process returns.
#include "huygens/model/status.hpp"

namespace huygens {

enum class ExitCode : int {
  kOk = 0,            ///< success
  kViolation = 1,     ///< a check found a violation (`huygens check`)
  kBadInput = 2,      ///< a file that cannot be read or parsed, a bad flag or value
  kNoSolution = 3,    ///< the request is infeasible: no route, end speeds out of reach
  kNotConverged = 4,  ///< a solver did not converge, a run diverged, or an internal check failed
};

/// kOk -> 0, kViolation -> 1, kBadInput -> 2, kNoSolution -> 3, kNotConverged and kInternal -> 4.
ExitCode exit_code_for(StatusCode code);

/// What a command returns.
inline int exit_code(ExitCode code) { return static_cast<int>(code); }
inline int exit_code(const Status& status) { return exit_code(exit_code_for(status.code)); }

}  // namespace huygens
