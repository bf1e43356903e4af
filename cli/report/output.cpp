#include "huygens/cli/output.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace huygens {
namespace {

Status cannot_write(const std::string& path, const std::string& reason) {
  return Status::BadInput(path + ": cannot write: " + reason);
}

// What a signal handler removes: the temporary files staged and the directories created, each a strdup'ed path in a
// slot (nullptr: free). Only async-signal-safe calls (unlink, rmdir, _exit) touch them in the handler; the CLI is
// single-threaded, and a slot is filled before it is published through `g_used`.
constexpr std::size_t kCleanupSlots = 256;
std::array<std::atomic<char*>, kCleanupSlots> g_cleanup{};
std::array<std::atomic<bool>, kCleanupSlots> g_cleanup_is_dir{};
std::atomic<std::size_t> g_used{0};

/// Registers `path` for removal on a signal; returns its slot (kCleanupSlots when the table is full: then the path
/// is simply not cleaned up on a signal).
std::size_t register_cleanup(const std::string& path, bool is_dir) {
  for (std::size_t i = 0; i < kCleanupSlots; ++i) {
    char* expected = nullptr;
    if (g_cleanup[i].load() != nullptr) continue;
    char* copy = ::strdup(path.c_str());
    if (copy == nullptr) return kCleanupSlots;
    g_cleanup_is_dir[i].store(is_dir);
    if (g_cleanup[i].compare_exchange_strong(expected, copy)) {
      if (g_used.load() < i + 1) g_used.store(i + 1);
      return i;
    }
    std::free(copy);
  }
  return kCleanupSlots;
}

void unregister_cleanup(const std::string& path) {
  for (std::size_t i = 0; i < g_used.load(); ++i) {
    char* p = g_cleanup[i].load();
    if (p != nullptr && path == p && g_cleanup[i].compare_exchange_strong(p, nullptr)) {
      std::free(p);
      return;
    }
  }
}

extern "C" void remove_outputs_and_exit(int signal_number) {
  const std::size_t used = g_used.load();
  for (std::size_t i = 0; i < used; ++i) {  // files first
    const char* p = g_cleanup[i].load();
    if (p != nullptr && !g_cleanup_is_dir[i].load()) ::unlink(p);
  }
  // Then the directories, each only while empty; slots may be reused out of order, so a few passes remove nested
  // ones whatever their order (a failing rmdir does nothing).
  for (int pass = 0; pass < 8; ++pass) {
    for (std::size_t i = used; i-- > 0;) {
      const char* p = g_cleanup[i].load();
      if (p != nullptr && g_cleanup_is_dir[i].load()) ::rmdir(p);
    }
  }
  ::_exit(128 + signal_number);
}

/// Writes, syncs and closes `file`; returns the errno of the first failing step, 0 on success.
int write_and_close(std::FILE* file, const std::string& contents) {
  int error = 0;
  if (std::fwrite(contents.data(), 1, contents.size(), file) != contents.size()) error = errno != 0 ? errno : EIO;
  if (error == 0 && std::fflush(file) != 0) error = errno;
  if (error == 0 && ::fsync(::fileno(file)) != 0) error = errno;
  if (std::fclose(file) != 0 && error == 0) error = errno;
  return error;
}

/// Writes `contents` to `path`, synced; the status names `reported` (the final name) on failure.
Status write_synced(const std::string& path, const std::string& contents, const std::string& reported) {
  errno = 0;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) return cannot_write(reported, std::strerror(errno));
  errno = 0;
  if (const int error = write_and_close(file, contents); error != 0) {
    std::remove(path.c_str());
    return cannot_write(reported, std::strerror(error));
  }
  return Status::Ok();
}

/// Renames `tmp` onto `path`; removes `tmp` when that fails.
Status rename_onto(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(tmp.c_str());
    unregister_cleanup(tmp);
    return cannot_write(path, reason);
  }
  unregister_cleanup(tmp);
  return Status::Ok();
}

/// Writes `contents` through to an existing file that is not a regular one (a device, a FIFO, a terminal), without
/// truncating or replacing it; `file` is closed. Every error is reported, ENOSPC of /dev/full included.
Status write_through(std::FILE* file, const std::string& contents, const std::string& reported) {
  if (!file) return cannot_write(reported, std::strerror(errno));
  int error = 0;
  if (std::fwrite(contents.data(), 1, contents.size(), file) != contents.size()) error = errno != 0 ? errno : EIO;
  if (error == 0 && std::fflush(file) != 0) error = errno != 0 ? errno : EIO;
  if (file != stdout) {
    if (std::fclose(file) != 0 && error == 0) error = errno != 0 ? errno : EIO;
  }
  return error == 0 ? Status::Ok() : cannot_write(reported, std::strerror(error));
}

std::string temp_name(const std::string& path) { return path + ".tmp." + std::to_string(::getpid()); }

}  // namespace

Status ensure_directory(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return Status::Ok();
  std::filesystem::create_directories(path, ec);
  if (ec) return Status::BadInput(path + ": cannot create directory: " + ec.message());
  if (!std::filesystem::is_directory(path, ec)) return Status::BadInput(path + ": exists and is not a directory");
  return Status::Ok();
}

