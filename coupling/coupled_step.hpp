#pragma once
// The CFD-DEM step, written once: every DEM step (kick, drift, bin, contact and van der Waals
// forces, kick), and once the gas is on, a gas step every `gas.dem_steps_per_gas_step` DEM steps
// (porosity -> gas -> particle-fluid force, held over the next DEM steps; CfdDemCoupler). The
// run driver, the bench and the tests advance through this one sequence.
#include "coupling/cfd_dem_coupler.hpp"
#include "kernels/dem_solver.hpp"

namespace fluidize {

template <class ExecSpace>
class CoupledStep {
 public:
  // DEM alone (`gas` null) or coupled to a gas phase that comes on with start_gas().
  explicit CoupledStep(DemSolver<ExecSpace>& dem, CfdDemCoupler<ExecSpace>* gas = nullptr)
      : dem_(dem), gas_(gas) {}

  // The gas comes on at the DEM's current state (plug flow and the first coupling); the gas
  // steps follow every k DEM steps from here.
  void start_gas() {
    gas_->start();
    gas_start_step_ = dem_.step_count();
  }
  // After a restart: the gas came on at DEM step `start_step` (its state already restored).
  void resume_gas(long long start_step) { gas_start_step_ = start_step; }

  bool has_gas() const { return gas_ != nullptr; }
  bool gas_on() const { return gas_start_step_ >= 0; }
  long long gas_start_step() const { return gas_start_step_; }

  // One DEM step, then the gas step when one is due; true when a gas step ran.
  bool advance() {
    dem_.step();
    if (!gas_on() || !gas_->due(dem_.step_count() - gas_start_step_)) return false;
    gas_->couple();
    return true;
  }

  DemSolver<ExecSpace>& dem() { return dem_; }
  CfdDemCoupler<ExecSpace>& gas() { return *gas_; }

 private:
  DemSolver<ExecSpace>& dem_;
  CfdDemCoupler<ExecSpace>* gas_;
  long long gas_start_step_ = -1;  // the DEM step at which the gas came on; < 0: not yet
};

}  // namespace fluidize
