#pragma once
// What a fluidization experiment extracts from its runs, each a gas velocity held on one
// packing: the pseudo-steady window of a run's time series, and from the points of a
// pressure-drop curve the minimum fluidization velocity U_mf and the minimum bubbling velocity
// U_mb; and the fit of the power law U_mf = (rho_p - rho_g) g eps^a alpha^b d^c / (K (1 - eps) mu)
// to an experiment's own U_mf values. Host code on exported series; the definitions are in
// docs/experiments.md.
#include <cmath>
#include <string>
#include <vector>

namespace fluidize {

// The pseudo-steady state of one series (the pressure drop, the mean particle speed, the mean
// coordination number): the last 2 x `window` seconds of it, split into two successive windows,
// each into `batches` batches. Steady when the windows' means agree within `z` of their
// batch-means standard errors combined, |m1 - m2| <= z sqrt(se1^2 + se2^2) (batch means, so that
// correlated samples do not shrink the error), or within `absolute_tolerance`. Each batch needs
// four samples or more, else the window is not judged (not steady, note says so).
struct SteadyCriterion {
  double window = 0;              // [s]
  int batches = 5;
  double z = 2;
  double absolute_tolerance = 0;  // |m1 - m2| this small passes whatever the errors
};

struct SteadyWindow {
  bool steady = false;
  std::string note;            // why it was not judged (too short a series, too few samples), or empty
  double begin = 0, end = 0;   // the last window [s] (from the series' start if shorter): the
                               // statistics below are over it, judged or not
  double mean = 0, standard_deviation = 0;
  double earlier_mean = 0;     // the first window's mean
  double difference_bound = 0; // z sqrt(se1^2 + se2^2)
  int samples = 0;
};

// t must increase; samples of equal spacing are not required.
SteadyWindow steady_window(const std::vector<double>& t, const std::vector<double>& x, const SteadyCriterion& c);

// One velocity point of a pressure-drop curve, its statistics over its steady window.
struct CurvePoint {
  double velocity = 0;                 // superficial gas velocity U [m/s]
  double pressure_drop = 0;            // mean over the window [Pa]
  double pressure_drop_deviation = 0;  // standard deviation over the window [Pa]
};

// The normalised fluctuation of a point: the drop's standard deviation over its mean (0 for no drop).
inline double relative_fluctuation(const CurvePoint& p) {
  return p.pressure_drop != 0 ? p.pressure_drop_deviation / std::abs(p.pressure_drop) : 0;
}

// U_mf from the curve, the pressure drop normalised by the weight per area W the gas should
// carry. The fit: the fixed-bed branch y = a U + b U^2 (b = 0 with fewer than three points) on the
// first k points and the plateau y = P on the rest (two points or more, whose own slope is below a
// quarter of the branch's at U_mf), k chosen by least squares over every split;
// U_mf is where the branch meets the plateau, between the last fixed-bed point and the first
// plateau point (its bracket). `reaches_weight` is the paper's plain definition: the lowest
// velocity where the drop reaches `weight_level` x W, interpolated between the bracketing points
// (absent when it never does: a floor or walls carrying part of a shallow bed).
struct MinimumFluidization {
  bool found = false;
  std::string note;
  double velocity = 0;              // U_mf of the fit [m/s]
  double bracket_low = 0, bracket_high = 0;  // the points it lies between [m/s]
  double plateau = 0;               // P: the plateau's drop over W [-]
  double fixed_bed_linear = 0;      // a [s/m]
  double fixed_bed_quadratic = 0;   // b [s^2/m^2]
  bool reaches_weight = false;
  double weight_velocity = 0;       // the plain definition [m/s]
};

MinimumFluidization minimum_fluidization(std::vector<CurvePoint> points, double weight_per_area,
                                         double weight_level = 1.0);

// U_mb at an onset: the lowest velocity from which a per-point measure stays at or above
// `threshold` at every higher point, interpolated linearly between the last point below and the
// first above (a lone point crossing it lower down, noise in a fixed bed, is named in the note,
// not taken); absent when the highest point is below it.
struct MinimumBubbling {
  bool found = false;
  std::string note;
  double velocity = 0;  // [m/s]
  double bracket_low = 0, bracket_high = 0;
};

struct OnsetSample {
  double velocity = 0;  // [m/s]
  double value = 0;     // the measure at that velocity
};

MinimumBubbling threshold_onset(std::vector<OnsetSample> samples, double threshold);

// The seed's criterion: the onset of pressure-drop fluctuation, its standard deviation over its
// mean (relative_fluctuation) crossing `threshold`.
MinimumBubbling minimum_bubbling(std::vector<CurvePoint> points, double threshold);

// One U_mf measurement for the power-law fit.
struct UmfSample {
  double umf = 0;             // [m/s]
  double porosity = 0;        // eps_mf [-]
  double aspect_ratio = 1;    // alpha [-]
  double diameter = 0;        // d [m]
  double density_difference = 0;  // rho_p - rho_g [kg/m^3]
  double viscosity = 0;       // mu [Pa s]
  double gravity = 9.81;      // [m/s^2]
};

struct PowerLawFit {
  bool found = false;
  std::string note;  // why not: too few samples, or too little spread in a variable
  double constant = 0, porosity_exponent = 0, aspect_exponent = 0, diameter_exponent = 0;
  double rms_log_residual = 0;
};

// Least squares of ln[U_mf (1 - eps) mu / ((rho_p - rho_g) g)] = -ln K + a ln eps + b ln alpha
// + c ln d. Needs at least five samples and some spread in each of eps, alpha and d.
PowerLawFit fit_power_law_umf(const std::vector<UmfSample>& samples);

}  // namespace fluidize
