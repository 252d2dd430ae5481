#pragma once
// The figures of `fluidize vdw` and `fluidize experiment` are drawn by scripts/plot-*.py with the
// system's /usr/bin/python3 (numpy and matplotlib from Debian), when it has them.
#include <string>
#include <vector>

namespace fluidize::cli {

// Runs `/usr/bin/python3 scripts/SCRIPT DIR`, or, without python, numpy or matplotlib, prints the
// command that would draw them. Returns false only when the script ran and failed.
bool draw_plots(const std::string& script, const std::string& directory);

// `fluidize render`: scripts/render-snapshot.py with these arguments. Unlike the plots, a
// missing python, numpy, matplotlib or h5py is an error (message and exit status 1).
int render_snapshots(const std::vector<std::string>& arguments);

}  // namespace fluidize::cli
