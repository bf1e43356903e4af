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
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  errno = 0;
  std::FILE* file = std::fopen(tmp.c_str(), "wb");
  if (!file) return cannot_write(path, std::strerror(errno));
  errno = 0;
  if (const int error = write_and_close(file, contents); error != 0) {
    const std::string reason = std::strerror(error);
    std::remove(tmp.c_str());
    return cannot_write(path, reason);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(tmp.c_str());
    return cannot_write(path, reason);
  }
  return Status::Ok();
}

}  // namespace huygens
