#pragma once
// The runs of `fluidize experiment` as child `fluidize run` processes: each continued from its
// checkpoint when it has one, else started (a point from its packing), its output in run.log
// beside it; a finished one is marked (.experiment-done) and never run again. The queue runs N
// at a time, the pours first (each unblocks a series), a point once its packing is poured;
// SIGINT and SIGTERM are passed on to the running ones, which stop with their checkpoints.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace fluidize::cli {

struct RunJob {
  std::string label;
  std::filesystem::path directory;
  std::vector<std::string> args;  // of `fluidize`
  int needs = -1;                 // the queue index of the packing it starts from, -1: poured already
  bool packing = false;
};

// The run in `dir` of `case_path` (from the packing checkpoint `from` unless empty).
RunJob run_job(const std::string& label, const std::filesystem::path& dir, const std::string& case_path,
               const std::string& from);

bool is_done(const std::filesystem::path& run_dir);

struct QueueOutcome {
  std::vector<std::string> failed;  // each failed run's label and where to look
  int stop_signal = 0;              // SIGINT or SIGTERM when one stopped the queue
};

// Runs the queue, `jobs` at a time with `threads` OpenMP threads each, printing progress with an
// ETA; `on_done` after every finished run.
QueueOutcome run_queue(const std::vector<RunJob>& queue, int jobs, int threads, const std::function<void()>& on_done);

}  // namespace fluidize::cli
