#pragma once
// `fluidize run`: a case from insertion to rest (or end time), with progress, guards,
// snapshots, time series, checkpoints, restart and a summary.
#include <string>

namespace fluidize {

struct RunOptions {
  std::string case_path;
  std::string output_dir;
  std::string restart_path;   // empty: a fresh run
  std::string from_path;      // a packing (another run's checkpoint) to start from; empty: pour one
  long long max_steps = -1;   // stop (with a checkpoint) once this step is reached; < 0: no limit
  bool quiet = false;         // no progress lines
  bool overwrite = false;     // an earlier run's (or another case's) results in output_dir may be replaced
};

// Returns the exit status of apps/cli_errors.hpp.
int run_case(const RunOptions& options);

}  // namespace fluidize
