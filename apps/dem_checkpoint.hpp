#pragma once
// DEM state <-> checkpoint file, and the host copies output needs.
#include <Kokkos_Core.hpp>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"
#include "io/particle_snapshot.hpp"
#include "kernels/dem_solver.hpp"

namespace fluidize {

Checkpoint to_checkpoint(const DemHostState& state);
// Throws std::runtime_error naming the missing or malformed entry.
DemHostState from_checkpoint(const Checkpoint& checkpoint);

// The coordination number of every particle at the last force evaluation, on the host.
std::vector<int> host_coordination(const DemSolver<Kokkos::DefaultExecutionSpace>& solver);

ParticleSnapshot make_snapshot(const DemHostState& state, const std::vector<Shape>& shapes,
                               const std::vector<int>& coordination);

}  // namespace fluidize
