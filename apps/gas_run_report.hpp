#pragma once
// What a coupled run reports about its gas phase in summary.json.
#include <string>
#include <vector>

#include "apps/case_setup.hpp"
#include "apps/gas_sweep.hpp"
#include "apps/gas_state_io.hpp"
#include "io/json_writer.hpp"

namespace fluidize {

// The `gas` object of summary.json: settings, the last gas step, and the dynamic pressure drop
// averaged over the second half of the gas phase against the bed's buoyant weight per area; with
// a sweep, the same per velocity level (`sweep`: the pressure drop curve) beside Ergun's fixed-bed
// prediction at the level's bed height and porosity.
template <class ExecSpace>
JsonObject gas_summary(const CaseConfig& c, const PreparedCase& pc, const CfdDemCoupler<ExecSpace>& coupler,
                       const GasPhaseRecord& record, const GasSweep& sweep);

// The bed's weight and its buoyant weight in the gas [N].
struct BedWeight {
  double weight = 0, buoyant = 0;
};
BedWeight bed_weight(const CaseConfig& c);

// Where the averages of a level (level < 0: all samples) start: half-way through its samples.
// -1 when the level has none.
double averaging_window_start(const std::vector<GasSample>& samples, int level);

// Ergun's pressure drop [Pa] across a fixed bed of height H [m] and porosity eps of particles of
// diameter d [m] (the sphere-equivalent diameter times the sphericity) at superficial velocity U.
double ergun_pressure_drop(double U, double eps, double H, double d, double density, double viscosity);

}  // namespace fluidize
