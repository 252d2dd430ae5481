#pragma once
// A case as read from its YAML file: typed data in SI units, already validated, with what the
// keys imply derived and checked with them (io/case_file.hpp does the reading, the derivation and
// every check). docs/case-file.md lists the keys.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/material.hpp"
#include "core/shape.hpp"
#include "core/time_step.hpp"
#include "core/vec3.hpp"
#include "fluid/drag_laws.hpp"
#include "kernels/laws/contact_normal.hpp"

namespace fluidize {

// One kind of particle in the case: a shape, a density and how many.
struct ParticleKindConfig {
  int count = 0;
  // Either a spheroid (diameter = volume-equivalent d_p, aspect_ratio = r_p / r_e) ...
  double diameter = 0;       // [m]
  double aspect_ratio = 1;   // [-], 0.25 .. 3.5 in the seed
  // ... or a general ellipsoid; when set, diameter/aspect_ratio are derived from it.
  std::optional<Vec3> semi_axes;  // [m]
  double density = 1349.5;   // [kg/m^3]
};

struct DomainConfig {
  double width = 0;      // x extent [m]
  double thickness = 0;  // y extent [m], periodic unless periodic_y is false
  double height = 0;     // z extent [m]
  bool periodic_y = true;
  bool lid = false;      // a wall at the top
};

// Random insertion above the floor, then pouring under gravity until at rest.
struct InsertionConfig {
  double region_bottom = 0;  // z of the bottom of the insertion region [m]
  double region_top = 0;     // z of its top [m]; 0 means: as tall as needed (see solver)
  double initial_speed = 0;  // random initial velocity magnitude [m/s]
  int max_attempts_per_particle = 1000;
};

struct SettleConfig {
  bool enabled = true;  // stop once the bed is at rest
  double max_kinetic_energy_per_weight = 1e-6;  // sum(KE) / sum(m g d_p) threshold [-]
  double max_velocity = 0;   // largest particle speed threshold [m/s]; 0 = 1e-3 * sqrt(g d_p)
  double min_time = 0.05;    // never declare rest before this simulated time [s]
  double check_interval = 0.01;  // how often the criteria are evaluated [s]
};

struct TimeConfig {
  std::optional<double> dt;  // [s]; unset: the safe bound times safety_factor
  double safety_factor = 0.2;  // fraction of the Rayleigh/Hertz bound used when dt is unset
  // The largest normal approach speed of two surfaces the step is sized for [m/s]; unset: the
  // fall from the top of the insertion region plus insertion.initial_speed.
  std::optional<double> approach_speed;
  // time.approach_speed: gas: the speed the gas lets particles reach (see gas_approach_speed), at
  // most the fall's.
  bool approach_speed_from_gas = false;
  double end_time = 1.0;   // [s]
};

struct OutputConfig {
  double snapshot_interval = 0;    // [s]; 0: first and last only
  double timeseries_interval = 0;  // [s]; 0: every settle check
  double checkpoint_interval = 0;  // [s]; 0: only at the end and on a signal
  double progress_interval = 2.0;  // wall-clock seconds between progress lines
};

struct NeighborConfig {
  double skin = 0.1;  // Verlet skin as a fraction of the largest equivalent diameter [-]
};

// Narrow phase of ellipsoid pairs: how the contact normal and overlap are defined.
struct ContactConfig {
  ContactNormal normal = ContactNormal::geometric_potential;  // the seed's GP normal and depth
};

struct GuardConfig {
  double max_overlap_fraction = 0.05;  // largest allowed overlap / d_p before the run stops [-]
};

// Van der Waals model settings; the Hamaker constant is material.hamaker_constant, and with it 0
// these are unused. Every pair (and particle-wall) force is zero at and beyond h_max.
struct CohesionConfig {
  double h_min = 1e-9;           // lower cut-off: the separation at contact [m]
  std::optional<double> h_max;   // upper cut-off [m]; unset: where the sphere-sphere force of the
                                 // lightest particle falls to cutoff_weight_fraction of its weight
  double cutoff_weight_fraction = 0.01;  // [-], used only when h_max is unset
  bool walls = true;             // walls attract the particles too
};

enum class GasStart { after_settling, immediately };
enum class GasTurbulence { laminar, k_epsilon };

// The gas phase and its coupling (docs/model.md section 5-7). Absent: a DEM-only run.
struct GasConfig {
  bool enabled = false;             // true when the case has a gas section
  double density = 1.205;           // rho_f [kg/m^3] (air)
  double viscosity = 1.8e-5;        // mu_f [Pa s] (air)
  double superficial_velocity = 0;  // U at the distributor [m/s] (the sweep's first level with a sweep)
  // A gas velocity sweep: each velocity held for hold_time seconds of gas time, in order, and the
  // run ends after the last (empty: one velocity, superficial_velocity, until end_time).
  std::vector<double> sweep_velocities;
  std::vector<double> sweep_hold_times;  // one per velocity (a single hold_time is repeated)
  // The pseudo-steady hold (docs/experiments.md): with steady_window > 0 the run ends, status
  // "steady", once the dynamic pressure drop, the mean coordination number and the kinetic energy
  // are steady over two successive windows, and at least min_time of gas has run.
  double hold_steady_window = 0;    // [s]; 0: hold to end_time
  double hold_min_time = 0;         // [s]; at least 2 x hold_steady_window
  int cells_x = 0, cells_y = 1, cells_z = 0;  // grid over width, thickness, height
  int dem_steps_per_gas_step = 50;  // DEM sub-steps per gas step
  DragLaw drag_law = DragLaw::hoelzer_sommerfeld;
  GasStart start = GasStart::after_settling;  // the seed's protocol: pour, settle, then gas
  double probe_height = 0;          // upper plane of the pressure drop [m]; 0: 0.9 x domain.height
  double pressure_tolerance = 1e-10;  // relative residual of the pressure solve
  GasTurbulence turbulence = GasTurbulence::laminar;  // or k_epsilon: the seed's effective viscosity
  double inlet_turbulence_intensity = 0.05;  // k-epsilon: r.m.s. fluctuation / U at the distributor
  double inlet_length_scale = 0;            // k-epsilon: [m]; 0: 0.07 x domain.width
};

// What the keys imply, derived by the reader and checked there with the keys they come from.
struct DerivedConfig {
  std::vector<Shape> shapes;     // one per particles entry
  double insertion_bottom = 0;   // the z range of inserted centres as used [m]
  double insertion_top = 0;
  double fall_speed = 0;         // of a fall from insertion_top, plus insertion.initial_speed [m/s]
  double gas_approach_speed = 0; // with time.approach_speed: gas, the gas's bound [m/s]
  // What sized the step: "time.approach_speed" (a number), "gas" or "fall" (summary.json's words).
  std::string approach_speed_source = "fall";
  TimeStepBounds time_step;      // at time.approach_speed, else at fall_speed
  double dt = 0;                 // the DEM time step [s]: time.dt, or safety_factor x the bound
  double h_max = 0;              // the van der Waals upper cut-off [m]; 0 without cohesion
  Vec3 gas_cell;                 // the gas cells' size [m]; zero without gas
  double gas_dt = 0;             // dem_steps_per_gas_step x dt [s]; 0 without gas
  double probe_height = 0;       // the pressure drop's upper plane [m]; 0 without gas
};

struct CaseConfig {
  std::string name;
  std::uint64_t seed = 1;
  std::vector<ParticleKindConfig> particles;
  Material material;
  DomainConfig domain;
  Vec3 gravity{0, 0, -9.81};
  InsertionConfig insertion;
  SettleConfig settle;
  TimeConfig time;
  OutputConfig output;
  NeighborConfig neighbor;
  ContactConfig contact;
  GuardConfig guard;
  CohesionConfig cohesion;
  GasConfig gas;
  DerivedConfig derived;
  std::string source_text;  // the file's bytes, for the provenance hash
};

}  // namespace fluidize
