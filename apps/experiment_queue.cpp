#include "apps/experiment_queue.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <iostream>
#include <map>

#include "io/file_write.hpp"

extern char** environ;

namespace fluidize::cli {

namespace {

namespace fs = std::filesystem;

volatile sig_atomic_t experiment_stop = 0;
extern "C" void on_experiment_signal(int sig) { experiment_stop = sig; }

constexpr const char* done_marker = ".experiment-done";

pid_t spawn(const RunJob& job, int threads) {
  std::vector<std::string> words{"/proc/self/exe"};
  words.insert(words.end(), job.args.begin(), job.args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  const std::string log = (job.directory / "run.log").string();
  posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&files, 1, 2);
  std::vector<std::string> env_words;
  for (char** e = environ; *e; ++e)
    if (std::string(*e).rfind("OMP_NUM_THREADS=", 0) != 0) env_words.emplace_back(*e);
  env_words.push_back("OMP_NUM_THREADS=" + std::to_string(threads));
  std::vector<char*> env;
  for (std::string& w : env_words) env.push_back(w.data());
  env.push_back(nullptr);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), env.data());
  posix_spawn_file_actions_destroy(&files);
  return error == 0 ? pid : -1;
}

}  // namespace

RunJob run_job(const std::string& label, const fs::path& dir, const std::string& case_path, const std::string& from) {
  RunJob job{label, dir, {"run", case_path, "-o", dir.string(), "-q"}};
  if (fs::exists(dir / "checkpoint.h5")) {
    job.args.insert(job.args.end(), {"--restart", (dir / "checkpoint.h5").string()});
  } else {
    job.args.push_back("--overwrite");  // a start killed before its first checkpoint left partial results
    if (!from.empty()) job.args.insert(job.args.end(), {"--from", from});
  }
  return job;
}

bool is_done(const fs::path& run_dir) { return fs::exists(run_dir / done_marker); }

QueueOutcome run_queue(const std::vector<RunJob>& queue, int jobs, int threads, const std::function<void()>& on_done) {
  // Without SA_RESTART, so that a signal interrupts the wait below and is passed on to the runs.
  experiment_stop = 0;
  struct sigaction action {};
  action.sa_handler = on_experiment_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);

  QueueOutcome out;
  const auto start = std::chrono::steady_clock::now();
  std::map<pid_t, std::size_t> running;  // pid -> queue index
  enum class State { waiting, started, done, failed };
  std::vector<State> state(queue.size(), State::waiting);
  std::vector<std::size_t> start_order;
  for (bool pours : {true, false})
    for (std::size_t j = 0; j < queue.size(); ++j)
      if (queue[j].packing == pours) start_order.push_back(j);
  std::size_t completed = 0;
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  auto waiting = [&] {
    std::size_t n = 0;
    for (State s : state) n += s == State::waiting ? 1 : 0;
    return n;
  };
  while (true) {
    // Start what may start: a run once its packing is poured.
    for (const std::size_t j : start_order) {
      if (experiment_stop || static_cast<int>(running.size()) >= jobs) break;
      if (state[j] != State::waiting) continue;
      const int need = queue[j].needs;
      if (need >= 0 && state[need] == State::failed) {
        state[j] = State::failed;
        out.failed.push_back(queue[j].label + " (its packing failed)");
        continue;
      }
      if (need >= 0 && state[need] != State::done) continue;
      const pid_t pid = spawn(queue[j], threads);
      if (pid < 0) {
        state[j] = State::failed;
        out.failed.push_back(queue[j].label + " (could not start)");
      } else {
        state[j] = State::started;
        running.emplace(pid, j);
      }
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) {
        for (const auto& [child, job] : running) kill(child, SIGTERM);
        continue;
      }
      break;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t j = it->second;
    const RunJob& job = queue[j];
    running.erase(it);
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (ok) {
      write_file_atomically((job.directory / done_marker).string(), "done\n");
      state[j] = State::done;
      ++completed;
      on_done();
    } else {
      state[j] = experiment_stop ? State::waiting : State::failed;
      if (!experiment_stop) out.failed.push_back(job.label + " (see " + (job.directory / "run.log").string() + ")");
    }
    const std::size_t left = waiting();
    const double per_run = completed ? elapsed() / completed : 0;
    std::cerr << "fluidize experiment: " << job.label << (ok ? " done" : " stopped") << "; " << completed << " of "
              << queue.size() << " run(s) done, " << running.size() << " running, " << left << " left, "
              << static_cast<long long>(elapsed()) << " s";
    if (completed && (left + running.size()) > 0)
      std::cerr << ", ETA " << static_cast<long long>(per_run * (left + running.size()) / jobs) << " s";
    std::cerr << "\n";
  }
  ::signal(SIGINT, SIG_DFL);
  ::signal(SIGTERM, SIG_DFL);
  out.stop_signal = experiment_stop;
  return out;
}

}  // namespace fluidize::cli
