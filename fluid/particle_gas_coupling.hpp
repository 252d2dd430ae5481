#pragma once
// Particles <-> gas (docs/model.md section 5-7). Each particle's volume is split among the gas cells it
// overlaps by a fixed set of sample points spread uniformly through the ellipsoid (its current
// position and orientation; periodic images wrapped), giving per particle the fractions f_ic of
// its volume in the (at most 2 x 2 x 2) cells around it. These same fractions are used both ways:
//   porosity   eps_c = 1 - sum_i f_ic V_i / dV
//   reading    X_i = sum_c f_ic X_c for the gas velocity, porosity and pressure gradient a
//              particle sees (cell-centre values: the mean over the cell's interior faces);
//   returning  B_c = sum_i f_ic beta_i / dV and S_c = sum_i f_ic beta_i v_i / dV to the gas,
// so reading and returning are adjoint and the force the gas receives is exactly minus the sum of
// the particle-fluid forces, f_i = beta_i (u_i - v_i) - V_i grad p_i, every step (the gas treats
// beta implicitly, fluid/gas_solver.hpp). A particle inside one cell sees that cell's values, as
// in the seed; one straddling a face sees the volume-weighted mix instead of jumping.
// Why sampling: it is exact in total (the fractions sum to 1), handles any ellipsoid and
// orientation with one code path, and costs a fixed number of point tests per particle; an exact
// ellipsoid-box intersection has no closed form.
// Sums per cell are gathered from particles binned by their stencil's base cell in ascending
// order: no floating-point atomics, the same bits on any thread count.
#include <Kokkos_Core.hpp>

#include "core/domain.hpp"
#include "core/particles.hpp"
#include "fluid/drag_laws.hpp"
#include "fluid/gas_solver.hpp"
#include "kernels/parallel/csr_sort.hpp"

namespace fluidize {


struct CouplingTotals {
  Vec3 on_particles;  // sum of f_i [N]
  Vec3 drag;          // sum of the drag parts beta (u_i - v_i) [N]
  Vec3 pressure;      // sum of -V_i grad p_i [N]
  Vec3 on_gas;        // what the gas received, summed over its faces [N]
};

template <class ExecSpace>
class ParticleGasCoupling {
 public:
  using memory_space = typename ExecSpace::memory_space;
  using CellView = Kokkos::View<double*, memory_space>;
  using CellVecView = Kokkos::View<double* [3], memory_space>;

  // Throws std::invalid_argument when a particle could span more than two cells along an axis
  // (its bounding diameter above the cell edge); the message names the sizes.
  ParticleGasCoupling(const GasGrid& grid, double gas_density, double gas_viscosity, DragLaw law,
                      const ShapeTable<memory_space>& shapes, int num_particles);

  // Stencils and volume fractions at the particles' current positions and orientations, then
  // the porosity per cell.
  void locate(const ParticleState<memory_space>& particles);
  CellView porosity() const { return porosity_; }
  CellView solid_fraction() const { return solid_fraction_; }  // sum f_ic V_i / dV, = 1 - porosity

  // beta_i from the gas as it is now (porosity, velocity) and the particles' velocities; B and S.
  void exchange_coefficients(const ParticleState<memory_space>& particles, const GasSolver<ExecSpace>& gas);
  CellView drag_coefficient() const { return drag_coefficient_; }
  CellVecView drag_source() const { return drag_source_; }

  // After the gas step: f_i = beta_i (u_i - v_i) - V_i grad p_i with the new gas state into `force`
  // (n x 3) [N], using the beta and v of exchange_coefficients.
  void particle_forces(const ParticleState<memory_space>& particles, const GasSolver<ExecSpace>& gas,
                       Kokkos::View<double* [3], memory_space> force);

  // Sums of the last particle_forces and what the gas received (for the momentum balance).
  CouplingTotals totals(const GasSolver<ExecSpace>& gas) const;
  // Porosity and slip seen by each particle at the last exchange (output, tests).
  Kokkos::View<double*, memory_space> particle_porosity() const { return particle_eps_; }
  Kokkos::View<double*, memory_space> particle_beta() const { return beta_; }
  // The two parts of the last particle_forces per particle (indexed as the particles were then).
  Kokkos::View<const double* [3], memory_space> drag_forces() const { return drag_force_; }
  Kokkos::View<const double* [3], memory_space> pressure_forces() const { return pressure_force_; }
  // Cell-centre gas velocity of the last particle_forces (what the particles read) [m/s].
  CellVecView cell_velocity() const { return cell_velocity_; }

  // Phases, public only because nvcc allows no device lambda in a private member function.
  void gather_to_cells(Kokkos::View<double* [4], memory_space> per_particle, Kokkos::View<double* [4], memory_space> per_cell);
  void cell_centre_values(const GasSolver<ExecSpace>& gas);

 private:
  GasGrid grid_;
  double rho_, mu_;
  DragLaw law_;
  ShapeTable<memory_space> shapes_;
  int n_;
  Kokkos::View<double* [3], memory_space> samples_;  // points in the unit ball
  Kokkos::View<int*, memory_space> base_cell_;       // lower corner of each particle's 2x2x2 stencil
  Kokkos::View<double* [8], memory_space> fraction_; // volume fraction per stencil slot
  csr::BinBuffers<Kokkos::View<int*, memory_space>> bins_;  // particles by base cell, reused by every coupling step
  CellView porosity_, solid_fraction_, drag_coefficient_;
  CellVecView drag_source_;
  CellVecView cell_velocity_, cell_gradient_;
  Kokkos::View<double* [4], memory_space> particle_values_, cell_values_;
  Kokkos::View<double*, memory_space> beta_, particle_eps_;
  Kokkos::View<double* [3], memory_space> particle_velocity_;  // v_i at the exchange
  Kokkos::View<double* [3], memory_space> drag_force_, pressure_force_;
};

}  // namespace fluidize
