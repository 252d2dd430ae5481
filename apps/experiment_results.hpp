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
  double bubble_fraction = 0; // the bubble cells' share (timeseries.csv), window mean; NaN: not measured
  double gas_time = 0;        // how long the velocity was held [s]
  std::string status;         // the run's end (summary.json): steady, end_time_reached, ...; a ramp's: "ramp"
  double wall_time = 0;       // its cost: the wall seconds its runs logged, restarts summed [s]
};

// The wall seconds a run directory's run.log records, summed over its runs ("... after X s wall").
double logged_wall_time(const std::string& run_log);

// A number as the tables write it: six significant digits, the C locale.
std::string number(double v);

// The bed's buoyant weight over the cross-section [Pa], which the gas carries once fluidized.
double buoyant_weight_per_area(const CaseConfig& c);

// Reads a point's timeseries.csv (the rows with the gas on). Throws std::runtime_error naming the
// file when it is missing or lacks a column.
PointResult point_result(const std::string& timeseries_path, double velocity, const ExperimentPlan& plan);
// A ramp's levels from its timeseries.csv, in the order run: the increasing branch ("up") over
// plan.velocities, then the decreasing one ("down").
std::vector<PointResult> ramp_results(const std::string& timeseries_path, const ExperimentPlan& plan);

// What a series' points give: U_mf, U_mb by both criteria, the correlations beside them.
struct SeriesResult {
  std::string series;     // the grid point's name, empty without a grid
  int points = 0;
  double weight_per_area = 0;  // the bed's buoyant weight over the cross-section [Pa]
  double hamaker = 0;          // [J]
  CorrelationInputs inputs;    // size, density, aspect ratio, sphericity, gas
  bool ramp = false;
  MinimumFluidization umf, umf_rising;  // a ramp's U_mf comes from its decreasing branch
  MinimumBubbling umb;                  // the seed's: pressure-drop fluctuation
  MinimumBubbling umb_porosity;         // the porosity field's bubbles
  double eps_mf = 0;  // the bed's porosity at the last fixed-bed point, the correlations'
  double wen_yu = 0, ergun = 0, baeyens_geldart = 0, eq11 = 0, abrahamsen_geldart = 0;  // [m/s]
  std::string group;  // the Geldart group the correlations give
  double points_wall_time = 0;  // the finished points' logged wall seconds, summed [s]
  double index() const { return umf.found && umb.found ? umb.velocity / umf.velocity : 0.0; }
  double index_porosity_field() const {
    return umf.found && umb_porosity.found ? umb_porosity.velocity / umf.velocity : 0.0;
  }
  std::string text() const;  // the printed summary
};

SeriesResult summarize_series(const ExperimentPlan& plan, const std::vector<PointResult>& points);

// Writes results.csv and results.json into `directory`.
SeriesResult write_results(const std::string& directory, const ExperimentPlan& plan,
                           const std::vector<PointResult>& points);

}  // namespace fluidize
