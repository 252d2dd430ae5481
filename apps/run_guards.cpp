#include "apps/run_guards.hpp"

#include <cmath>
#include <sstream>

namespace fluidize {

std::string dem_guard_failure(const DemDiagnostics& d, const DemSolver<Kokkos::DefaultExecutionSpace>& solver,
                              const PreparedCase& pc, const CaseConfig& c) {
  const bool non_finite = d.first_non_finite >= 0;
  const TimeStepBounds& b = pc.bounds;
  const bool too_fast = d.max_approach_speed > b.guard_speed;
  if (!non_finite && !too_fast && !(d.max_overlap_ratio > c.guard.max_overlap_fraction)) return "";
  std::ostringstream os;
  os << "run stopped at step " << solver.step_count() << " (t = " << solver.time() << " s): ";
  if (too_fast && !non_finite) {
    const std::string& source = c.derived.approach_speed_source;
    os << "two surfaces met at " << d.max_approach_speed << " m/s, faster than the " << b.guard_speed
       << " m/s this time step is checked for (twice the " << b.resolved_speed
       << " m/s it resolves; the step was sized for an approach speed of " << b.impact_speed << " m/s: "
       << (source == "fall" ? "the fall from the top of the insertion region"
           : source == "gas" ? "time.approach_speed: gas"
                             : "time.approach_speed")
       << "). Set time.approach_speed to at least " << d.max_approach_speed << " m/s"
       << (c.time.dt ? " and check time.dt against the bound it derives" : "") << ".";
  } else if (non_finite) {
    auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.particles().id);
    os << "particle " << id(d.first_non_finite)
       << " has a non-finite position, velocity, force, orientation, angular momentum or torque. Likely cause: the time step (dt = " << pc.params.dt
       << " s, safe bound " << pc.bounds.max_dt
       << " s) is too large for the contact stiffness (E = " << c.material.youngs_modulus
       << " Pa), or a particle was inserted overlapping.";
  } else {
    const WorstOverlap w = solver.worst_overlap();
    os << "particle " << w.id_i << " overlaps "
       << (w.id_j >= 0 ? "particle " + std::to_string(w.id_j) : std::string("a wall")) << " by "
       << d.max_overlap_ratio
       << " of d_p, above guard.max_overlap_fraction = " << c.guard.max_overlap_fraction
       << ". Likely cause: the contacts are too soft for the load (raise "
       << "material.youngs_modulus) or the time step is too large (dt = " << pc.params.dt << " s).";
  }
  return os.str();
}

std::string gas_guard_failure(const CouplingMeasurement& m) {
  std::ostringstream os;
  if (m.non_finite_gas_values > 0 || !std::isfinite(m.pressure_drop) || !std::isfinite(m.gas_force_z))
    os << "the gas state became non-finite (" << m.non_finite_gas_values << " field values)";
  else if (!m.step.cg_converged)
    os << "the pressure solve did not converge (relative residual " << m.step.cg_relative_residual
       << " after " << m.step.cg_iterations << " iterations; gas.pressure_tolerance)";
  else if (!(m.step.max_cfl <= 1))
    os << "the gas CFL number reached " << m.step.max_cfl << " (> 1)";
  else
    return "";
  os << ". Likely cause: the gas step is too long for the flow (lower gas.dem_steps_per_gas_step) or the "
        "superficial velocity blows the bed out of the domain.";
  return os.str();
}

}  // namespace fluidize
