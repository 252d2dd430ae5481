#pragma once
// The standard k-epsilon model (Launder and Spalding) in the locally averaged form the seed uses,
// on the cell centres of the gas grid:
//   d(eps k)/dt + div(eps u k) = div(eps (nu + nu_t/sigma_k) grad k) + eps (P/rho - e)
//   d(eps e)/dt + div(eps u e) = div(eps (nu + nu_t/sigma_e) grad e) + eps e/k (C1 P/rho - C2 e)
//   mu_t = rho C_mu k^2 / e,   P = mu_t 2 S:S
// with eps the porosity, e the dissipation rate and S the strain rate of the gas's interstitial
// velocity. It gives the gas solver an effective viscosity mu + mu_t (docs/model.md section 5).
//
// Discretisation: conservative first-order upwind advection with the same continuity fluxes eps u
// the gas solver balances, explicit diffusion, sinks implicit (k and e stay positive). Boundaries:
// the distributor brings in k = 1.5 (I U)^2 and e = C_mu^(3/4) k^(3/2) / l; the open top and the
// walls pass no diffusive flux; in the cells beside a wall e is the log-layer value
// C_mu^(3/4) k^(3/2) / (kappa y_p) (standard wall functions for e; the momentum equation keeps its
// no-slip wall). The turbulent viscosity is held below what keeps the explicit viscous term of the
// gas step stable; the cells where that limit acts are counted, so a run can report them.
#include <Kokkos_Core.hpp>

#include "fluid/gas_grid.hpp"
#include "fluid/gas_stencils.hpp"

namespace fluidize {

struct KEpsilonParameters {
  double c_mu = 0.09, c1 = 1.44, c2 = 1.92, sigma_k = 1.0, sigma_e = 1.3, kappa = 0.41;
  double inlet_intensity = 0.05;   // I: inlet turbulence intensity (r.m.s. fluctuation / U)
  double inlet_length_scale = 0;   // l [m]; 0: 0.07 x the width (a channel's hydraulic scale)
  bool wall_functions = true;      // the log-layer e in the cells beside walls
  double viscosity_limit = 0.4;    // mu_t at most this fraction of the explicit viscous stability bound
};

struct TurbulenceReport {
  double max_viscosity_ratio = 0;  // max mu_t / mu over cells
  int limited_cells = 0;           // cells where mu_t was held at the stability limit
};

template <class ExecSpace>
class KEpsilonModel {
 public:
  using memory_space = typename ExecSpace::memory_space;
  using CellView = Kokkos::View<double*, memory_space>;
  using FaceView = Kokkos::View<double*, memory_space>;

  // grid, gas density and viscosity, the gas step, the superficial velocity at the distributor.
  KEpsilonModel(const GasGrid& grid, double density, double viscosity, double dt, double superficial_velocity,
                const KEpsilonParameters& params);

  // k and e at their inlet values everywhere (mu_t from them).
  void initialize();
  // A new superficial velocity at the distributor (a velocity sweep): new inlet k and e.
  void set_inlet_velocity(double superficial_velocity);
  // One gas step: advect, diffuse and produce/destroy k and e with the velocity u of the new time
  // level and the porosities before and after the step; then update mu_t.
  TurbulenceReport advance(CellView porosity_old, CellView porosity_new, const FaceView velocity[3]);

  // 2 S:S of the interstitial velocity per cell [1/s^2] (central differences of the face velocities,
  // ghost values mirrored at no-slip boundaries, zero gradient at the open top).
  void strain_rate_squared(const FaceView velocity[3], CellView out) const;

  CellView kinetic_energy() const { return k_; }
  CellView dissipation() const { return e_; }
  CellView turbulent_viscosity() const { return mu_t_; }
  double inlet_kinetic_energy() const { return k_in_; }
  double inlet_dissipation() const { return e_in_; }
  const KEpsilonParameters& parameters() const { return params_; }
  // The side walls' shear law for the gas momentum equation.
  gas_detail::LogLawWall wall_law() const;
  // For a restart and for tests: set k and e (mu_t follows).
  void set_state(CellView k, CellView e);
  TurbulenceReport update_viscosity();

 private:
  GasGrid grid_;
  double rho_, mu_, dt_, U_;
  KEpsilonParameters params_;
  double k_in_ = 0, e_in_ = 0, mu_t_max_ = 0;
  CellView k_, e_, mu_t_, k_next_, e_next_, strain_;
};

}  // namespace fluidize
