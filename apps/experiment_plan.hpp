#pragma once
// An experiment file: a packing, a gas case, the velocities to hold the gas at, how the points are
// judged, and optionally a grid of aspect ratios, sizes and Hamaker constants, each combination a
// series of its own (apps/experiment_grid.hpp). `fluidize experiment FILE -o DIR` pours each
// series' packing once and runs each velocity from it (docs/experiments.md):
//
//   packing: packing.yaml      # the pour, a DEM-only case (paths relative to this file)
//   gas_case: gas.yaml         # each point runs it --from the packing, at its velocity
//   velocities: [0.002, 0.004, 0.006]   # superficial gas velocities [m/s], distinct; or
//   velocities_over_umf: [0.5, 1, 2]    # multiples of a correlation's U_mf, with
//   umf_correlation: wen_yu             #   wen_yu, baeyens_geldart, ergun or paper_eq11
//   umf_porosity: 0.42                  #   the porosity ergun and paper_eq11 need
//   steady_window: 0.05        # [s]: the pseudo-steady test and statistics (docs/experiments.md)
//   bubbling_threshold: 0.02   # U_mb: std/mean of the pressure drop crossing it [-]
//   bubble_fraction_threshold: 0.02  # U_mb by the porosity field: the bubble cells' share [-]
//   weight_level: 1.0          # U_mf's plain definition: the drop reaching this share of the weight
//   protocol: points           # points: a run per velocity; ramp: one run up the velocities and
//   ramp_hold: 0.2             #   down again, each level held until steady, at most ramp_hold [s]
//                              #   (>= 2 steady windows)
//   grid: {aspect_ratios: [0.5, 1, 2.5]}   # optional: series over alpha, d and A_H
//   snapshot_interval: 0.01    # optional [s]: each point's output.snapshot_interval (pictures)
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/experiment_grid.hpp"
#include "fluid/fluidization_correlations.hpp"
#include "io/case_config.hpp"

namespace fluidize {

// A bad experiment file: what() names the file, the key and the reason (exit status 2).
class ExperimentFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws the ExperimentFileError "FILE: KEY: REASON".
[[noreturn]] void experiment_file_error(const std::string& file, const std::string& key, const std::string& reason);

// One series: a packing and its velocity points (without a grid, the experiment's only one).
struct ExperimentPlan {
  std::string path;          // the experiment file
  std::string series;        // the grid point's name; empty without a grid
  std::string packing_path;  // resolved against the file's directory
  std::string gas_case_path;
  std::string packing_text;  // with a grid: the series' packing case, written into its directory
  std::vector<double> velocities;  // [m/s], ascending
  std::string umf_correlation;     // with velocities_over_umf: the correlation they multiply
  double umf_scale = 1;            //   and its U_mf [m/s]
  double steady_window = 0;
  double bubbling_threshold = 0.02;
  double bubble_fraction_threshold = 0.02;  // U_mb by the porosity field: the bubble cells' share
  double weight_level = 1.0;
  bool ramp = false;         // protocol: ramp
  double ramp_hold = 0;      // [s] per level
  double snapshot_interval = 0;  // [s]: set in every point's case when > 0
  CaseConfig packing;        // both cases, read and checked
  CaseConfig gas_case;
};

// What the correlations (fluid/fluidization_correlations.hpp) take of a case: its first particle
// kind, its gas and gravity.
struct CorrelationInputs {
  correlations::Powder powder;
  correlations::Fluid fluid;
  double gravity = 0;       // |g| [m/s^2]
  double sphericity = 1;    // for Ergun
  double aspect_ratio = 1;  // for the paper's eq. 11
};
CorrelationInputs correlation_inputs(const CaseConfig& c);

struct Experiment {
  std::string path;
  bool grid = false;
  std::vector<ExperimentPlan> series;  // one without a grid
};

// Reads and checks the file and both cases of every series: the gas case must have a gas section
// and fit the packing (apps/packing_start.hpp), the packing none. Throws ExperimentFileError, or
// CaseFileError for a bad case.
Experiment read_experiment(const std::string& path);

// Where a series' packing, points and results lie inside DIR: DIR itself without a grid, else
// DIR/series/<name>.
std::string series_directory(const std::string& dir, const ExperimentPlan& plan);

// The gas case's text with gas.superficial_velocity set to `velocity`, gas.hold.steady_window to
// the experiment's window unless the case has a gas.hold (each point then ends once steady, at
// the latest at its end_time), and its name suffixed: written for one point. The same inputs give the same text, so a resumed point keeps its case.
std::string point_case_text(const ExperimentPlan& plan, double velocity);

// The ramp's case: the gas case with a gas.sweep up the velocities and down again, each level
// held until steady (gas.hold as for a point) and at most ramp_hold, and an end_time the sweep
// ends before.
std::string ramp_case_text(const ExperimentPlan& plan);

// The point's directory name inside DIR/points: u_0.00400 (velocity in m/s).
std::string point_name(double velocity);

}  // namespace fluidize
