#pragma once
// A bed periodic in y repeated side by side along y: a settled bed of K times the particles
// without pouring one (benchmarks at a million particles from the seed's 18,000).
#include "kernels/dem_solver.hpp"

namespace fluidize {

// `copies` copies of `state` at y offsets 0, thickness, 2 thickness, ...; copy k's ids are the
// originals plus k (max id + 1). Contact histories within a copy are kept. A pair that touched
// across the periodic boundary now joins two neighbouring copies, whose order in memory may be
// the reverse of the pair's: its history is dropped (the contact starts afresh, as a new one).
// Throws std::invalid_argument unless copies >= 1 and thickness > 0.
DemHostState tile_along_y(const DemHostState& state, double thickness, int copies);

}  // namespace fluidize
