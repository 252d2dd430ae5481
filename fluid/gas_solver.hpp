#pragma once
// The locally averaged gas equations (docs/model.md section 5, seed eq. 3-4) on the staggered grid, in the same
// execution space as the particles:
//   d(eps)/dt + div(eps u) = 0
//   d(rho eps u)/dt + div(rho eps u u) = -(1 - s) grad p - (B u - S) + eps div(mu_e grad u) + rho eps g
// where u is the interstitial velocity, B [kg/(m^3 s)] and S [N/m^3] are the particles' drag
// coefficient and source per unit volume and s their solid fraction, all moved to the faces by
// the adjoint of the interpolation the particles read the gas with (fluid/particle_gas_coupling.hpp),
// mu_e the gas viscosity, or mu + mu_t from the optional k-epsilon model (fluid/k_epsilon.hpp),
// so the force the gas feels is exactly minus the sum of the particle-fluid forces. Advection is
// in conservative (flux) form, so the gas's own momentum is conserved too.
//
// One step (fractional step / pressure projection): explicit advection (first-order upwind fluxes) and
// viscosity, implicit drag, then a pressure Poisson equation
//   -div(eps a grad p) = -(eps^{n+1} - eps^n)/dt - div(eps u_hat),   a = (1 - s)/(rho eps/dt + B),
// solved by CG with a z-line (tridiagonal) preconditioner and reproducible dot products, so that the averaged
// continuity equation, d(eps)/dt included, holds to the solver tolerance.
//
// Boundaries: superficial velocity U at the distributor (z = lo: eps u_z = U, no slip across it),
// fixed pressure p = 0 at the open top (zero-gradient velocity), no-slip side walls, periodic in y.
#include <Kokkos_Core.hpp>
#include <memory>
#include <string>
#include <vector>

#include "fluid/gas_grid.hpp"
#include "fluid/k_epsilon.hpp"

namespace fluidize {

struct GasParameters {
  GasGrid grid;
  double density = 1.205;      // rho_f [kg/m^3]
  double viscosity = 1.8e-5;   // mu_f [Pa s]
  double superficial_velocity = 0;  // U at the distributor [m/s]
  Vec3 gravity{0, 0, -9.81};
  double dt = 0;               // gas time step [s]
  double cg_tolerance = 1e-10;  // relative residual of the pressure solve
  int cg_max_iterations = 10000;
  bool k_epsilon = false;            // laminar viscosity unless set: then mu + mu_t (fluid/k_epsilon.hpp)
  KEpsilonParameters turbulence;
};

struct GasStepReport {
  int cg_iterations = 0;
  double cg_relative_residual = 0;
  bool cg_converged = true;
  double continuity_residual = 0;  // max |d(eps)/dt + div(eps u)| over cells [1/s]
  double max_cfl = 0;              // max |u| dt / h over faces
  TurbulenceReport turbulence;     // zeros when laminar
};

template <class ExecSpace>
class GasSolver {
 public:
  using memory_space = typename ExecSpace::memory_space;
  using CellView = Kokkos::View<double*, memory_space>;
  using CellVecView = Kokkos::View<double* [3], memory_space>;

  explicit GasSolver(const GasParameters& params);

  // Interstitial plug flow U / eps everywhere, p = 0: a start that the first step projects.
  void initialize(CellView porosity);

  // One gas step with the porosity at the new time and the particles' coupling fields (per cell,
  // per unit volume): solid_fraction = sum V_i / dV (passed as such, not as 1 - eps, which would
  // lose its digits in dilute cells), drag_coefficient B, drag_source S = sum beta v / dV. The
  // first step after initialize() takes d(eps)/dt = 0.
  GasStepReport step(CellView porosity, CellView solid_fraction, CellView drag_coefficient, CellVecView drag_source);

  const GasParameters& parameters() const { return params_; }
  const GasGrid& grid() const { return params_.grid; }
  CellView porosity() const { return eps_; }
  CellView pressure() const { return p_; }
  Kokkos::View<double*, memory_space> face_velocity(int d) const { return u_[d]; }
  // The pressure gradient on faces normal to d (interior faces; 0 elsewhere), for the particles.
  Kokkos::View<double*, memory_space> face_pressure_gradient(int d) const { return grad_p_[d]; }
  // The solid fraction s the gas used on faces normal to d (the adjoint of the particle reading).
  Kokkos::View<double*, memory_space> face_solid_fraction(int d) const { return solid_face_[d]; }
  Kokkos::View<double*, memory_space> face_drag_coefficient(int d) const { return drag_face_[d]; }
  Kokkos::View<double*, memory_space> face_drag_source(int d) const { return source_face_[d]; }
  // The momentum control volume of each face in cell volumes: 1.5 for the interior face next to
  // a boundary (it reaches to the boundary and takes the boundary cell's particles), 1 elsewhere,
  // 0 on boundary faces. The coefficients above are per unit volume of it.
  Kokkos::View<double*, memory_space> face_volume_factor(int d) const { return volume_factor_[d]; }

  // Mean of the pressure over the cells of each layer k = 0..nz-1 [Pa] (all x, y), reproducibly summed.
  std::vector<double> layer_mean_pressures() const;
  // Superficial velocity eps u_z averaged over the faces of z-face layer m [m/s].
  double layer_superficial_velocity(int m) const;
  // A new superficial velocity at the distributor from the next step on (a velocity sweep).
  void set_superficial_velocity(double U) {
    params_.superficial_velocity = U;
    if (turbulence_) turbulence_->set_inlet_velocity(U);
  }
  double time() const { return time_; }
  long long steps() const { return steps_; }
  // For a restart: the state a checkpoint holds.
  void set_state(double time, long long steps, bool have_previous_porosity) {
    time_ = time;
    steps_ = steps;
    have_previous_ = have_previous_porosity;
  }
  CellView previous_porosity() const { return eps_prev_; }
  // The k-epsilon model of a turbulent run, nullptr when laminar.
  KEpsilonModel<ExecSpace>* turbulence() const { return turbulence_.get(); }

  // Phases of step(), public only because nvcc allows no device lambda in a private member.
  void face_coefficients(CellView solid_fraction, CellView drag_coefficient, CellVecView drag_source);
  void predict_velocity();
  void assemble_pressure_rhs();
  void correct_velocity();
  GasStepReport measure() const;
  int solve_pressure(double& relative_residual);
  void apply_pressure_operator(CellView x, CellView y) const;
  void factor_preconditioner();
  void precondition(CellView r, CellView z) const;
  void build_poisson_neighbors();

 private:
  GasParameters params_;
  CellView eps_, eps_prev_, p_;
  Kokkos::View<double*, memory_space> u_[3], u_hat_[3], a_[3], k_[3], grad_p_[3];
  Kokkos::View<double*, memory_space> solid_face_[3], drag_face_[3], source_face_[3], volume_factor_[3];
  CellView rhs_, diag_, r_, z_, dir_, q_, line_c_, line_d_, line_inverse_pivot_;
  Kokkos::View<double* [6], memory_space> stencil_;  // face coefficients per cell: -x, +x, -y, +y, -z, +z
  Kokkos::View<int* [6], memory_space> neighbor_;    // the cell across each of them, or -1
  std::shared_ptr<KEpsilonModel<ExecSpace>> turbulence_;
  double time_ = 0;
  long long steps_ = 0;
  bool have_previous_ = false;
};

}  // namespace fluidize
