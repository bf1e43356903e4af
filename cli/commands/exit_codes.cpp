#include "huygens/cli/exit_codes.hpp"

namespace huygens {

ExitCode exit_code_for(StatusCode code) {
  switch (code) {
    case StatusCode::kOk:
      return ExitCode::kOk;
    case StatusCode::kViolation:
      return ExitCode::kViolation;
    case StatusCode::kBadInput:
      return ExitCode::kBadInput;
    case StatusCode::kNoSolution:
      return ExitCode::kNoSolution;
    case StatusCode::kNotConverged:
      return ExitCode::kNotConverged;
    case StatusCode::kInternal:  // a result that failed the library's own check: as docs/cli.md says for `plan`
      return ExitCode::kNotConverged;
  }
  return ExitCode::kNotConverged;  // not reached: every code is listed
}

}  // namespace huygens
