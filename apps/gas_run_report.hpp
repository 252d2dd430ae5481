#pragma once
// What a coupled run reports about its gas phase: the timeseries.csv columns, the gas guard and
// the `gas` object of summary.json. The DEM columns come first in every row.
#include <string>
#include <vector>

#include "apps/case_setup.hpp"
#include "apps/gas_sweep.hpp"
#include "apps/gas_state_io.hpp"
#include "io/json_writer.hpp"

namespace fluidize {

// The columns of timeseries.csv: the DEM's, then with gas the gas step's, then with k-epsilon
// the turbulence's.
std::vector<std::string> timeseries_columns(bool gas, bool turbulent);

// The gas (and turbulence) columns of a row: the last gas step's measurements, zeros before the
// gas starts.
std::vector<double> gas_row(bool active, bool turbulent, double superficial_velocity, const CouplingMeasurement& m);

// Why the gas step stops the run (a pressure solve that did not converge, CFL > 1, a non-finite
// state), naming the likely cause and the key to change; empty when the step is fine.
std::string gas_guard_failure(const CouplingMeasurement& m);

// The `gas` object of summary.json: settings, the last gas step, and the dynamic pressure drop
// averaged over the second half of the gas phase against the bed's buoyant weight per area; with
// a sweep, the same per velocity level (`sweep`: the pressure drop curve) beside Ergun's fixed-bed
// prediction at the level's bed height and porosity.
template <class ExecSpace>
JsonObject gas_summary(const CaseConfig& c, const PreparedCase& pc, const CfdDemCoupler<ExecSpace>& coupler,
                       const GasPhaseRecord& record, const GasSweep& sweep);

// Ergun's pressure drop [Pa] across a fixed bed of height H [m] and porosity eps of particles of
// diameter d [m] (the sphere-equivalent diameter times the sphericity) at superficial velocity U.
double ergun_pressure_drop(double U, double eps, double H, double d, double density, double viscosity);

}  // namespace fluidize
