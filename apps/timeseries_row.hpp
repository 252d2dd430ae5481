#pragma once
// One row of timeseries.csv: a struct whose fields are the columns, each named once in the
// table of timeseries_row.cpp, so the header and every row come from the same place.
#include <string>
#include <vector>

#include "apps/bed_structure.hpp"
#include "coupling/cfd_dem_coupler.hpp"
#include "kernels/dem_solver.hpp"

namespace fluidize {

struct TimeseriesRow {
  // Every run: the DEM's state at the row's step.
  double time = 0, step = 0;
  double kinetic_energy = 0, kinetic_energy_per_weight = 0, max_speed = 0;
  double contacts = 0, wall_contacts = 0, mean_coordination = 0, max_overlap_ratio = 0, outside_domain = 0;
  double max_approach_speed = 0;  // since the start, DemDiagnostics::max_approach_speed
  double pair_list_builds = 0, iteration_cap_hits = 0, deep_overlaps = 0, cohesive_pairs = 0;
  double floor_force_z = 0, wall_force_z = 0, momentum_z = 0;
  // With a gas section: the latest gas step's measurements (zeros before the gas starts).
  double gas_active = 0, superficial_velocity = 0, pressure_drop = 0, pressure_drop_dynamic = 0;
  double gas_force_z = 0, drag_force_z = 0, bed_height = 0, bed_porosity = 0, bubble_fraction = 0;
  double continuity_residual = 0, pressure_iterations = 0, max_cfl = 0, momentum_imbalance = 0;
  // With gas.turbulence: k_epsilon.
  double max_turbulent_viscosity_ratio = 0, turbulence_limited_cells = 0;
  // Every run: clusters (two or more particles) by contact and by bond (touching or within the
  // van der Waals range), and the particles touching nobody held by cohesion alone.
  double contact_clusters = 0, contact_cluster_mean_size = 0, contact_cluster_max_size = 0,
         contact_clustered_fraction = 0;
  double bond_clusters = 0, bond_cluster_mean_size = 0, bond_cluster_max_size = 0, bond_clustered_fraction = 0;
  double cohesion_only_particles = 0;
};

// The DEM part of a row; the kinetic energy per sum of m g d_p is the settle criterion's.
TimeseriesRow dem_row(const DemDiagnostics& d, double time, long long step, int particles, int list_builds,
                      double kinetic_energy_per_weight);
// The structure part of a row.
void set_structure_columns(TimeseriesRow& row, const StructureCounts& s);
// The gas part of a row: the measurements of the last gas step.
void set_gas_columns(TimeseriesRow& row, const CouplingMeasurement& m);

// Which columns a run writes: the DEM's, then with gas the gas step's, then with k-epsilon the
// turbulence's, then the structure's.
class TimeseriesLayout {
 public:
  TimeseriesLayout(bool gas, bool turbulent) : gas_(gas), turbulent_(turbulent) {}
  std::vector<std::string> names() const;
  std::vector<double> values(const TimeseriesRow& row) const;

 private:
  bool gas_, turbulent_;
};

}  // namespace fluidize
