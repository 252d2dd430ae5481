#pragma once
// The grid of an experiment file: the aspect ratios, sizes and Hamaker constants to run, each
// combination a series of its own (its own packing, its own velocity points):
//
//   grid:
//     aspect_ratios: [0.5, 1.0, 2.5]      # particles[0].aspect_ratio
//     diameters: [25.0e-6, 50.0e-6]       # particles[0].diameter; the case's lengths scale with it
//     hamaker_constants: [0, 2.1e-21]     # material.hamaker_constant [J]
//
// A size scales every length of the case by d / d_case (the box, the insertion region, the
// rolling friction, the probe height, the inlet length scale), so a box given in particle
// diameters stays so, and the gas cells keep their size in d_p. Times and velocities are kept;
// the cohesion cut-offs too (h_min is a molecular length; cutoff_weight_fraction scales h_max).
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace fluidize {

struct GridPoint {
  bool has_aspect_ratio = false, has_diameter = false, has_hamaker = false;
  double aspect_ratio = 1, diameter = 0, hamaker = 0;
};

// The grid's points, diameters outermost, then Hamaker constants, then aspect ratios (empty
// without a grid key). Throws ExperimentFileError naming grid.<key>[k] for a bad value.
std::vector<GridPoint> read_grid(const std::string& file, const YAML::Node& grid);

// The series' name and directory inside DIR/series: e.g. alpha_2.5-d_50um-A_2.1e-21 (only the
// grid's own keys).
std::string series_name(const GridPoint& p);

// The case text with the point applied. The case must have one particle kind, given by
// diameter; with a size, no time.dt (the step follows the size). `role` names the case in
// messages ("packing" or "gas_case"). Throws ExperimentFileError.
std::string apply_grid_point(const std::string& file, const std::string& role, const std::string& case_text,
                             const GridPoint& p);

// A case file's text from its (modified) YAML, each number to 17 digits.
std::string case_yaml(const YAML::Node& c);

}  // namespace fluidize
