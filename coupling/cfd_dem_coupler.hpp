#pragma once
// The CFD-DEM coupling scheme (docs/model.md section 7, the seed's): every `dem_steps_per_gas_step` DEM steps,
//   DEM positions -> porosity and exchange coefficients per cell -> one gas step ->
//   drag and pressure-gradient force per particle -> held fixed over the next DEM sub-steps.
// The particle-fluid force enters the DEM as its external force; the force of the evaluation
// already made at the current state is corrected by the change, so the next half-kick uses it.
#include <Kokkos_Core.hpp>
#include <vector>

#include "fluid/particle_gas_coupling.hpp"
#include "kernels/dem_solver.hpp"

namespace fluidize {

struct CouplingSettings {
  GasParameters gas;
  DragLaw drag_law = DragLaw::hoelzer_sommerfeld;
  int dem_steps_per_gas_step = 50;
  double probe_height = 0;  // z of the upper pressure plane [m] (the lower one is the distributor)
};

// What is measured every gas step (timeseries.csv).
struct CouplingMeasurement {
  double superficial_velocity = 0;   // U at the distributor in this gas step [m/s]
  double pressure_drop = 0;          // p(distributor, z = 0) - p(probe plane) [Pa]
  double pressure_drop_dynamic = 0;  // the same less the gas's own hydrostatic head rho_f g dz [Pa]
  double gas_force_z = 0;            // vertical particle-fluid force on all particles [N]
  double drag_force_z = 0;           // its drag part [N]
  double bed_height = 0;             // twice the mean particle height above the floor [m]
  double bed_porosity = 0;           // 1 - particle volume / (width thickness bed_height)
  double bubble_fraction = 0;        // of the cells wholly below bed_height, those holding less than
                                     //   half the bed's mean solid fraction (bubbles) [-]
  double momentum_imbalance = 0;     // |sum on particles + sum on gas| / |sum on particles| [-]
  int non_finite_gas_values = 0;     // NaN or infinite entries of the gas fields (eps, p, u, k, epsilon)
  GasStepReport step;
};

// Everything a restart needs besides the DEM state.
struct CouplingHostState {
  long long gas_steps = 0;
  double gas_time = 0;
  std::vector<double> porosity, previous_porosity, pressure, velocity_x, velocity_y, velocity_z;
  std::vector<double> turbulent_kinetic_energy, turbulent_dissipation;  // k-epsilon only, else empty
  std::vector<double> external_force;  // n x 3: the force the DEM holds until the next coupling
  CouplingMeasurement last;            // the last gas step's measurements, reported until the next
};

// The drag and pressure-gradient parts of the last coupling's force per particle, with the ids of
// the particles they belong to (the DEM may have reordered its particles since).
template <class MemorySpace>
struct GasForceParts {
  Kokkos::View<const long long*, MemorySpace> id;  // empty: no coupling since the start or restart
  Kokkos::View<const double* [3], MemorySpace> drag, pressure;
};

template <class ExecSpace>
class CfdDemCoupler {
 public:
  CfdDemCoupler(const CouplingSettings& settings, DemSolver<ExecSpace>& dem);

  // Gas from rest (plug flow U / eps at the current porosity) and the first coupling.
  void start();
  // One coupling step at the DEM's current state.
  void couple();
  // True when the DEM step count since the gas started is a multiple of the ratio.
  bool due(long long steps_since_start) const {
    return steps_since_start > 0 && steps_since_start % settings_.dem_steps_per_gas_step == 0;
  }
  CouplingMeasurement measure() const;
  const CouplingMeasurement& last() const { return last_; }

  CouplingHostState export_state() const;
  // Restores the gas and the DEM's external force; call before DemSolver::restart_from, which
  // evaluates the forces with it.
  void restore(const CouplingHostState& state);

  const GasSolver<ExecSpace>& gas() const { return gas_; }
  void set_superficial_velocity(double U) { gas_.set_superficial_velocity(U); }
  const ParticleGasCoupling<ExecSpace>& exchange() const { return coupling_; }
  GasForceParts<typename ExecSpace::memory_space> force_parts() const {
    return {force_ids_, coupling_.drag_forces(), coupling_.pressure_forces()};
  }
  const CouplingSettings& settings() const { return settings_; }
  double gas_seconds() const { return gas_seconds_; }

  // Public only because nvcc allows no device lambda in a private member function.
  void hand_force_to_dem();
  double sum_particle_volume() const;
  double bubble_fraction(double bed_height, double bed_porosity) const;

 private:
  CouplingSettings settings_;
  DemSolver<ExecSpace>& dem_;
  GasSolver<ExecSpace> gas_;
  ParticleGasCoupling<ExecSpace> coupling_;
  Kokkos::View<double* [3], typename ExecSpace::memory_space> force_;
  Kokkos::View<long long*, typename ExecSpace::memory_space> force_ids_;  // the particles' ids at the last coupling
  CouplingMeasurement last_;
  double gas_seconds_ = 0;
  double particle_volume_ = 0;  // sum of V_i [m^3]
};

}  // namespace fluidize
