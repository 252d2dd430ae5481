#pragma once
// The bed's structure, for the outputs: clusters by contact and by bond (touching, or held by
// van der Waals force within h_max), the particles held by cohesion alone, chains, and each
// particle's force taken apart (contacts, cohesion, the gas's drag and pressure-gradient parts).
#include <Kokkos_Core.hpp>
#include <filesystem>

#include "coupling/cfd_dem_coupler.hpp"
#include "io/json_writer.hpp"
#include "io/particle_snapshot.hpp"
#include "kernels/analysis/particle_clusters.hpp"
#include "kernels/dem_solver.hpp"

namespace fluidize {

struct StructureCounts {
  ClusterCounts contact, bond;
  int cohesion_only = 0;  // particles touching nobody with a neighbour within h_max
};

// At the last force evaluation, on the device (integers: the same on any thread count).
StructureCounts measure_structure(const DemSolver<Kokkos::DefaultExecutionSpace>& solver);

// Adds to a snapshot made from the solver's exported state (particles in index order):
//   contact_force, cohesion_force (n,3) [N]   all mechanical contacts; all van der Waals forces
//   cohesive_neighbours (n)                   neighbours held by cohesion alone
//   contact_cluster, bond_cluster (n)         cluster labels: the smallest id in the cluster
//   bond_cluster_size (n)                     members of the particle's bond cluster
//   chain_length (n) [m]                      length of the bond chain the particle is in, else 0
// and with gas: gas_force, gas_drag_force, gas_pressure_force (n,3) [N] and
//   gas_force_over_weight (n)                 F_pf,z / (m |g|)
// (the two parts only once the gas has coupled since the start or restart).
void add_structure_fields(ParticleSnapshot& snapshot, const DemSolver<Kokkos::DefaultExecutionSpace>& solver,
                          const CfdDemCoupler<Kokkos::DefaultExecutionSpace>* gas);

// summary.json's "structure": over the snapshots in `directory` from `from_time` on, the mean
// number of clusters of each size per snapshot (by contact, by bond), chains and their lengths,
// the particles held by cohesion alone.
JsonObject structure_summary(const std::filesystem::path& directory, double from_time);

}  // namespace fluidize
