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
#include "apps/vdw_figures.hpp"

#ifndef FLUIDIZE_SCRIPTS_DIR
#define FLUIDIZE_SCRIPTS_DIR "scripts"
#endif

namespace fluidize::cli {

namespace {

constexpr const char* kPython = "/usr/bin/python3";

// A path as one single-quoted shell word.
std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

bool python_can_plot() {
  const std::string probe = std::string(kPython) + " -c 'import numpy, matplotlib' >/dev/null 2>&1";
  return std::filesystem::exists(kPython) && std::system(probe.c_str()) == 0;
}

}  // namespace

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

  const std::string script = std::string(FLUIDIZE_SCRIPTS_DIR) + "/plot-vdw.py";
  const std::string command = std::string(kPython) + " " + shell_quoted(script) + " " + shell_quoted(o.output_dir);
  if (o.no_plot) return exit_ok;
  if (!fs::exists(script) || !python_can_plot()) {
    std::cout << "plots not made (needs " << kPython << " with numpy and matplotlib, and " << script
              << "); make them with:\n  " << command << "\n";
    return exit_ok;
  }
  if (std::system(command.c_str()) != 0) {
    std::cerr << "fluidize vdw: plotting failed: " << command << "\n";
    return exit_failure;
  }
  return exit_ok;
}

}  // namespace fluidize::cli
