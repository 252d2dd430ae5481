#pragma once
// summary.json of a run: what ran, how it ended, the time step's bounds, cohesion, the last
// diagnostics, phase timers, the packing measured at the end, the gas phase, provenance.
#include <Kokkos_Core.hpp>
#include <string>

#include "apps/case_setup.hpp"
#include "apps/gas_state_io.hpp"
#include "apps/gas_sweep.hpp"
#include "apps/run_driver.hpp"
#include "io/json_writer.hpp"

namespace fluidize {

struct RunEnd {
  std::string status;   // end_time_reached, settled, sweep_complete, failed, interrupted_*, ...
  bool failed = false;  // a guard stopped the run: no packing is measured
  double wall_s = 0;    // wall time of this run (since the start or the restart)
  long long steps_this_run = 0;
};

struct RunSummaryInput {
  const RunOptions& options;
  const CaseConfig& config;
  const PreparedCase& prepared;
  const std::string& case_hash;
  const DemSolver<Kokkos::DefaultExecutionSpace>& solver;
  const DemDiagnostics& diagnostics;
  double kinetic_energy_per_weight;                         // the settle criterion's [-]
  const CfdDemCoupler<Kokkos::DefaultExecutionSpace>* gas;  // null without a gas section
  const GasPhaseRecord& gas_record;
  const GasSweep& sweep;
};

JsonObject run_summary(const RunSummaryInput& in, const RunEnd& end);

}  // namespace fluidize
