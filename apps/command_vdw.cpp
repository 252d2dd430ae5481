// `fluidize vdw -o DIR`: the seed's cohesion figures (Fig. 1c potential, Fig. 7 force over
// weight) as CSV from the library's kernels (apps/vdw_figures.hpp), then the plots through
// scripts/plot-vdw.py when /usr/bin/python3 has numpy and matplotlib.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "apps/cli_errors.hpp"
#include "apps/commands.hpp"
#include "apps/python_plot.hpp"
#include "apps/vdw_figures.hpp"

namespace fluidize::cli {

int run_vdw(const VdwOptions& o) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(o.output_dir, ec);
  if (ec) {
    std::cerr << "fluidize vdw: " << o.output_dir << ": cannot create the directory: " << ec.message() << "\n";
    return exit_usage;
  }
  VdwFigureSettings s;
  s.hamaker = o.hamaker;
  s.potential_diameter = o.potential_diameter;
  const fs::path out(o.output_dir);
  const std::string potential = (out / "fig1c_potential.csv").string();
  const std::string force_weight = (out / "fig7_force_weight.csv").string();
  write_potential_csv(potential, potential_table(s));
  write_force_weight_csv(force_weight, force_weight_table(s));
  std::cout << "wrote " << potential << " (U_A vs h, face to face, d_p = " << s.potential_diameter
            << " m, A_H = " << s.hamaker << " J)\n"
            << "wrote " << force_weight << " (force at h_min = " << s.h_min << " m over m g vs d_p)" << std::endl;

  if (o.no_plot) return exit_ok;
  if (!draw_plots("plot-vdw.py", o.output_dir)) return exit_failure;
  return exit_ok;
}

}  // namespace fluidize::cli
