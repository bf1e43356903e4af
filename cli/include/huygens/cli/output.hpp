#pragma once
// Output files of the CLI: never half-written (DESIGN.md "Errors"). A file is written in full to a
// temporary name in its own directory, then renamed over the target, which POSIX makes atomic.
// Numbers in CSV and JSON text: format_csv_number() of huygens/model/csv.hpp (shortest round trip).
#include <string>

#include "huygens/model/status.hpp"

namespace huygens {

/// Creates `path` and its missing parents (mkdir -p). Ok when it already exists as a directory;
/// kBadInput naming the path and the system's reason otherwise.
Status ensure_directory(const std::string& path);

/// Writes `contents` to `path.tmp.<pid>` in the same directory, flushes it, and renames it to `path`.
/// On any failure the temporary file is removed, `path` is left as it was, and the status (kBadInput)
/// says "PATH: cannot write: REASON".
Status write_file_atomic(const std::string& path, const std::string& contents);

}  // namespace huygens
