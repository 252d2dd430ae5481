#pragma once
// What a restart checks of the state it read, before any of it runs: a damaged or hand-edited
// checkpoint is refused naming the array, never run into NaN.
#include "apps/gas_state_io.hpp"
#include "kernels/dem_solver.hpp"

namespace fluidize {

// Throws std::runtime_error naming the array and the particle (or contact, or cell): array
// lengths, finite values in every real array, unit quaternions, unique non-negative ids, shape
// indices below `num_shapes`, contact histories between particles that exist.
void validate_restart_state(const DemHostState& state, int num_shapes);

// The same for the gas fields: lengths equal, finite, porosity in (0, 1], k and epsilon >= 0.
void validate_restart_state(const CouplingHostState& gas);

}  // namespace fluidize
