// fluidize experiment FILE -o DIR: pours each series' packing once (DIR/packing; with a grid
// DIR/series/<name>/packing), runs every velocity from it (points/u_*; or one ramp up and down,
// ramp/), several at a time with --jobs, each as a `fluidize run` of its own, and rewrites the
// series' results.csv and results.json (and with a grid DIR/campaign.csv and campaign.json) after
// every finished point. Resumable: a finished run (its .experiment-done marker) is never run
// again, an interrupted one continues from its checkpoint. DIR/slurm.sh runs the same points as a
// job array.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "apps/cli_errors.hpp"
#include "apps/commands.hpp"
#include "apps/experiment_campaign.hpp"
#include "apps/experiment_plan.hpp"
#include "apps/experiment_queue.hpp"
#include "apps/experiment_results.hpp"
#include "apps/python_plot.hpp"
#include "io/case_file.hpp"
#include "io/file_write.hpp"

namespace fluidize::cli {

namespace {

namespace fs = std::filesystem;

std::string slurm_script(const ExperimentOptions& o, std::size_t runs) {
  const std::string self = fs::canonical("/proc/self/exe").string();
  const std::string file = fs::absolute(o.file).string(), dir = fs::absolute(o.output_dir).string();
  return "#!/bin/bash\n"
         "# The experiment's points as a Slurm job array, one point per task, after the packings:\n"
         "#   pour=$(sbatch --parsable --wrap \"" + self + " experiment " + file + " -o " + dir +
         " --packing-only\")\n"
         "#   array=$(sbatch --parsable --dependency=afterok:$pour " + dir + "/slurm.sh)\n"
         "#   sbatch --dependency=afterany:$array --wrap \"" + self + " experiment " + file + " -o " + dir +
         " --collect\"\n"
         "#SBATCH --job-name=fluidize-experiment\n"
         "#SBATCH --array=0-" + std::to_string(runs - 1) + "\n"
         "#SBATCH --cpus-per-task=2\n"
         "export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-2}\n"
         "exec " + self + " experiment " + file + " -o " + dir + " --point \"$SLURM_ARRAY_TASK_ID\"\n";
}

// A series' directories inside DIR.
struct SeriesPaths {
  fs::path root, packing, points, ramp;
  std::string packing_case;  // the packing's case file
};

SeriesPaths series_paths(const fs::path& dir, const ExperimentPlan& plan) {
  const fs::path root(series_directory(dir.string(), plan));
  return {root, root / "packing", root / "points", root / "ramp",
          plan.packing_text.empty() ? plan.packing_path : (root / "packing.yaml").string()};
}

}  // namespace

int run_experiment(const ExperimentOptions& o) {
  Experiment experiment;
  try {
    experiment = read_experiment(o.file);
  } catch (const std::exception& e) {
    std::cerr << "fluidize experiment: " << e.what() << "\n";
    return exit_usage;
  }
  // The runs of every series in order (a ramp is one run): --point K and the Slurm array index them.
  std::size_t runs = 0;
  for (const ExperimentPlan& plan : experiment.series) runs += plan.ramp ? 1 : plan.velocities.size();
  if (o.point >= static_cast<int>(runs)) {
    std::cerr << "fluidize experiment: --point " << o.point << ": the experiment has " << runs << " run(s) (0 to "
              << runs - 1 << ")\n";
    return exit_usage;
  }
  const fs::path dir(o.output_dir);
  std::vector<SeriesPaths> paths;
  std::error_code ec;
  for (const ExperimentPlan& plan : experiment.series) {
    paths.push_back(series_paths(dir, plan));
    fs::create_directories(paths.back().points, ec);
    if (ec) {
      std::cerr << "fluidize experiment: cannot create '" << paths.back().points.string() << "': " << ec.message()
                << "\n";
      return exit_usage;
    }
  }
  const int jobs = std::max(1, o.jobs);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = std::getenv("OMP_NUM_THREADS") ? std::max(1, std::atoi(std::getenv("OMP_NUM_THREADS")))
                                                     : std::max(1, cores / jobs);
  // Every finished point's results, per series (the plots need to know which have any).
  std::vector<std::size_t> finished(experiment.series.size(), 0);
  auto collect = [&]() {
    std::string text;
    std::vector<CampaignRow> rows;
    for (std::size_t s = 0; s < experiment.series.size(); ++s) {
      const ExperimentPlan& plan = experiment.series[s];
      const SeriesPaths& p = paths[s];
      std::vector<PointResult> points;
      if (plan.ramp) {
        if (is_done(p.ramp)) points = ramp_results((p.ramp / "timeseries.csv").string(), plan);
      } else {
        for (double u : plan.velocities) {
          const fs::path run = p.points / point_name(u);
          if (is_done(run)) points.push_back(point_result((run / "timeseries.csv").string(), u, plan));
        }
      }
      finished[s] = points.size();
      const SeriesResult r = write_results(p.root.string(), plan, points);
      text += r.text();
      if (experiment.grid) rows.push_back(packing_measurements(p.packing.string(), r));
    }
    if (experiment.grid) text += write_campaign(dir.string(), experiment, rows);
    return text;
  };
  try {
    write_file_atomically((dir / "slurm.sh").string(), slurm_script(o, runs));
    for (std::size_t s = 0; s < experiment.series.size(); ++s)
      if (!experiment.series[s].packing_text.empty())
        write_file_atomically(paths[s].packing_case, experiment.series[s].packing_text);
    if (o.collect) {
      std::cout << collect();
      return exit_ok;
    }
  } catch (const std::exception& e) {
    std::cerr << "fluidize experiment: " << e.what() << "\n";
    return exit_failure;
  }

  // The queue: per series its packing (unless poured), then the runs that start from it.
  std::vector<RunJob> queue;
  std::size_t points_total = 0, points_skipped = 0, run_index = 0;
  for (std::size_t s = 0; s < experiment.series.size(); ++s) {
    const ExperimentPlan& plan = experiment.series[s];
    const SeriesPaths& p = paths[s];
    const std::string prefix = plan.series.empty() ? "" : plan.series + "/";
    std::vector<RunJob> series_runs;
    auto add = [&](const std::string& label, const fs::path& run_dir, const std::string& text) {
      ++points_total;
      if (is_done(run_dir)) {
        ++points_skipped;
        return;
      }
      fs::create_directories(run_dir, ec);
      const std::string case_path = (run_dir / "case.yaml").string();
      write_file_atomically(case_path, text);
      series_runs.push_back(run_job(prefix + label, run_dir, case_path, (p.packing / "checkpoint.h5").string()));
    };
    const std::size_t first_run = run_index;
    run_index += plan.ramp ? 1 : plan.velocities.size();
    if (!o.packing_only) {
      if (plan.ramp) {
        if (o.point < 0 || static_cast<std::size_t>(o.point) == first_run) add("ramp", p.ramp, ramp_case_text(plan));
      } else {
        for (std::size_t k = 0; k < plan.velocities.size(); ++k)
          if (o.point < 0 || static_cast<std::size_t>(o.point) == first_run + k)
            add(point_name(plan.velocities[k]), p.points / point_name(plan.velocities[k]),
                point_case_text(plan, plan.velocities[k]));
      }
    }
    if (series_runs.empty() && !o.packing_only) continue;  // nothing here needs the packing
    int needs = -1;
    fs::create_directories(p.packing, ec);
    if (!is_done(p.packing)) {
      RunJob pour = run_job(prefix + "packing", p.packing, p.packing_case, "");
      pour.packing = true;
      needs = static_cast<int>(queue.size());
      queue.push_back(pour);
    }
    for (RunJob& job : series_runs) {
      job.needs = needs;
      queue.push_back(job);
    }
  }
  std::cerr << "fluidize experiment: " << experiment.series.size() << " series, " << points_total << " point(s), "
            << points_skipped << " done already; running " << queue.size() << " run(s), " << jobs << " at a time, "
            << threads << " thread(s) each\n";

  const QueueOutcome outcome = run_queue(queue, jobs, threads, [&] {
    try {
      collect();
    } catch (const std::exception& e) {
      std::cerr << "fluidize experiment: " << e.what() << "\n";
    }
  });
  if (outcome.stop_signal) {
    std::cerr << "fluidize experiment: stopped; run the same command again to continue\n";
    return exit_signal_base + outcome.stop_signal;
  }
  if (!outcome.failed.empty()) {
    for (const std::string& f : outcome.failed) std::cerr << "fluidize experiment: failed: " << f << "\n";
    return exit_failure;
  }
  if (!o.packing_only) {
    try {
      std::cout << collect();
    } catch (const std::exception& e) {
      std::cerr << "fluidize experiment: " << e.what() << "\n";
      return exit_failure;
    }
    const std::string where = experiment.grid ? (dir / "campaign.csv").string() + " and each series' results.csv"
                                              : (dir / "results.csv").string() + " and " +
                                                    (dir / "results.json").string();
    std::cout << "results in " << where << "\n";
    if (!o.no_plot) {
      for (std::size_t s = 0; s < experiment.series.size(); ++s)
        if (finished[s] > 0 && !draw_plots("plot-experiment.py", paths[s].root.string())) return exit_failure;
      if (experiment.grid && !draw_plots("plot-campaign.py", dir.string())) return exit_failure;
    }
  }
  return exit_ok;
}

}  // namespace fluidize::cli
