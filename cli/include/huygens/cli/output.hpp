#pragma once
// Output files of the CLI: never half-written (docs/design.md "Errors"). A file is written in full to a
// temporary name in its own directory, then renamed over the target, which POSIX makes atomic.
// Numbers in CSV and JSON text: format_csv_number() of huygens/model/csv.hpp (shortest round trip).
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "huygens/model/status.hpp"

namespace huygens {

/// Creates `path` and its missing parents (mkdir -p). Ok when it already exists as a directory;
/// kBadInput naming the path and the system's reason otherwise.
Status ensure_directory(const std::string& path);

/// Writes one output file, as the target asks for:
///  - `path` is "-": `contents` go to standard output (the caller prints its own messages to stderr then);
///  - `path` does not exist or is a regular file: `contents` are written to `path.tmp.<pid>` in the same directory,
///    synced, and renamed to `path` (never half-written);
///  - `path` is a symbolic link to a regular file (or a dangling link): the same, onto the link's target, so that the
///    link stays a link;
///  - `path` (or what it links to) exists and is not a regular file (a device such as /dev/null or /dev/full, a FIFO,
///    /dev/stdout): `contents` are written through to it and every write error is reported;
///  - a directory: an error.
/// On any failure the temporary file is removed, the target is left as it was, and the status (kBadInput) says
/// "PATH: cannot write: REASON".
Status write_file_atomic(const std::string& path, const std::string& contents);

/// The name under which `write_file_atomic` writes to standard output.
inline constexpr const char* kStdoutPath = "-";

/// Installs handlers for SIGINT, SIGTERM and SIGHUP that remove every temporary file the writers above have staged
/// and every directory an OutputDir created (while empty), then end the process with 128 + the signal's number
/// (130 for Ctrl-C, 143 for SIGTERM). Call once from main().
void install_output_cleanup_on_signals();

/// The files of one command's output directory, written all or none. stage() writes each file in full to
/// a temporary name in the directory (creating the directory on first use, and the subdirectory of a
/// name such as "linear/tracking.csv"), commit() renames every one onto its name. Destroyed without a successful
/// commit(), it removes its temporaries, and the directory and the directories it created while they are empty: a
/// failed command leaves nothing behind.
class OutputDir {
 public:
  explicit OutputDir(std::string dir) : dir_(std::move(dir)) {}
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// `dir/name`, where `name` will be after commit().
  std::string path(const std::string& name) const;
  /// Stages `contents` as file `name`.
  Status stage(const std::string& name, const std::string& contents);
  /// Stages file `name` written by `write` to the temporary path it is given (for libraries such as
  /// PLplot that write to a file name themselves). `write` returns its own status; a file it leaves is
  /// removed on failure.
  Status stage_with(const std::string& name, const std::function<Status(const std::string& temp_path)>& write);
  /// Marks `name` as a file this command writes on other runs but not on this one (e.g. warm_start.csv without
  /// --refine): commit() removes a file of that name left by an earlier run, so the directory holds only this run's.
  void supersede(const std::string& name) { superseded_.push_back(name); }
  /// Renames every staged file onto its name, in staging order, then removes the superseded files.
  Status commit();

 private:
  Status open();
  Status open_subdirectory(const std::string& name);  ///< creates the missing directories of `name` in dir_

  std::string dir_;
  bool opened_ = false;
  bool committed_ = false;
  std::vector<std::string> created_;  ///< directories open() and open_subdirectory() created, deepest first
  std::vector<std::pair<std::string, std::string>> staged_;  ///< (temporary, final) paths
  std::vector<std::string> superseded_;                      ///< names removed on commit()
};

}  // namespace huygens
