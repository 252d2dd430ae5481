#pragma once
// The subcommands of `fluidize`, their options, and the dispatcher that runs the chosen one
// inside a Kokkos scope.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "apps/run_driver.hpp"

namespace fluidize::cli {

struct BenchOptions {
  std::vector<double> alphas{1.0, 0.5, 2.5};
  int particles = 18000;
  double diameter = 1e-3;
  double hamaker = 0;
  double settle_time = 0.25;
  int steps = 1000;
  std::string bed_dir = "bench-beds";
  double gas_velocity = 0;          // > 0: coupled CFD-DEM steps on the seed's gas grid
  int dem_steps_per_gas_step = 50;
  int tile_y = 1;                   // the settled bed repeated along its periodic thickness
};

struct VdwOptions {
  std::string output_dir;
  double hamaker = 2.1e-21;          // [J], the seed's default
  double potential_diameter = 50e-6; // d_p of the Fig. 1c potential [m]
  bool no_plot = false;
};

struct ExperimentOptions {
  std::string file;
  std::string output_dir;
  int jobs = 1;               // points run at once
  int point = -1;             // run only this point (a Slurm array task); -1: all
  bool packing_only = false;  // pour the packing and stop
  bool collect = false;       // only rebuild the results from the finished points
  bool no_plot = false;       // no PNG figures
};

struct ForcesOptions {
  std::string case_path;
  std::string checkpoint_path;
  std::string output_path;
  std::string compare_path;  // another evaluation of the same state, or empty
  double tolerance = 1e-9;   // max |difference| / rms of the reference, forces and torques
};

struct RenderOptions {
  std::string input;           // a snapshot file or a run directory
  std::string color = "speed";
  std::string output;
  bool animate = false;
  double vmin = 0, vmax = 0;
  bool has_vmin = false, has_vmax = false;
};

struct Commands {
  CLI::App* info = nullptr;
  CLI::App* run = nullptr;
  RunOptions run_options;
  CLI::App* bench = nullptr;
  BenchOptions bench_options;
  CLI::App* vdw = nullptr;
  VdwOptions vdw_options;
  CLI::App* experiment = nullptr;
  ExperimentOptions experiment_options;
  CLI::App* render = nullptr;
  RenderOptions render_options;
  CLI::App* forces = nullptr;
  ForcesOptions forces_options;
};

void register_commands(CLI::App& app, Commands& commands);

bool is_subcommand(const CLI::App& app, const std::string& name);

// Initialises Kokkos with its own options (threads from OMP_NUM_THREADS or --kokkos-threads), runs the chosen
// subcommand and returns the process exit status.
int run_selected(CLI::App& app, Commands& commands, int& kokkos_argc, char** kokkos_argv);

int run_info();
int run_bench(const BenchOptions& options);
int run_vdw(const VdwOptions& options);
int run_experiment(const ExperimentOptions& options);
int run_render(const RenderOptions& options);
int run_forces(const ForcesOptions& options);

}  // namespace fluidize::cli
