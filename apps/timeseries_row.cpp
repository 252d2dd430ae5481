#include "apps/timeseries_row.hpp"

#include <array>

namespace fluidize {

namespace {

enum class Group { dem, gas, turbulence, structure };

struct Column {
  const char* name;
  double (*value)(const TimeseriesRow&);
  Group group;
};

#define FLUIDIZE_COLUMN(field, group) \
  Column { #field, [](const TimeseriesRow& r) { return r.field; }, Group::group }
const std::array<Column, 42> columns = {
    FLUIDIZE_COLUMN(time, dem),
    FLUIDIZE_COLUMN(step, dem),
    FLUIDIZE_COLUMN(kinetic_energy, dem),
    FLUIDIZE_COLUMN(kinetic_energy_per_weight, dem),
    FLUIDIZE_COLUMN(max_speed, dem),
    FLUIDIZE_COLUMN(contacts, dem),
    FLUIDIZE_COLUMN(wall_contacts, dem),
    FLUIDIZE_COLUMN(mean_coordination, dem),
    FLUIDIZE_COLUMN(max_overlap_ratio, dem),
    FLUIDIZE_COLUMN(max_approach_speed, dem),
    FLUIDIZE_COLUMN(outside_domain, dem),
    FLUIDIZE_COLUMN(pair_list_builds, dem),
    FLUIDIZE_COLUMN(iteration_cap_hits, dem),
    FLUIDIZE_COLUMN(deep_overlaps, dem),
    FLUIDIZE_COLUMN(cohesive_pairs, dem),
    FLUIDIZE_COLUMN(floor_force_z, dem),
    FLUIDIZE_COLUMN(wall_force_z, dem),
    FLUIDIZE_COLUMN(momentum_z, dem),
    FLUIDIZE_COLUMN(gas_active, gas),
    FLUIDIZE_COLUMN(superficial_velocity, gas),
    FLUIDIZE_COLUMN(pressure_drop, gas),
    FLUIDIZE_COLUMN(pressure_drop_dynamic, gas),
    FLUIDIZE_COLUMN(gas_force_z, gas),
    FLUIDIZE_COLUMN(drag_force_z, gas),
    FLUIDIZE_COLUMN(bed_height, gas),
    FLUIDIZE_COLUMN(bed_porosity, gas),
    FLUIDIZE_COLUMN(bubble_fraction, gas),
    FLUIDIZE_COLUMN(continuity_residual, gas),
    FLUIDIZE_COLUMN(pressure_iterations, gas),
    FLUIDIZE_COLUMN(max_cfl, gas),
    FLUIDIZE_COLUMN(momentum_imbalance, gas),
    FLUIDIZE_COLUMN(max_turbulent_viscosity_ratio, turbulence),
    FLUIDIZE_COLUMN(turbulence_limited_cells, turbulence),
    FLUIDIZE_COLUMN(contact_clusters, structure),
    FLUIDIZE_COLUMN(contact_cluster_mean_size, structure),
    FLUIDIZE_COLUMN(contact_cluster_max_size, structure),
    FLUIDIZE_COLUMN(contact_clustered_fraction, structure),
    FLUIDIZE_COLUMN(bond_clusters, structure),
    FLUIDIZE_COLUMN(bond_cluster_mean_size, structure),
    FLUIDIZE_COLUMN(bond_cluster_max_size, structure),
    FLUIDIZE_COLUMN(bond_clustered_fraction, structure),
    FLUIDIZE_COLUMN(cohesion_only_particles, structure),
};
#undef FLUIDIZE_COLUMN

bool written(Group g, bool gas, bool turbulent) {
  return g == Group::dem || g == Group::structure || (gas && g == Group::gas) || (gas && turbulent && g == Group::turbulence);
}

}  // namespace

TimeseriesRow dem_row(const DemDiagnostics& d, double time, long long step, int particles, int list_builds,
                      double kinetic_energy_per_weight) {
  TimeseriesRow r;
  r.time = time;
  r.step = double(step);
  r.kinetic_energy = d.kinetic_energy;
  r.kinetic_energy_per_weight = kinetic_energy_per_weight;
  r.max_speed = d.max_speed;
  r.contacts = d.contacts;
  r.wall_contacts = d.wall_contacts;
  r.mean_coordination = particles ? 2.0 * d.contacts / particles : 0.0;
  r.max_overlap_ratio = d.max_overlap_ratio;
  r.max_approach_speed = d.max_approach_speed;
  r.outside_domain = d.outside_domain;
  r.pair_list_builds = list_builds;
  r.iteration_cap_hits = double(d.iteration_cap_hits);
  r.deep_overlaps = double(d.deep_overlaps);
  r.cohesive_pairs = d.cohesive_pairs;
  r.floor_force_z = d.floor_force_z;
  r.wall_force_z = d.wall_force_z;
  r.momentum_z = d.momentum_z;
  return r;
}

void set_structure_columns(TimeseriesRow& r, const StructureCounts& s) {
  r.contact_clusters = s.contact.clusters;
  r.contact_cluster_mean_size = s.contact.mean_size();
  r.contact_cluster_max_size = s.contact.largest;
  r.contact_clustered_fraction = s.contact.clustered_fraction();
  r.bond_clusters = s.bond.clusters;
  r.bond_cluster_mean_size = s.bond.mean_size();
  r.bond_cluster_max_size = s.bond.largest;
  r.bond_clustered_fraction = s.bond.clustered_fraction();
  r.cohesion_only_particles = s.cohesion_only;
}

void set_gas_columns(TimeseriesRow& r, const CouplingMeasurement& m) {
  r.gas_active = 1;
  r.superficial_velocity = m.superficial_velocity;
  r.pressure_drop = m.pressure_drop;
  r.pressure_drop_dynamic = m.pressure_drop_dynamic;
  r.gas_force_z = m.gas_force_z;
  r.drag_force_z = m.drag_force_z;
  r.bed_height = m.bed_height;
  r.bed_porosity = m.bed_porosity;
  r.bubble_fraction = m.bubble_fraction;
  r.continuity_residual = m.step.continuity_residual;
  r.pressure_iterations = m.step.cg_iterations;
  r.max_cfl = m.step.max_cfl;
  r.momentum_imbalance = m.momentum_imbalance;
  r.max_turbulent_viscosity_ratio = m.step.turbulence.max_viscosity_ratio;
  r.turbulence_limited_cells = m.step.turbulence.limited_cells;
}

std::vector<std::string> TimeseriesLayout::names() const {
  std::vector<std::string> out;
  for (const Column& c : columns)
    if (written(c.group, gas_, turbulent_)) out.emplace_back(c.name);
  return out;
}

std::vector<double> TimeseriesLayout::values(const TimeseriesRow& row) const {
  std::vector<double> out;
  for (const Column& c : columns)
    if (written(c.group, gas_, turbulent_)) out.push_back(c.value(row));
  return out;
}

}  // namespace fluidize
