#pragma once
// The size of seeded random campaigns in tests (header-only; random_paths.hpp and the identification tests).
#include <cstdlib>

namespace huygens::testing {

/// `default_count`, or HUYGENS_RANDOM_CASES when it is set to a positive integer.
inline int random_case_count(int default_count) {
  if (const char* env = std::getenv("HUYGENS_RANDOM_CASES")) {
    const long n = std::strtol(env, nullptr, 10);
    if (n > 0) return static_cast<int>(n);
  }
  return default_count;
}

}  // namespace huygens::testing
