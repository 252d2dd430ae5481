#include "apps/commands.hpp"

#include <Kokkos_Core.hpp>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <sstream>

#include "apps/cli_errors.hpp"
#include "apps/python_plot.hpp"

namespace fluidize::cli {

void register_commands(CLI::App& app, Commands& commands) {
  commands.info = app.add_subcommand("info", "Print version, Kokkos version, backends, threads and devices");

  commands.run = app.add_subcommand("run", "Run a case: insertion, pouring, settling (see docs/case-file.md)");
  RunOptions& r = commands.run_options;
  commands.run->add_option("case", r.case_path, "Case file (YAML)")->required();
  commands.run->add_option("-o,--output", r.output_dir, "Output directory")->required();
  commands.run->add_option("--restart", r.restart_path, "Continue from this checkpoint (same case file)");
  commands.run->add_option("--from", r.from_path,
                           "Start from another run's packing (its checkpoint): the same particles, material, cohesion, "
                           "gravity and box; this case's gas and times, the clock at zero");
  commands.run->add_option("--max-steps", r.max_steps, "Stop with a checkpoint once this step is reached")
      ->check(CLI::NonNegativeNumber);
  commands.run->add_flag("-q,--quiet", r.quiet, "No progress lines");
  commands.run->add_flag("--overwrite", r.overwrite,
                         "Replace the results of an earlier run (or, with --restart, of another case) in the output directory");

  commands.bench = app.add_subcommand("bench", "Particle-steps/s on a settled dense bed per shape (threads: OMP_NUM_THREADS)");
  BenchOptions& b = commands.bench_options;
  commands.bench->add_option("--alpha", b.alphas, "Aspect ratios")->delimiter(',')->check(CLI::Range(0.1, 10.0));
  commands.bench->add_option("--particles", b.particles, "Particles in the bed")->check(CLI::Range(100, 10000000));
  commands.bench->add_option("--diameter", b.diameter, "Volume-equivalent diameter [m]")->check(CLI::Range(1e-6, 1.0));
  commands.bench->add_option("--hamaker", b.hamaker, "Hamaker constant [J] (cohesion on when > 0)")
      ->check(CLI::Range(0.0, 1e-18));
  commands.bench->add_option("--settle-time", b.settle_time, "Pouring time of a new bed [s]")->check(CLI::Range(0.0, 10.0));
  commands.bench->add_option("--steps", b.steps, "Measured steps (the last one given counts)")
      ->check(CLI::Range(1, 10000000))
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  commands.bench->add_option("--bed-dir", b.bed_dir, "Where poured beds are cached");
  commands.bench->add_option("--gas-velocity", b.gas_velocity,
                             "Superficial gas velocity [m/s]: > 0 measures coupled CFD-DEM steps (seed grid 20 x 160)")
      ->check(CLI::Range(0.0, 100.0));
  commands.bench->add_option("--tile-y", b.tile_y,
                             "Repeat the settled bed this many times along its periodic thickness (a bed of that many "
                             "times the particles, e.g. --particles 18000 --tile-y 56 for a million)")
      ->check(CLI::Range(1, 10000));
  commands.bench->add_option("--dem-steps-per-gas-step", b.dem_steps_per_gas_step, "DEM steps per gas step")
      ->check(CLI::Range(1, 10000));

  commands.experiment = app.add_subcommand(
      "experiment", "Pour a packing once, run every gas velocity from it, extract U_mf and U_mb (docs/experiments.md)");
  ExperimentOptions& x = commands.experiment_options;
  commands.experiment->add_option("file", x.file, "Experiment file (YAML)")->required();
  commands.experiment->add_option("-o,--output", x.output_dir, "Experiment directory")->required();
  commands.experiment->add_option("--jobs", x.jobs, "Points run at once")->check(CLI::Range(1, 1024));
  commands.experiment->add_option("--point", x.point, "Run only this point (0-based; a Slurm array task)")
      ->check(CLI::NonNegativeNumber);
  commands.experiment->add_flag("--packing-only", x.packing_only, "Pour the packing and stop");
  commands.experiment->add_flag("--collect", x.collect, "Only rebuild results.csv and results.json");
  commands.experiment->add_flag("--no-plot", x.no_plot, "Write the tables only");

  commands.render = app.add_subcommand(
      "render", "Draw a snapshot of a thin bed (PNG), or a run's snapshots as an animation (GIF), seen along y");
  RenderOptions& d = commands.render_options;
  commands.render->add_option("input", d.input, "A snapshot (particles_NNNNNN.h5) or a run's output directory")
      ->required()
      ->check(CLI::ExistingPath);
  commands.render->add_option("--color", d.color,
                              "speed, force_ratio (F_pf,z / m g), coordination, cluster, contact_cluster, chain, "
                              "cohesive_neighbours, or a per-particle dataset of the snapshot");
  commands.render->add_option("-o,--output", d.output, "Picture to write (default: next to the input)");
  commands.render->add_flag("--animate", d.animate, "All snapshots of a run directory as one GIF");
  commands.render->add_option("--vmin", d.vmin, "Lower end of the colour scale")->each([&d](const std::string&) {
    d.has_vmin = true;
  });
  commands.render->add_option("--vmax", d.vmax, "Upper end of the colour scale")->each([&d](const std::string&) {
    d.has_vmax = true;
  });

  commands.forces = app.add_subcommand(
      "forces", "Evaluate the forces and torques of a checkpoint's state once; compare with another build's evaluation");
  ForcesOptions& f = commands.forces_options;
  commands.forces->add_option("case", f.case_path, "Case file the checkpoint was written for")->required()->check(CLI::ExistingFile);
  commands.forces->add_option("checkpoint", f.checkpoint_path, "Checkpoint with the state")->required()->check(CLI::ExistingFile);
  commands.forces->add_option("-o,--output", f.output_path, "Checkpoint to write, its forces and torques this evaluation's")
      ->required();
  commands.forces->add_option("--compare", f.compare_path, "Another evaluation of the same state (this command's output)")
      ->check(CLI::ExistingFile);
  commands.forces->add_option("--tolerance", f.tolerance, "Largest |difference| / rms of the reference's, forces and torques")
      ->check(CLI::Range(0.0, 1.0));

  commands.vdw = app.add_subcommand("vdw", "The seed's cohesion figures (Fig. 1c, Fig. 7) as CSV and plots");
  VdwOptions& w = commands.vdw_options;
  commands.vdw->add_option("-o,--output", w.output_dir, "Output directory")->required();
  commands.vdw->add_option("--hamaker", w.hamaker, "Hamaker constant [J]")->check(CLI::Range(1e-25, 1e-18));
  commands.vdw->add_option("--potential-diameter", w.potential_diameter, "d_p of the Fig. 1c potential [m]")
      ->check(CLI::Range(1e-6, 1e-1));
  commands.vdw->add_flag("--no-plot", w.no_plot, "Write the CSV files only");
}

namespace {
std::string exact(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}
}  // namespace

int run_render(const RenderOptions& o) {
  std::vector<std::string> args{o.input, "--color", o.color};
  if (!o.output.empty()) args.insert(args.end(), {"--output", o.output});
  if (o.animate) args.push_back("--animate");
  if (o.has_vmin) args.insert(args.end(), {"--vmin", exact(o.vmin)});
  if (o.has_vmax) args.insert(args.end(), {"--vmax", exact(o.vmax)});
  return render_snapshots(args);
}

bool is_subcommand(const CLI::App& app, const std::string& name) {
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    if (sub->get_name() == name) return true;
  return false;
}

int run_selected(CLI::App& app, Commands& commands, int& kokkos_argc, char** kokkos_argv) {
  (void)app;
  // Threads stay on their cores unless the user chose otherwise (Kokkos warns when unset).
  setenv("OMP_PROC_BIND", "spread", 0);
  setenv("OMP_PLACES", "threads", 0);
  Kokkos::ScopeGuard kokkos_scope(kokkos_argc, kokkos_argv);
  try {
    if (commands.info->parsed()) return run_info();
    if (commands.run->parsed()) return run_case(commands.run_options);
    if (commands.bench->parsed()) return run_bench(commands.bench_options);
    if (commands.vdw->parsed()) return run_vdw(commands.vdw_options);
    if (commands.experiment->parsed()) return run_experiment(commands.experiment_options);
    if (commands.render->parsed()) return run_render(commands.render_options);
    if (commands.forces->parsed()) return run_forces(commands.forces_options);
  } catch (const std::exception& e) {
    std::cerr << "fluidize: error: " << e.what() << "\n";
    return exit_failure;
  }
  std::cerr << "fluidize: no subcommand given\n";
  return exit_usage;
}

}  // namespace fluidize::cli
