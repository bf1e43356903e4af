// The one map from a library Status kind to a command's exit code (huygens/cli/exit_codes.hpp): every StatusCode to
// the code docs/cli.md documents ("Exit codes and errors").
#include <gtest/gtest.h>

#include <utility>

#include "huygens/cli/exit_codes.hpp"

namespace huygens {
namespace {

TEST(ExitCodes, EveryStatusKindHasItsDocumentedExitCode) {
  const std::pair<StatusCode, int> documented[] = {
      {StatusCode::kOk, 0},         {StatusCode::kViolation, 1},    {StatusCode::kBadInput, 2},
      {StatusCode::kNoSolution, 3}, {StatusCode::kNotConverged, 4}, {StatusCode::kInternal, 4},
  };
  for (const auto& [code, exit] : documented) {
    EXPECT_EQ(static_cast<int>(exit_code_for(code)), exit) << "StatusCode " << static_cast<int>(code);
    EXPECT_EQ(exit_code(Status{code, "x"}), exit) << "StatusCode " << static_cast<int>(code);
  }
  EXPECT_EQ(exit_code(Status::Ok()), 0);
  EXPECT_EQ(exit_code(Status::Internal("plan: the planned trajectory fails the checker")), 4);
  EXPECT_EQ(exit_code(ExitCode::kNoSolution), 3);
}

}  // namespace
}  // namespace huygens
