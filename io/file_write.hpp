#pragma once
// Checked writes of a run's files. Every failure names the file and the system's reason (disk
// full, permission denied, ...) and leaves no temporary behind.
#include <string>
#include <string_view>

namespace fluidize {

// The system's text for an errno value.
std::string system_reason(int error_number);

// The temporary a whole-file write goes through: path + ".tmp", in the same directory so that
// the rename is atomic.
std::string temporary_path_for(const std::string& path);

// Writes `contents` to the temporary, fsyncs it (when `sync`), and renames it over `path`: a
// reader (or a crash) sees the old file or the new one, never a part. Throws
// std::runtime_error naming `path` and the reason.
void write_file_atomically(const std::string& path, std::string_view contents, bool sync = false);

// A file written by whole appends (the time series): each append is written out at once with
// write(2), and a failure throws naming the file and the reason.
class AppendFile {
 public:
  enum class Mode { truncate, append };
  AppendFile(std::string path, Mode mode);
  AppendFile(AppendFile&& other) noexcept;
  AppendFile& operator=(AppendFile&& other) noexcept;
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;
  ~AppendFile();

  void append(std::string_view text);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace fluidize
