#include "io/output_directory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/checkpoint.hpp"
#include "io/file_write.hpp"
#include "io/particle_snapshot.hpp"

namespace fluidize {

namespace fs = std::filesystem;

namespace {

constexpr const char* lock_name = ".fluidize.lock";
constexpr const char* case_marker_name = ".fluidize-case";
constexpr const char* result_names[] = {"timeseries.csv", "summary.json", "checkpoint.h5", "failure_checkpoint.h5"};

bool is_run_result(const std::string& name) {
  return std::find(std::begin(result_names), std::end(result_names), name) != std::end(result_names) ||
         is_snapshot_series_file(name);
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string joined(const std::vector<std::string>& names) {
  std::string list;
  const std::size_t shown = std::min<std::size_t>(names.size(), 4);
  for (std::size_t k = 0; k < shown; ++k) list += (k ? ", " : "") + names[k];
  if (names.size() > shown) list += ", ... (" + std::to_string(names.size()) + " files)";
  return list;
}

// Whose results the directory holds: its marker, or (written before markers) its checkpoint's
// case attribute; empty when neither says.
std::string results_case(const fs::path& directory) {
  std::error_code ec;
  if (fs::exists(directory / case_marker_name, ec)) {
    std::string text = read_text(directory / case_marker_name);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    return text;
  }
  try {
    const Checkpoint ck = read_checkpoint((directory / "checkpoint.h5").string());
    const auto hash = ck.text_attributes.find("case_sha256");
    return hash == ck.text_attributes.end() ? "" : hash->second;
  } catch (const std::exception&) {
    return "";
  }
}

std::string holder_description(const OutputClaim& claim) {
  char host[256] = "unknown host";
  ::gethostname(host, sizeof host - 1);
  const std::time_t now = std::time(nullptr);
  char when[32] = "";
  std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
  std::ostringstream os;
  os << "pid " << ::getpid() << " on " << host << ", since " << when << ", case " << claim.case_path;
  return os.str();
}

}  // namespace

std::vector<std::string> run_results_in(const std::string& directory) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& item : fs::directory_iterator(directory, ec)) {
    const std::string name = item.path().filename().string();
    if (is_run_result(name)) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

namespace {

// The lock's descriptor, held; throws naming the holder when another run has it.
int take_lock(const std::string& directory, const OutputClaim& claim) {
  const std::string lock_path = (fs::path(directory) / lock_name).string();
  const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0)
    throw OutputDirectoryError("cannot write in output directory '" + directory + "': '" + lock_path +
                               "': " + system_reason(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd);
    if (error != EWOULDBLOCK) throw OutputDirectoryError("cannot lock '" + lock_path + "': " + system_reason(error));
    std::string holder = read_text(lock_path);
    while (!holder.empty() && holder.back() == '\n') holder.pop_back();
    throw OutputDirectoryError("output directory '" + directory + "' is in use by another run (" +
                               (holder.empty() ? std::string("holder unknown") : holder) +
                               "); wait for it to end or choose another -o");
  }
  const std::string holder = holder_description(claim) + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, holder.data(), holder.size(), 0) < 0) {
    // The lock holds without the description; only a refused second run's message is poorer.
  }
  return fd;
}

// Refuses results that are not this run's to continue, or deletes them with --overwrite.
void make_room(const fs::path& dir, const OutputClaim& claim) {
  const std::vector<std::string> results = run_results_in(dir.string());
  if (results.empty()) return;
  const std::string owner = results_case(dir);
  const bool same_case = !owner.empty() && owner == claim.case_sha256;
  if (claim.restart && same_case) return;
  if (!claim.overwrite) {
    if (!claim.restart)
      throw OutputDirectoryError("output directory '" + dir.string() + "' holds an earlier run's results (" +
                                 joined(results) + "); continue that run with --restart " +
                                 (dir / "checkpoint.h5").string() +
                                 ", choose another -o, or pass --overwrite to replace them");
    throw OutputDirectoryError("output directory '" + dir.string() + "' holds the results of " +
                               (owner.empty() ? std::string("an unknown case") : "another case file") + " (" +
                               joined(results) +
                               "); restart into the directory of this case's run, another -o, or pass "
                               "--overwrite to replace them");
  }
  std::error_code ec;
  for (const std::string& name : results) {
    fs::remove(dir / name, ec);
    if (ec) throw OutputDirectoryError("cannot remove '" + (dir / name).string() + "': " + ec.message());
  }
}

// The temporaries of a run killed mid-write.
void remove_temporaries(const fs::path& dir) {
  std::error_code ec;
  std::vector<fs::path> leftovers;
  for (const auto& item : fs::directory_iterator(dir, ec)) {
    const std::string name = item.path().filename().string();
    const std::string temporary_of = name.size() > 4 ? name.substr(0, name.size() - 4) : "";
    if (name == temporary_path_for(temporary_of) && (is_run_result(temporary_of) || temporary_of == case_marker_name))
      leftovers.push_back(item.path());
  }
  for (const fs::path& leftover : leftovers) fs::remove(leftover, ec);
}

}  // namespace

OutputDirectory::OutputDirectory(const OutputClaim& claim) : path_(claim.directory) {
  const fs::path dir(path_);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw OutputDirectoryError("cannot create output directory '" + path_ + "': " + ec.message());
  if (!fs::is_directory(dir, ec)) throw OutputDirectoryError("output path '" + path_ + "' is not a directory");
  lock_fd_ = take_lock(path_, claim);  // released by the destructor, or by the kernel at exit
  // A refusal must not keep the lock: no destructor runs for a constructor that throws.
  try {
    make_room(dir, claim);
    remove_temporaries(dir);
    write_file_atomically((dir / case_marker_name).string(), claim.case_sha256 + "\n");
  } catch (const OutputDirectoryError&) {
    ::close(lock_fd_);
    throw;
  } catch (const std::exception& e) {
    ::close(lock_fd_);
    throw OutputDirectoryError(std::string("cannot write in output directory: ") + e.what());
  }
}

OutputDirectory::~OutputDirectory() {
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

}  // namespace fluidize
