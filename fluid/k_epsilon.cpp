#include "fluid/k_epsilon.hpp"

#include <cmath>
#include <stdexcept>

#include "core/backends.hpp"
#include "core/kokkos_compat.hpp"
#include "fluid/gas_stencils.hpp"

namespace fluidize {

namespace k_epsilon_detail {

// The interstitial d-velocity at the centre of cell c: the mean of its two d-faces.
template <class V>
KOKKOS_INLINE_FUNCTION double cell_velocity(const GasGrid& g, const V& ud, int d, const int c[3]) {
  int hi[3] = {c[0], c[1], c[2]};
  hi[d] = g.face_above_cell(d, c[d]);
  return 0.5 * (ud(g.face(d, c[0], c[1], c[2])) + ud(g.face(d, hi[0], hi[1], hi[2])));
}

// d(u_d)/d(x_e) at the centre of cell c for e != d: central differences of the cell-centre
// velocities; beyond a wall or the distributor the tangential velocity is mirrored (no slip at the
// face), beyond the open top it has zero gradient.
template <class V>
KOKKOS_INLINE_FUNCTION double cross_derivative(const GasGrid& g, const V& ud, int d, int e, const int c[3]) {
  if (g.periodic(e) && g.cells_along(e) == 1) return 0;
  const double centre = cell_velocity(g, ud, d, c);
  double side[2];
  for (int s = 0; s < 2; ++s) {
    const int m = g.neighbor_index(e, c[e], s == 0 ? -1 : +1);
    if (m < 0) {
      side[s] = (e == 2 && s == 1) ? centre : -centre;
    } else {
      int nb[3] = {c[0], c[1], c[2]};
      nb[e] = m;
      side[s] = cell_velocity(g, ud, d, nb);
    }
  }
  return (side[1] - side[0]) / (2 * g.spacing(e));
}

template <class V>
KOKKOS_INLINE_FUNCTION double strain_squared(const GasGrid& g, const V* u, const int c[3]) {
  double normal = 0, shear = 0;
  double grad[3][3];
  for (int d = 0; d < 3; ++d) {
    int hi[3] = {c[0], c[1], c[2]};
    hi[d] = g.face_above_cell(d, c[d]);
    const int lo_face = g.face(d, c[0], c[1], c[2]), hi_face = g.face(d, hi[0], hi[1], hi[2]);
    grad[d][d] = lo_face == hi_face ? 0.0 : (u[d](hi_face) - u[d](lo_face)) / g.spacing(d);
    normal += grad[d][d] * grad[d][d];
    for (int e = 0; e < 3; ++e)
      if (e != d) grad[d][e] = cross_derivative(g, u[d], d, e, c);
  }
  for (int d = 0; d < 3; ++d)
    for (int e = d + 1; e < 3; ++e) shear += (grad[d][e] + grad[e][d]) * (grad[d][e] + grad[e][d]);
  return 2 * normal + shear;
}

// Net transport of a cell-centred quantity phi out of cell c per unit volume: upwind advection
// with the continuity fluxes eps u minus the diffusion eps Gamma grad phi (Gamma = nu + nu_t/sigma
// at interior faces; no diffusive flux through walls, the distributor or the open top).
template <class C, class V>
KOKKOS_INLINE_FUNCTION double net_outflow(const GasGrid& g, const C& eps, const V* u, const C& phi, const C& mu_t,
                                          double nu, double inv_rho_sigma, double phi_inlet, const int c[3]) {
  const int cell = g.cell(c[0], c[1], c[2]);
  double total = 0;
  for (int d = 0; d < 3; ++d) {
    int hi[3] = {c[0], c[1], c[2]};
    hi[d] = g.face_above_cell(d, c[d]);
    if (g.face(d, c[0], c[1], c[2]) == g.face(d, hi[0], hi[1], hi[2])) continue;
    for (int s = 0; s < 2; ++s) {
      const int* f = s == 0 ? c : hi;
      const FaceKind kind = g.face_kind(d, f[d]);
      if (kind == FaceKind::wall) continue;
      const double flux = gas_detail::continuity_flux(g, eps, u[d], d, f);
      const double sign = s == 0 ? -1.0 : 1.0;  // outward
      double advected = 0, diffusive = 0;
      if (kind == FaceKind::interior) {
        int nb[3] = {c[0], c[1], c[2]};
        nb[d] = g.neighbor_index(d, c[d], s == 0 ? -1 : +1);
        const int other = g.cell(nb[0], nb[1], nb[2]);
        const int below = s == 0 ? other : cell, above = s == 0 ? cell : other;
        advected = flux * (flux > 0 ? phi(below) : phi(above));
        const double gamma = nu + 0.5 * (mu_t(below) + mu_t(above)) * inv_rho_sigma;
        diffusive = gas_detail::face_porosity(g, eps, d, f) * gamma * (phi(above) - phi(below)) / g.spacing(d);
      } else if (kind == FaceKind::inflow) {
        advected = flux * (flux > 0 ? phi_inlet : phi(cell));
      } else {  // the open top: zero gradient
        advected = flux * phi(cell);
      }
      total += sign * (advected - diffusive) / g.spacing(d);
    }
  }
  return total;
}

}  // namespace k_epsilon_detail

template <class ExecSpace>
KEpsilonModel<ExecSpace>::KEpsilonModel(const GasGrid& grid, double density, double viscosity, double dt,
                                        double superficial_velocity, const KEpsilonParameters& params)
    : grid_(grid), rho_(density), mu_(viscosity), dt_(dt), U_(superficial_velocity), params_(params) {
  if (!(params_.inlet_intensity > 0) || !(params_.inlet_length_scale >= 0) || !(params_.viscosity_limit > 0))
    throw std::invalid_argument("KEpsilonModel: inlet intensity, length scale and viscosity limit must be positive");
  if (params_.inlet_length_scale == 0) params_.inlet_length_scale = 0.07 * grid_.nx * grid_.h.x;
  set_inlet_velocity(U_);
  // The predictor's explicit viscous term is stable for dt (mu + mu_t)/rho sum(2/h^2) <= 1 over the
  // axes with neighbours.
  double stiffness = 0;
  for (int d = 0; d < 3; ++d)
    if (!(grid_.periodic(d) && grid_.cells_along(d) == 1)) stiffness += 2 / (grid_.spacing(d) * grid_.spacing(d));
  mu_t_max_ = std::fmax(0.0, params_.viscosity_limit * rho_ / (dt_ * stiffness) - mu_);
  const int n = grid_.num_cells();
  k_ = CellView("gas.turbulent_kinetic_energy", n);
  e_ = CellView("gas.turbulent_dissipation", n);
  mu_t_ = CellView("gas.turbulent_viscosity", n);
  k_next_ = CellView("gas.turbulent_kinetic_energy_next", n);
  e_next_ = CellView("gas.turbulent_dissipation_next", n);
  strain_ = CellView("gas.strain_rate_squared", n);
}

template <class ExecSpace>
void KEpsilonModel<ExecSpace>::set_inlet_velocity(double superficial_velocity) {
  U_ = superficial_velocity;
  k_in_ = 1.5 * (params_.inlet_intensity * U_) * (params_.inlet_intensity * U_);
  e_in_ = std::pow(params_.c_mu, 0.75) * std::pow(k_in_, 1.5) / params_.inlet_length_scale;
}

template <class ExecSpace>
gas_detail::LogLawWall KEpsilonModel<ExecSpace>::wall_law() const {
  gas_detail::LogLawWall wall;
  wall.enabled = params_.wall_functions;
  wall.density = rho_;
  wall.viscosity = mu_;
  wall.c_mu_quarter = std::pow(params_.c_mu, 0.25);
  wall.kappa = params_.kappa;
  return wall;
}

template <class ExecSpace>
void KEpsilonModel<ExecSpace>::initialize() {
  Kokkos::deep_copy(k_, k_in_);
  Kokkos::deep_copy(e_, e_in_);
  update_viscosity();
}

template <class ExecSpace>
void KEpsilonModel<ExecSpace>::set_state(CellView k, CellView e) {
  Kokkos::deep_copy(k_, k);
  Kokkos::deep_copy(e_, e);
  update_viscosity();
}

template <class ExecSpace>
TurbulenceReport KEpsilonModel<ExecSpace>::update_viscosity() {
  const auto k = k_, e = e_, mu_t = mu_t_;
  const double c_mu_rho = params_.c_mu * rho_, limit = mu_t_max_;
  const auto policy = Kokkos::RangePolicy<ExecSpace>(0, grid_.num_cells());
  Kokkos::parallel_for(
      "gas::turbulent_viscosity", policy, KOKKOS_LAMBDA(const int cell) {
        const double value = c_mu_rho * k(cell) * k(cell) / e(cell);
        mu_t(cell) = value <= limit ? value : limit;  // a NaN is held too, and counted below
      });
  double max_mu_t = 0;
  Kokkos::parallel_reduce(
      "gas::turbulent_viscosity_max", policy,
      KOKKOS_LAMBDA(const int cell, double& m) {
        const double value = c_mu_rho * k(cell) * k(cell) / e(cell);
        if (!(value <= m)) m = value;
      },
      Kokkos::Max<double>(max_mu_t));
  int limited = 0;
  Kokkos::parallel_reduce(
      "gas::turbulent_viscosity_limited", policy,
      KOKKOS_LAMBDA(const int cell, int& count) {
        if (!(c_mu_rho * k(cell) * k(cell) / e(cell) <= limit)) ++count;
      },
      limited);
  TurbulenceReport report;
  report.max_viscosity_ratio = max_mu_t / mu_;
  report.limited_cells = limited;
  return report;
}

template <class ExecSpace>
void KEpsilonModel<ExecSpace>::strain_rate_squared(const FaceView velocity[3], CellView out) const {
  const GasGrid g = grid_;
  const FaceView u[3] = {velocity[0], velocity[1], velocity[2]};
  Kokkos::parallel_for(
      "gas::strain_rate", Kokkos::RangePolicy<ExecSpace>(0, g.num_cells()), KOKKOS_LAMBDA(const int cell) {
        int c[3];
        g.cell_coords(cell, c[0], c[1], c[2]);
        out(cell) = k_epsilon_detail::strain_squared(g, u, c);
      });
}

template <class ExecSpace>
TurbulenceReport KEpsilonModel<ExecSpace>::advance(CellView porosity_old, CellView porosity_new,
                                                   const FaceView velocity[3]) {
  strain_rate_squared(velocity, strain_);
  const GasGrid g = grid_;
  const FaceView u[3] = {velocity[0], velocity[1], velocity[2]};
  const auto k = k_, e = e_, mu_t = mu_t_, k_next = k_next_, e_next = e_next_, strain = strain_;
  const auto eps_old = porosity_old, eps_new = porosity_new;
  const double dt = dt_, rho = rho_, nu = mu_ / rho_;
  const double inv_sk = 1 / (rho * params_.sigma_k), inv_se = 1 / (rho * params_.sigma_e);
  const double c1 = params_.c1, c2 = params_.c2, k_in = k_in_, e_in = e_in_;
  const double c_mu34 = std::pow(params_.c_mu, 0.75), kappa = params_.kappa;
  const bool wall_functions = params_.wall_functions;
  const gas_detail::LogLawWall wall = wall_law();
  // Floors keep e/k finite where the gas carries (almost) no turbulence, e.g. with no inflow.
  const double k_floor = std::fmax(1e-12 * k_in, 1e-14);
  const double e_floor = c_mu34 * std::pow(k_floor, 1.5) / params_.inlet_length_scale;
  Kokkos::parallel_for(
      "gas::k_epsilon", Kokkos::RangePolicy<ExecSpace>(0, g.num_cells()), KOKKOS_LAMBDA(const int cell) {
        int c[3];
        g.cell_coords(cell, c[0], c[1], c[2]);
        const bool beside_wall = (!g.periodic(0) && (c[0] == 0 || c[0] == g.nx - 1)) ||
                                 (!g.periodic(1) && (c[1] == 0 || c[1] == g.ny - 1));
        const bool x_wall = c[0] == 0 || c[0] == g.nx - 1;
        const double y_wall = 0.5 * (x_wall ? g.h.x : g.h.y);
        double production = mu_t(cell) * strain(cell) / rho;  // P / rho
        if (wall_functions && beside_wall) {
          // The wall's shear produces the wall cell's turbulence (the log law's tau_w dU/dy).
          const int normal = x_wall ? 0 : 1;
          double tangential = 0;
          for (int t = 0; t < 3; ++t) {
            if (t == normal) continue;
            const double v = k_epsilon_detail::cell_velocity(g, u[t], t, c);
            tangential += v * v;
          }
          const double tau = wall.shear(kx::sqrt(tangential), k(cell), y_wall);
          production = tau * tau / (kappa * rho * wall.friction_velocity(k(cell)) * y_wall) / rho;
        }
        const double rate = e(cell) / k(cell);                       // e / k
        const double out_k = k_epsilon_detail::net_outflow(g, eps_new, u, k, mu_t, nu, inv_sk, k_in, c);
        const double out_e = k_epsilon_detail::net_outflow(g, eps_new, u, e, mu_t, nu, inv_se, e_in, c);
        const double en = eps_new(cell);
        double k_new = (eps_old(cell) * k(cell) - dt * out_k + dt * en * production) / (en * (1 + dt * rate));
        double e_new = (eps_old(cell) * e(cell) - dt * out_e + dt * en * c1 * rate * production) /
                       (en * (1 + dt * c2 * rate));
        k_new = kx::fmax(k_new, k_floor);
        e_new = kx::fmax(e_new, e_floor);
        if (wall_functions && beside_wall) {
          e_new = kx::fmax(c_mu34 * k_new * kx::sqrt(k_new) / (kappa * y_wall), e_floor);
        }
        k_next(cell) = k_new;
        e_next(cell) = e_new;
      });
  Kokkos::deep_copy(k_, k_next_);
  Kokkos::deep_copy(e_, e_next_);
  return update_viscosity();
}

#define FLUIDIZE_INSTANTIATE(Space) template class KEpsilonModel<Space>;
FLUIDIZE_FOR_EACH_BACKEND(FLUIDIZE_INSTANTIATE)
#undef FLUIDIZE_INSTANTIATE

}  // namespace fluidize
