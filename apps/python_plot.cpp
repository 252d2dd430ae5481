#include "apps/python_plot.hpp"

#include <cstdlib>
#include <filesystem>
#include <iostream>

#ifndef FLUIDIZE_SCRIPTS_DIR
#define FLUIDIZE_SCRIPTS_DIR "scripts"
#endif

namespace fluidize::cli {

namespace {

constexpr const char* python = "/usr/bin/python3";

// A path as one single-quoted shell word.
std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

bool python_has(const char* modules) {
  const std::string probe = std::string(python) + " -c 'import " + modules + "' >/dev/null 2>&1";
  return std::filesystem::exists(python) && std::system(probe.c_str()) == 0;
}

}  // namespace

bool draw_plots(const std::string& script, const std::string& directory) {
  const std::string path = std::string(FLUIDIZE_SCRIPTS_DIR) + "/" + script;
  const std::string command = std::string(python) + " " + shell_quoted(path) + " " + shell_quoted(directory);
  if (!std::filesystem::exists(path) || !python_has("numpy, matplotlib")) {
    std::cout << "plots not made (needs " << python << " with numpy and matplotlib, and " << path
              << "); make them with:\n  " << command << "\n";
    return true;
  }
  if (std::system(command.c_str()) != 0) {
    std::cerr << "fluidize: plotting failed: " << command << "\n";
    return false;
  }
  return true;
}

int render_snapshots(const std::vector<std::string>& arguments) {
  const std::string path = std::string(FLUIDIZE_SCRIPTS_DIR) + "/render-snapshot.py";
  std::string command = std::string(python) + " " + shell_quoted(path);
  for (const std::string& a : arguments) command += " " + shell_quoted(a);
  if (!std::filesystem::exists(path) || !python_has("numpy, matplotlib, h5py")) {
    std::cerr << "fluidize: render needs " << python << " with numpy, matplotlib and h5py (Debian: python3-numpy "
              << "python3-matplotlib python3-h5py) and " << path << "\n";
    return 1;
  }
  const int status = std::system(command.c_str());
  return status == 0 ? 0 : 1;
}

}  // namespace fluidize::cli
