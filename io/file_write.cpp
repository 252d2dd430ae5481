#include "io/file_write.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace fluidize {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what, int error_number) {
  throw std::runtime_error("'" + path + "': " + what + ": " + system_reason(error_number));
}

// Writes all of `bytes`, retrying short writes and interruptions; returns 0 or the errno.
int write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t written = ::write(fd, bytes.data(), bytes.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    bytes.remove_prefix(static_cast<std::size_t>(written));
  }
  return 0;
}

}  // namespace

std::string system_reason(int error_number) { return std::strerror(error_number); }

std::string temporary_path_for(const std::string& path) { return path + ".tmp"; }

void write_file_atomically(const std::string& path, std::string_view contents, bool sync) {
  const std::string temporary = temporary_path_for(path);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, "cannot create '" + temporary + "'", errno);
  int error = write_all(fd, contents);
  const char* what = "cannot write it";
  if (error == 0 && sync && ::fsync(fd) != 0) error = errno, what = "cannot sync it to disk";
  if (::close(fd) != 0 && error == 0) error = errno, what = "cannot write it";
  if (error == 0 && std::rename(temporary.c_str(), path.c_str()) != 0) error = errno, what = "cannot replace it";
  if (error != 0) {
    std::remove(temporary.c_str());
    fail(path, what, error);
  }
}

AppendFile::AppendFile(std::string path, Mode mode) : path_(std::move(path)) {
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (mode == Mode::truncate ? O_TRUNC : O_APPEND);
  fd_ = ::open(path_.c_str(), flags, 0644);
  if (fd_ < 0) fail(path_, "cannot open for writing", errno);
}

AppendFile::AppendFile(AppendFile&& other) noexcept
    : path_(std::move(other.path_)), fd_(std::exchange(other.fd_, -1)) {}

AppendFile& AppendFile::operator=(AppendFile&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

void AppendFile::append(std::string_view text) {
  if (const int error = write_all(fd_, text)) fail(path_, "cannot write", error);
}

}  // namespace fluidize
