#pragma once
// Why a run must stop: the DEM's guards (a non-finite state, an overlap beyond
// guard.max_overlap_fraction) and the gas step's (a pressure solve that did not converge, CFL
// above 1, a non-finite gas state). Each message names the likely cause and the key to change;
// an empty message means the state is fine.
#include <Kokkos_Core.hpp>
#include <string>

#include "apps/case_setup.hpp"
#include "coupling/cfd_dem_coupler.hpp"

namespace fluidize {

std::string dem_guard_failure(const DemDiagnostics& d, const DemSolver<Kokkos::DefaultExecutionSpace>& solver,
                              const PreparedCase& pc, const CaseConfig& c);

std::string gas_guard_failure(const CouplingMeasurement& m);

}  // namespace fluidize