Status write_file_atomic(const std::string& path, const std::string& contents) {
  if (path == kStdoutPath) {
    errno = 0;
    return write_through(stdout, contents, "standard output");
  }
  if (path.empty()) return cannot_write("''", "empty file name");
  namespace fs = std::filesystem;
  std::error_code ec;
  std::string target = path;
  const fs::file_status link = fs::symlink_status(path, ec);
  if (fs::is_symlink(link)) {
    const fs::file_status followed = fs::status(path, ec);
    if (fs::exists(followed) && !fs::is_regular_file(followed) && !fs::is_directory(followed)) {
      errno = 0;
      return write_through(std::fopen(path.c_str(), "wb"), contents, path);  // e.g. /dev/stdout -> /proc/self/fd/1
    }
    // A link to a regular file, or a dangling link: replace the file the link names, keep the link.
    fs::path resolved = path;
    for (int hop = 0; fs::is_symlink(fs::symlink_status(resolved, ec)); ++hop) {
      if (hop == 40) return cannot_write(path, "too many levels of symbolic links");
      const fs::path next = fs::read_symlink(resolved, ec);
      if (ec) return cannot_write(path, ec.message());
      resolved = next.is_absolute() ? next : resolved.parent_path() / next;
    }
    target = resolved.string();
  }
  const fs::file_status st = fs::status(target, ec);
  if (fs::is_directory(st)) return cannot_write(path, "is a directory");
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    errno = 0;
    return write_through(std::fopen(target.c_str(), "wb"), contents, path);
  }
  const std::string tmp = temp_name(target);
  register_cleanup(tmp, false);
  const Status written = write_synced(tmp, contents, path);
  if (!written.ok()) {
    unregister_cleanup(tmp);
    return written;
  }
  return rename_onto(tmp, target);
}

void install_output_cleanup_on_signals() {
  struct sigaction action {};
  action.sa_handler = remove_outputs_and_exit;
  sigemptyset(&action.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &action, nullptr);
}

OutputDir::~OutputDir() {
  for (const std::string& d : created_) unregister_cleanup(d);
  if (committed_) return;
  for (const auto& [tmp, final_path] : staged_) {
    std::remove(tmp.c_str());
    unregister_cleanup(tmp);
  }
  std::error_code ignored;  // the directories this created, deepest first, each only while empty
  for (const std::string& d : created_) {
    if (!std::filesystem::is_empty(d, ignored) || !std::filesystem::remove(d, ignored)) break;
  }
}

std::string OutputDir::path(const std::string& name) const { return (std::filesystem::path(dir_) / name).string(); }

Status OutputDir::open() {
  if (opened_) return Status::Ok();
  std::error_code ec;
  std::vector<std::string> missing;  // dir_ and its ancestors that do not exist yet, deepest first
  std::filesystem::path start = std::filesystem::path(dir_).lexically_normal();
  if (!start.has_filename()) start = start.parent_path();  // "out/default/" -> "out/default"
  for (std::filesystem::path d = start; !d.empty() && !std::filesystem::exists(d, ec); d = d.parent_path()) {
    missing.push_back(d.string());
    if (d == d.parent_path()) break;
  }
  created_ = std::move(missing);
  for (auto d = created_.rbegin(); d != created_.rend(); ++d) register_cleanup(*d, true);  // outermost first
  const Status status = ensure_directory(dir_);
  opened_ = status.ok();
  return status;
}

Status OutputDir::stage(const std::string& name, const std::string& contents) {
  return stage_with(name, [&](const std::string& tmp) { return write_synced(tmp, contents, path(name)); });
}

Status OutputDir::open_subdirectory(const std::string& name) {
  const std::filesystem::path sub = std::filesystem::path(name).parent_path();
  if (sub.empty()) return Status::Ok();
  std::error_code ec;
  std::vector<std::string> missing;  // deepest first, as created_
  for (std::filesystem::path d = sub; !d.empty(); d = d.parent_path()) {
    const std::string full = path(d.string());
    if (std::filesystem::exists(full, ec)) break;
    missing.push_back(full);
  }
  const Status status = ensure_directory(path(sub.string()));
  if (status.ok()) {
    for (auto d = missing.rbegin(); d != missing.rend(); ++d) register_cleanup(*d, true);  // outermost first
    created_.insert(created_.begin(), missing.begin(), missing.end());
  }
  return status;
}

Status OutputDir::stage_with(const std::string& name, const std::function<Status(const std::string&)>& write) {
  if (Status status = open(); !status.ok()) return status;
  if (Status status = open_subdirectory(name); !status.ok()) return status;
  const std::string final_path = path(name);
  const std::string tmp = temp_name(final_path);
  register_cleanup(tmp, false);  // a library such as PLplot writes it itself
  const Status status = write(tmp);
  if (!status.ok()) {
    std::remove(tmp.c_str());
    unregister_cleanup(tmp);
    return status;
  }
  staged_.emplace_back(tmp, final_path);
  return Status::Ok();
}

Status OutputDir::commit() {
  for (const auto& [tmp, final_path] : staged_) {
    if (Status status = rename_onto(tmp, final_path); !status.ok()) return status;
  }
  committed_ = true;
  for (const std::string& name : superseded_) {
    const std::string old = path(name);
    bool staged = false;
    for (const auto& entry : staged_) staged = staged || entry.second == old;
    if (!staged) std::remove(old.c_str());  // absent is fine
  }
  return Status::Ok();
}

}  // namespace huygens
