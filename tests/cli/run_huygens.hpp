#pragma once
// Runs the `huygens` executable (HUYGENS_EXE, set for test_cli by tests/CMakeLists.txt) with stdout and
// stderr captured in files of a scratch directory. Header-only; shared by the end-to-end CLI tests.
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "support/temp_dir.hpp"

namespace huygens::testing {

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// `huygens ARGS`, its output kept in `dir` (out.txt, err.txt).
inline RunResult run_huygens(const TempDir& dir, const std::string& args) {
  const std::string cmd =
      std::string(HUYGENS_EXE) + " " + args + " >" + dir.file("out.txt") + " 2>" + dir.file("err.txt");
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, dir.read("out.txt"), dir.read("err.txt")};
}

/// Path of a bundled scenario, e.g. example("default.yaml").
inline std::string example(const std::string& name) { return std::string(HUYGENS_SOURCE_DIR) + "/examples/" + name; }

/// Number of lines of `text` (each ending in '\n').
inline int line_count(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

}  // namespace huygens::testing
