// fluidize experiment FILE -o DIR: pours the packing once (DIR/packing), runs every velocity from
// it (DIR/points/u_*; or one ramp up and down, DIR/ramp), several at a time with --jobs, each as a
// `fluidize run` of its own, and
// rewrites DIR/results.csv and DIR/results.json after every finished point. Resumable: a finished
// point (its .experiment-done marker) is never run again, an interrupted one continues from its
// checkpoint. DIR/slurm.sh runs the same points as a job array.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "apps/cli_errors.hpp"
#include "apps/commands.hpp"
#include "apps/experiment_plan.hpp"
#include "apps/experiment_results.hpp"
#include "apps/python_plot.hpp"
#include "io/case_file.hpp"
#include "io/file_write.hpp"

extern char** environ;

namespace fluidize::cli {

namespace {

namespace fs = std::filesystem;

volatile sig_atomic_t experiment_stop = 0;
extern "C" void on_experiment_signal(int sig) { experiment_stop = sig; }

constexpr const char* done_marker = ".experiment-done";

bool is_done(const fs::path& run_dir) { return fs::exists(run_dir / done_marker); }

// One `fluidize run`: continued from its checkpoint when it has one, else started (from the
// packing for a point), its output in run.log beside it.
struct RunJob {
  std::string label;
  fs::path directory;
  std::vector<std::string> args;
};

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

std::string slurm_script(const ExperimentOptions& o, const ExperimentPlan& plan) {
  const std::string self = fs::canonical("/proc/self/exe").string();
  const std::string file = fs::absolute(o.file).string(), dir = fs::absolute(o.output_dir).string();
  return "#!/bin/bash\n"
         "# The experiment's points as a Slurm job array, one point per task, after the packing:\n"
         "#   pour=$(sbatch --parsable --wrap \"" + self + " experiment " + file + " -o " + dir +
         " --packing-only\")\n"
         "#   array=$(sbatch --parsable --dependency=afterok:$pour " + dir + "/slurm.sh)\n"
         "#   sbatch --dependency=afterany:$array --wrap \"" + self + " experiment " + file + " -o " + dir +
         " --collect\"\n"
         "#SBATCH --job-name=fluidize-experiment\n"
         "#SBATCH --array=0-" + std::to_string((plan.ramp ? 1 : plan.velocities.size()) - 1) + "\n"
         "#SBATCH --cpus-per-task=2\n"
         "export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-2}\n"
         "exec " + self + " experiment " + file + " -o " + dir + " --point \"$SLURM_ARRAY_TASK_ID\"\n";
}

}  // namespace

int run_experiment(const ExperimentOptions& o) {
  ExperimentPlan plan;
  try {
    plan = read_experiment(o.file);
  } catch (const std::exception& e) {
    std::cerr << "fluidize experiment: " << e.what() << "\n";
    return exit_usage;
  }
  const std::size_t runs = plan.ramp ? 1 : plan.velocities.size();  // a ramp is one run
  if (o.point >= static_cast<int>(runs)) {
    std::cerr << "fluidize experiment: --point " << o.point << ": the experiment has " << runs << " run(s) (0 to "
              << runs - 1 << ")\n";
    return exit_usage;
  }
  const fs::path dir(o.output_dir), packing_dir = dir / "packing";
  std::error_code ec;
  fs::create_directories(dir / "points", ec);
  if (ec) {
    std::cerr << "fluidize experiment: cannot create '" << (dir / "points").string() << "': " << ec.message() << "\n";
    return exit_usage;
  }
  const int jobs = std::max(1, o.jobs);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = std::getenv("OMP_NUM_THREADS") ? std::max(1, std::atoi(std::getenv("OMP_NUM_THREADS")))
                                                     : std::max(1, cores / jobs);
  std::vector<PointResult> finished;
  const fs::path ramp_dir = dir / "ramp";
  auto collect = [&]() {
    finished.clear();
    if (plan.ramp) {
      if (is_done(ramp_dir)) finished = ramp_results((ramp_dir / "timeseries.csv").string(), plan);
      return write_results(dir.string(), plan, finished);
    }
    for (double u : plan.velocities) {
      const fs::path p = dir / "points" / point_name(u);
      if (is_done(p)) finished.push_back(point_result((p / "timeseries.csv").string(), u, plan));
    }
    return write_results(dir.string(), plan, finished);
  };
  try {
    write_file_atomically((dir / "slurm.sh").string(), slurm_script(o, plan));
    if (o.collect) {
      std::cout << collect();
      return exit_ok;
    }
  } catch (const std::exception& e) {
    std::cerr << "fluidize experiment: " << e.what() << "\n";
    return exit_failure;
  }

  // Without SA_RESTART, so that a signal interrupts the wait below and is passed on to the runs.
  struct sigaction action {};
  action.sa_handler = on_experiment_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  // The queue: the packing first (alone: every point needs it), then the points.
  std::vector<RunJob> queue;
  fs::create_directories(packing_dir, ec);
  if (!is_done(packing_dir)) queue.push_back(run_job("packing", packing_dir, plan.packing_path, ""));
  const std::string packing = (packing_dir / "checkpoint.h5").string();
  std::size_t points_total = 0, points_skipped = 0;
  if (plan.ramp && !o.packing_only) {
    ++points_total;
    if (is_done(ramp_dir)) {
      ++points_skipped;
    } else {
      fs::create_directories(ramp_dir, ec);
      const std::string case_path = (ramp_dir / "case.yaml").string();
      write_file_atomically(case_path, ramp_case_text(plan));
      queue.push_back(run_job("ramp", ramp_dir, case_path, packing));
    }
  }
  for (std::size_t k = 0; k < plan.velocities.size() && !o.packing_only && !plan.ramp; ++k) {
    if (o.point >= 0 && static_cast<int>(k) != o.point) continue;
    ++points_total;
    const fs::path p = dir / "points" / point_name(plan.velocities[k]);
    if (is_done(p)) {
      ++points_skipped;
      continue;
    }
    fs::create_directories(p, ec);
    const std::string case_path = (p / "case.yaml").string();
    write_file_atomically(case_path, point_case_text(plan, plan.velocities[k]));
    queue.push_back(run_job(point_name(plan.velocities[k]), p, case_path, packing));
  }
  std::cerr << "fluidize experiment: " << points_total << " point(s), " << points_skipped
            << " done already; running " << queue.size() << " run(s), " << jobs << " at a time, " << threads
            << " thread(s) each\n";

  const auto start = std::chrono::steady_clock::now();
  std::map<pid_t, RunJob> running;
  std::vector<std::string> failed;
  std::size_t next = 0, completed = 0;
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  while (next < queue.size() || !running.empty()) {
    const bool packing_running = !running.empty() && running.begin()->second.label == "packing";
    const bool packing_pending = next < queue.size() && queue[next].label == "packing";
    while (!experiment_stop && next < queue.size() && static_cast<int>(running.size()) < jobs && !packing_running &&
           (!packing_pending || running.empty())) {
      const pid_t pid = spawn(queue[next], threads);
      if (pid < 0) {
        failed.push_back(queue[next].label + " (could not start)");
      } else {
        running.emplace(pid, queue[next]);
      }
      ++next;
      if (packing_pending) break;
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
    const RunJob job = it->second;
    running.erase(it);
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (ok) {
      write_file_atomically((job.directory / done_marker).string(), "done\n");
      ++completed;
      if (job.label != "packing") {
        try {
          collect();
        } catch (const std::exception& e) {
          std::cerr << "fluidize experiment: " << e.what() << "\n";
        }
      }
    } else if (!experiment_stop) {
      failed.push_back(job.label + " (see " + (job.directory / "run.log").string() + ")");
      if (job.label == "packing") next = queue.size();  // no point can run without it
    }
    const std::size_t left = queue.size() - next;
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
  if (experiment_stop) {
    std::cerr << "fluidize experiment: stopped; run the same command again to continue\n";
    return exit_signal_base + experiment_stop;
  }
  if (!failed.empty()) {
    for (const std::string& f : failed) std::cerr << "fluidize experiment: failed: " << f << "\n";
    return exit_failure;
  }
  if (!o.packing_only) {
    try {
      std::cout << collect();
    } catch (const std::exception& e) {
      std::cerr << "fluidize experiment: " << e.what() << "\n";
      return exit_failure;
    }
    std::cout << "results in " << (dir / "results.csv").string() << " and " << (dir / "results.json").string()
              << "\n";
    if (!o.no_plot && !finished.empty() && !draw_plots("plot-experiment.py", dir.string())) return exit_failure;
  }
  return exit_ok;
}

}  // namespace fluidize::cli
