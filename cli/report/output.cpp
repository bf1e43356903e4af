#include "huygens/cli/output.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace huygens {
namespace {

Status cannot_write(const std::string& path, const std::string& reason) {
  return Status::BadInput(path + ": cannot write: " + reason);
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
    return cannot_write(path, reason);
  }
  return Status::Ok();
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
  const std::string tmp = temp_name(path);
  const Status written = write_synced(tmp, contents, path);
  return written.ok() ? rename_onto(tmp, path) : written;
}

OutputDir::~OutputDir() {
  if (committed_) return;
  for (const auto& [tmp, final_path] : staged_) std::remove(tmp.c_str());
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
  if (status.ok()) created_.insert(created_.begin(), missing.begin(), missing.end());
  return status;
}

Status OutputDir::stage_with(const std::string& name, const std::function<Status(const std::string&)>& write) {
  if (Status status = open(); !status.ok()) return status;
  if (Status status = open_subdirectory(name); !status.ok()) return status;
  const std::string final_path = path(name);
  const std::string tmp = temp_name(final_path);
  const Status status = write(tmp);
  if (!status.ok()) {
    std::remove(tmp.c_str());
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
