#pragma once
// The results of an experiment: each finished point's statistics over its pseudo-steady window
// (from its timeseries.csv), the curve's U_mf and U_mb, and the correlations beside them, written
// as DIR/results.csv (a row per point) and DIR/results.json (the extracted values), each whole.
#include <string>
#include <vector>

#include "apps/experiment_plan.hpp"
#include "kernels/analysis/fluidization_curve.hpp"

namespace fluidize {

struct PointResult {
  double velocity = 0;
  std::string branch = "points";  // "points", or a ramp's "up" or "down"
  SteadyWindow pressure;      // pressure_drop_dynamic over the window [Pa]
  SteadyWindow coordination;  // mean_coordination over the same window
  double floor_share = 0;     // the floor's and the side walls' vertical force on the particles
  double wall_share = 0;      //   over the bed's weight, window means [-]
  double bed_height = 0;      // [m]
  double bed_porosity = 0;    // [-]
};

// The bed's buoyant weight over the cross-section [Pa], which the gas carries once fluidized.
double buoyant_weight_per_area(const CaseConfig& c);

// Reads a point's timeseries.csv (the rows with the gas on). Throws std::runtime_error naming the
// file when it is missing or lacks a column.
PointResult point_result(const std::string& timeseries_path, double velocity, const ExperimentPlan& plan);
// A ramp's levels from its timeseries.csv, in the order run: the increasing branch ("up") over
// plan.velocities, then the decreasing one ("down").
std::vector<PointResult> ramp_results(const std::string& timeseries_path, const ExperimentPlan& plan);

// Writes results.csv and results.json into `directory` and returns the printed summary.
std::string write_results(const std::string& directory, const ExperimentPlan& plan,
                          const std::vector<PointResult>& points);

}  // namespace fluidize
