#pragma once
// A run's output directory, held by one run at a time and holding one case's results.
//
// The lock is an flock on <dir>/.fluidize.lock, which the kernel releases when the process ends
// in any way (kill -9 included), so a stale lock never blocks a new run; the file names the
// holder (pid, host, start time, case) for the message a second run gets. <dir>/.fluidize-case
// holds the sha256 of the case file whose results the directory holds.
#include <stdexcept>
#include <string>
#include <vector>

namespace fluidize {

// A directory that this run may not use as asked (exit status 2: a different -o, --restart or
// --overwrite fixes it).
class OutputDirectoryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct OutputClaim {
  std::string directory;
  std::string case_sha256;  // this run's case
  std::string case_path;    // for the holder's description
  bool restart = false;     // the run continues from a checkpoint
  bool overwrite = false;   // an earlier run's or another case's results may be deleted
};

class OutputDirectory {
 public:
  // Creates the directory if needed and takes its lock. Then: a fresh run refuses a directory
  // with results in it unless `overwrite` (which deletes them); a restart refuses one with
  // another case's results unless `overwrite` (likewise), and keeps its own case's. Temporaries
  // left by a killed run are removed. Throws OutputDirectoryError naming the reason.
  explicit OutputDirectory(const OutputClaim& claim);
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;
  ~OutputDirectory();  // releases the lock

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int lock_fd_ = -1;
};

// The results a run leaves in `directory` (file names, sorted): time series, summary,
// checkpoints, snapshots and their XDMF index.
std::vector<std::string> run_results_in(const std::string& directory);

}  // namespace fluidize
