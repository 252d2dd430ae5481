#include "fluid/gas_solver.hpp"

#include <cmath>
#include <stdexcept>

#include "core/backends.hpp"
#include "fluid/gas_stencils.hpp"
#include "kernels/parallel/deterministic_sum.hpp"

namespace fluidize {

using gas_detail::momentum_flux;
using gas_detail::face_porosity;
using gas_detail::flux_divergence;
using gas_detail::FaceTriple;
using gas_detail::shifted_face_value;
using gas_detail::variable_viscous_term;

namespace gas_detail {
// A reproducible dot product (the same bits on any thread count).
template <class ExecSpace, class V>
double dot(const char* label, int n, const V& u, const V& v) {
  return deterministic_sum<ExecSpace>(label, n, KOKKOS_LAMBDA(const int i) { return u(i) * v(i); });
}
}  // namespace gas_detail

template <class ExecSpace>
GasSolver<ExecSpace>::GasSolver(const GasParameters& params) : params_(params) {
  const GasGrid& g = params_.grid;
  if (!(g.nx >= 2 && g.nz >= 2 && g.ny >= 1) || (!g.periodic_y && g.ny < 2))
    throw std::invalid_argument("GasSolver: need nx >= 2, nz >= 2 and ny >= 1 (>= 2 without periodic y)");
  if (!(params_.dt > 0) || !(params_.density > 0) || !(params_.viscosity > 0))
    throw std::invalid_argument("GasSolver: dt, density and viscosity must be positive");
  const int n = g.num_cells();
  eps_ = CellView("gas.porosity", n);
  eps_prev_ = CellView("gas.porosity_previous", n);
  p_ = CellView("gas.pressure", n);
  rhs_ = CellView("gas.rhs", n);
  diag_ = CellView("gas.diag", n);
  r_ = CellView("gas.cg_r", n);
  z_ = CellView("gas.cg_z", n);
  dir_ = CellView("gas.cg_p", n);
  q_ = CellView("gas.cg_q", n);
  line_c_ = CellView("gas.line_c", n);
  stencil_ = Kokkos::View<double* [6], memory_space>("gas.poisson_stencil", n);
  neighbor_ = Kokkos::View<int* [6], memory_space>("gas.poisson_neighbors", n);
  build_poisson_neighbors();
  if (params_.k_epsilon)
    turbulence_ = std::make_shared<KEpsilonModel<ExecSpace>>(g, params_.density, params_.viscosity, params_.dt,
                                                             params_.superficial_velocity, params_.turbulence);
  line_d_ = CellView("gas.line_d", n);
  line_inverse_pivot_ = CellView("gas.line_inverse_pivot", n);
  for (int d = 0; d < 3; ++d) {
    const int nf = g.num_faces(d);
    u_[d] = Kokkos::View<double*, memory_space>("gas.velocity", nf);
    u_hat_[d] = Kokkos::View<double*, memory_space>("gas.velocity_predicted", nf);
    a_[d] = Kokkos::View<double*, memory_space>("gas.projection_coefficient", nf);
    k_[d] = Kokkos::View<double*, memory_space>("gas.poisson_coefficient", nf);
    grad_p_[d] = Kokkos::View<double*, memory_space>("gas.face_pressure_gradient", nf);
    solid_face_[d] = Kokkos::View<double*, memory_space>("gas.face_solid_fraction", nf);
    drag_face_[d] = Kokkos::View<double*, memory_space>("gas.face_drag_coefficient", nf);
    source_face_[d] = Kokkos::View<double*, memory_space>("gas.face_drag_source", nf);
    volume_factor_[d] = Kokkos::View<double*, memory_space>("gas.face_volume_factor", nf);
  }
}

// The cells across the lower and upper face along each axis; -1 beyond the box (the walls and
// the distributor carry no coefficient, the open top a Dirichlet one), and none for a single
// periodic cell, whose two faces are one.
template <class ExecSpace>
void GasSolver<ExecSpace>::build_poisson_neighbors() {
  const auto neighbor = neighbor_;
  const GasGrid grid = params_.grid;
  Kokkos::parallel_for(
      "gas::poisson_neighbors", Kokkos::RangePolicy<ExecSpace>(0, grid.num_cells()), KOKKOS_LAMBDA(const int cell) {
        int c[3];
        grid.cell_coords(cell, c[0], c[1], c[2]);
        for (int d = 0; d < 3; ++d)
          for (int side = 0; side < 2; ++side) {
            const int m = grid.neighbor_index(d, c[d], side == 0 ? -1 : +1);
            int nb[3] = {c[0], c[1], c[2]};
            nb[d] = m;
            const bool single = grid.periodic(d) && grid.cells_along(d) == 1;
            neighbor(cell, 2 * d + side) = (m < 0 || single) ? -1 : grid.cell(nb[0], nb[1], nb[2]);
          }
      });
}

template <class ExecSpace>
void GasSolver<ExecSpace>::initialize(CellView porosity) {
  Kokkos::deep_copy(eps_, porosity);
  Kokkos::deep_copy(eps_prev_, porosity);
  Kokkos::deep_copy(p_, 0.0);
  for (int d = 0; d < 3; ++d) Kokkos::deep_copy(u_[d], 0.0);
  const GasGrid g = params_.grid;
  const double U = params_.superficial_velocity;
  const auto w = u_[2];
  const auto eps = eps_;
  Kokkos::parallel_for(
      "gas::initial_plug_flow", Kokkos::RangePolicy<ExecSpace>(0, g.num_faces(2)), KOKKOS_LAMBDA(const int f) {
        int c[3];
        g.face_coords(2, f, c[0], c[1], c[2]);
        const double e = face_porosity(g, eps, 2, c);
        w(f) = e > 0 ? U / e : 0.0;
      });
  if (turbulence_) turbulence_->initialize();
  time_ = 0;
  steps_ = 0;
  have_previous_ = false;
}

// B, S and s on the interior faces, the adjoint of the particles' reading
// (gas_detail::cell_velocity_stencil): a cell's B goes to each of its interior faces with 1/count of
// its stencil times eps_f / eps_c, and the part of the drag on the known faces' flux, B U / eps_c
// / count, is moved into S. S and s are shared among the cell's interior faces. A cell beside a
// boundary has one interior face along that axis, which takes its whole share of S and s: that
// face's momentum control volume reaches to the boundary (volume factor w = sum of the shares, 1.5
// there, 1 inside), so the per-volume coefficients are the shares' weighted means (a true solid
// fraction) and the force the face receives, w dV (B u - S), sums to exactly what the particles got.
template <class ExecSpace>
void GasSolver<ExecSpace>::face_coefficients(CellView solid_fraction, CellView drag_coefficient,
                                             CellVecView drag_source) {
  const GasGrid g = params_.grid;
  const auto eps = eps_;
  const double U = params_.superficial_velocity;
  for (int d = 0; d < 3; ++d) {
    const auto solid = solid_face_[d];
    const auto drag = drag_face_[d];
    const auto source = source_face_[d];
    const auto weight = volume_factor_[d];
    Kokkos::parallel_for(
        "gas::face_coupling_coefficients", Kokkos::RangePolicy<ExecSpace>(0, g.num_faces(d)),
        KOKKOS_LAMBDA(const int f) {
          int c[3];
          g.face_coords(d, f, c[0], c[1], c[2]);
          double s = 0, b = 0, src = 0, w = 0;
          if (g.face_kind(d, c[d]) == FaceKind::interior) {
            int below[3] = {c[0], c[1], c[2]};
            below[d] = g.cell_below_face(d, c[d]);
            const int cells[2] = {g.cell(below[0], below[1], below[2]), g.cell(c[0], c[1], c[2])};
            const int* coords[2] = {below, c};
            const int count = cells[0] == cells[1] ? 1 : 2;
            for (int t = 0; t < count; ++t) {
              const int cell = cells[t];
              const gas_detail::CellVelocityStencil st = gas_detail::cell_velocity_stencil(g, eps, d, coords[t], U);
              const double share = 1.0 / st.interior;  // of S and s
              const double reading = 1.0 / st.count;
              for (int k = 0; k < st.interior; ++k)
                if (st.position[k] == c[d]) b += reading * st.factor[k] * drag_coefficient(cell);
              const double known = eps(cell) > 0 ? st.known_flux / eps(cell) : 0.0;
              s += share * solid_fraction(cell);
              src += share * (drag_source(cell, d) - reading * drag_coefficient(cell) * known);
              w += share;
            }
          }
          solid(f) = w > 0 ? s / w : 0.0;
          drag(f) = w > 0 ? b / w : 0.0;
          source(f) = w > 0 ? src / w : 0.0;
          weight(f) = w;
        });
  }
}

template <class ExecSpace>
void GasSolver<ExecSpace>::predict_velocity() {
  const GasGrid g = params_.grid;
  const double rho = params_.density, mu = params_.viscosity, dt = params_.dt, U = params_.superficial_velocity;
  const double gravity[3] = {params_.gravity.x, params_.gravity.y, params_.gravity.z};
  const FaceTriple<Kokkos::View<double*, memory_space>> vel{u_[0], u_[1], u_[2]};
  const auto eps = eps_, eps_prev = eps_prev_;
  const bool turbulent = static_cast<bool>(turbulence_);
  const CellView mu_t = turbulent ? turbulence_->turbulent_viscosity() : CellView();
  const CellView k_t = turbulent ? turbulence_->kinetic_energy() : CellView();
  const gas_detail::LogLawWall wall = turbulent ? turbulence_->wall_law() : gas_detail::LogLawWall{};
  for (int d = 0; d < 3; ++d) {
    const auto ud = u_[d];
    const auto uh = u_hat_[d];
    const auto a = a_[d];
    const auto kf = k_[d];
    const auto solid = solid_face_[d];
    const auto drag = drag_face_[d];
    const auto source = source_face_[d];
    const double g_d = gravity[d];
    const double hd = g.spacing(d);
    Kokkos::parallel_for(
        "gas::predict_velocity", Kokkos::RangePolicy<ExecSpace>(0, g.num_faces(d)), KOKKOS_LAMBDA(const int f) {
          int c[3];
          g.face_coords(d, f, c[0], c[1], c[2]);
          const FaceKind kind = g.face_kind(d, c[d]);
          if (kind != FaceKind::interior) {
            // Boundary faces: fixed values (the open top is set from its neighbour afterwards).
            uh(f) = kind == FaceKind::inflow ? U / eps(g.cell(c[0], c[1], c[2])) : 0.0;
            a(f) = 0;
            kf(f) = 0;
            return;
          }
          const double phi = ud(f);
          const double eps_f = face_porosity(g, eps, d, c);
          const double eps_old = face_porosity(g, eps_prev, d, c);
          double advection = 0, laplacian = 0;
          for (int e = 0; e < 3; ++e) {
            const double he = g.spacing(e);
            advection += (momentum_flux(g, eps_prev, vel, d, c, e, +1) - momentum_flux(g, eps_prev, vel, d, c, e, -1)) / he;
            if (!turbulent) {
              const double lower = shifted_face_value(g, ud, d, c, e, -1);
              const double upper = shifted_face_value(g, ud, d, c, e, +1);
              laplacian += (upper - 2 * phi + lower) / (he * he);
            }
          }
          const double viscous =
              turbulent ? eps_f * variable_viscous_term(g, ud, mu_t, k_t, wall, mu, d, c) : mu * eps_f * laplacian;
          // Conservative form: d(rho eps u)/dt + div(rho eps u u), fluxes with the old porosity.
          const double inertia = rho * eps_f / dt;
          const double denominator = inertia + drag(f);
          uh(f) = (rho * eps_old / dt * phi - rho * advection + viscous + source(f) + rho * eps_f * g_d) /
                  denominator;
          a(f) = (1 - solid(f)) / denominator;
          kf(f) = eps_f * a(f) / (hd * hd);
        });
  }
  // The open top: zero-gradient prediction, and the pure-gas projection coefficient over the half
  // cell between the top cell's centre and the fixed-pressure plane.
  const auto wh = u_hat_[2];
  const auto a = a_[2];
  const auto kf = k_[2];
  const double hz = g.h.z;
  const int nz = g.nz;
  Kokkos::parallel_for(
      "gas::predict_outflow", Kokkos::RangePolicy<ExecSpace>(0, g.nx * g.ny), KOKKOS_LAMBDA(const int t) {
        const int i = t % g.nx, j = t / g.nx;
        const int top = g.face(2, i, j, nz);
        a(top) = dt / rho;
        wh(top) = wh(g.face(2, i, j, nz - 1));
        kf(top) = 2 * eps(g.cell(i, j, nz - 1)) * a(top) / (hz * hz);
      });
}

template <class ExecSpace>
void GasSolver<ExecSpace>::assemble_pressure_rhs() {
  const GasGrid g = params_.grid;
  const double dt = params_.dt;
  const FaceTriple<Kokkos::View<double*, memory_space>> uh{u_hat_[0], u_hat_[1], u_hat_[2]};
  const FaceTriple<Kokkos::View<double*, memory_space>> kf{k_[0], k_[1], k_[2]};
  const auto eps = eps_, eps_prev = eps_prev_, rhs = rhs_, diag = diag_;
  const auto stencil = stencil_;
  Kokkos::deep_copy(stencil, 0.0);
  Kokkos::parallel_for(
      "gas::pressure_rhs", Kokkos::RangePolicy<ExecSpace>(0, g.num_cells()), KOKKOS_LAMBDA(const int cell) {
        int c[3];
        g.cell_coords(cell, c[0], c[1], c[2]);
        double diagonal = 0;
        for (int d = 0; d < 3; ++d) {
          int hi[3] = {c[0], c[1], c[2]};
          hi[d] = g.face_above_cell(d, c[d]);
          const int f_lo = g.face(d, c[0], c[1], c[2]), f_hi = g.face(d, hi[0], hi[1], hi[2]);
          if (f_lo == f_hi) continue;  // a single periodic cell: no coupling across it
          diagonal += kf[d](f_lo) + kf[d](f_hi);
          stencil(cell, 2 * d) = kf[d](f_lo);
          stencil(cell, 2 * d + 1) = kf[d](f_hi);
        }
        rhs(cell) = -(eps(cell) - eps_prev(cell)) / dt - flux_divergence(g, eps, uh, c);
        diag(cell) = diagonal > 0 ? diagonal : 1.0;
      });
}

// y = A x with A x = sum over faces of k_f (x_c - x_neighbour); the open top's neighbour is the
// fixed pressure 0. The face coefficients and neighbours are gathered per cell once per step
// (assemble_pressure_rhs, and the constructor for the neighbours).
template <class ExecSpace>
void GasSolver<ExecSpace>::apply_pressure_operator(CellView x, CellView y) const {
  const auto stencil = stencil_;
  const auto neighbor = neighbor_;
  Kokkos::parallel_for(
      "gas::pressure_operator", Kokkos::RangePolicy<ExecSpace>(0, params_.grid.num_cells()),
      KOKKOS_LAMBDA(const int cell) {
        const double xc = x(cell);
        double sum = 0;
        for (int s = 0; s < 6; ++s) {
          const int nb = neighbor(cell, s);
          sum += stencil(cell, s) * (xc - (nb >= 0 ? x(nb) : 0.0));
        }
        y(cell) = sum;
      });
}

// z = M^-1 r with M the operator's diagonal and its couplings along z: one tridiagonal solve
// (Thomas) per column of cells. M is symmetric and diagonally dominant, hence positive definite,
// and it takes the tall direction's coupling, which a point-Jacobi leaves to the iterations, out
// of the conditioning: the seed's 20 x 160 grid converges in a few tens of iterations.
// M changes once per gas step, so its elimination is done once (factor_preconditioner) and each
// CG iteration only substitutes: the per-cell recurrence is then a multiply-add chain, where the
// elimination had two dependent divisions per cell in it.
namespace gas_detail {
// The preconditioner's coupling between cells k - 1 and k of the z-line (i, j): minus the
// coefficient of the face between them; none below the first cell or above the last.
template <class FaceView>
KOKKOS_INLINE_FUNCTION double z_line_coupling(const GasGrid& g, const FaceView& kz, int i, int j, int k) {
  return k > 0 && k < g.nz ? -kz(g.face(2, i, j, k)) : 0.0;
}
}  // namespace gas_detail
using gas_detail::z_line_coupling;

template <class ExecSpace>
void GasSolver<ExecSpace>::factor_preconditioner() {
  const GasGrid g = params_.grid;
  const auto kz = k_[2];
  const auto diag = diag_;
  const auto cp = line_c_, inverse_pivot = line_inverse_pivot_;
  Kokkos::parallel_for(
      "gas::line_preconditioner_factor", Kokkos::RangePolicy<ExecSpace>(0, g.nx * g.ny), KOKKOS_LAMBDA(const int t) {
        const int i = t % g.nx, j = t / g.nx;
        double previous_c = 0;
        for (int k = 0; k < g.nz; ++k) {
          const int cell = g.cell(i, j, k);
          const double inverse_m = 1.0 / (diag(cell) - z_line_coupling(g, kz, i, j, k) * previous_c);
          previous_c = z_line_coupling(g, kz, i, j, k + 1) * inverse_m;
          cp(cell) = previous_c;
          inverse_pivot(cell) = inverse_m;
        }
      });
}

template <class ExecSpace>
void GasSolver<ExecSpace>::precondition(CellView r, CellView z) const {
  const GasGrid g = params_.grid;
  const auto kz = k_[2];
  const auto cp = line_c_, dp = line_d_, inverse_pivot = line_inverse_pivot_;
  Kokkos::parallel_for(
      "gas::line_preconditioner", Kokkos::RangePolicy<ExecSpace>(0, g.nx * g.ny), KOKKOS_LAMBDA(const int t) {
        const int i = t % g.nx, j = t / g.nx;
        double previous_d = 0;
        for (int k = 0; k < g.nz; ++k) {
          const int cell = g.cell(i, j, k);
          previous_d = (r(cell) - z_line_coupling(g, kz, i, j, k) * previous_d) * inverse_pivot(cell);
          dp(cell) = previous_d;
        }
        double next = 0;
        for (int k = g.nz - 1; k >= 0; --k) {
          const int cell = g.cell(i, j, k);
          next = dp(cell) - cp(cell) * next;
          z(cell) = next;
        }
      });
}

template <class ExecSpace>
int GasSolver<ExecSpace>::solve_pressure(double& relative_residual) {
  const int n = params_.grid.num_cells();
  const auto x = p_, b = rhs_, r = r_, z = z_, dir = dir_, q = q_;
  auto dot = [n](const char* label, CellView u, CellView v) { return gas_detail::dot<ExecSpace>(label, n, u, v); };
  using Policy = Kokkos::RangePolicy<ExecSpace>;
  apply_pressure_operator(x, q);
  Kokkos::parallel_for(
      "gas::cg_init", Policy(0, n), KOKKOS_LAMBDA(const int i) {
        r(i) = b(i) - q(i);
      });
  precondition(r, z);
  Kokkos::parallel_for(
      "gas::cg_first_direction", Policy(0, n), KOKKOS_LAMBDA(const int i) { dir(i) = z(i); });
  // The residual is judged against the flux terms themselves, not against b alone, which is
  // tiny in a steady flow.
  const double b_norm = std::sqrt(dot("gas::cg_bb", b, b));
  const double scale = b_norm + std::sqrt(dot("gas::cg_qq", q, q));
  const double target = params_.cg_tolerance * (scale > 0 ? scale : 1.0);
  double rz = dot("gas::cg_rz", r, z);
  double r_norm = std::sqrt(dot("gas::cg_rr", r, r));
  int it = 0;
  while (r_norm > target && it < params_.cg_max_iterations) {
    apply_pressure_operator(dir, q);
    const double alpha = rz / dot("gas::cg_pq", dir, q);
    Kokkos::parallel_for(
        "gas::cg_update", Policy(0, n), KOKKOS_LAMBDA(const int i) {
          x(i) += alpha * dir(i);
          r(i) -= alpha * q(i);
        });
    precondition(r, z);
    r_norm = std::sqrt(dot("gas::cg_rr", r, r));
    const double rz_new = dot("gas::cg_rz", r, z);
    const double beta = rz_new / rz;
    rz = rz_new;
    Kokkos::parallel_for(
        "gas::cg_direction", Policy(0, n), KOKKOS_LAMBDA(const int i) { dir(i) = z(i) + beta * dir(i); });
    ++it;
  }
  relative_residual = scale > 0 ? r_norm / scale : r_norm;
  return it;
}

template <class ExecSpace>
void GasSolver<ExecSpace>::correct_velocity() {
  const GasGrid g = params_.grid;
  const auto p = p_;
  for (int d = 0; d < 3; ++d) {
    const auto u = u_[d], uh = u_hat_[d], a = a_[d], grad = grad_p_[d];
    const double hd = g.spacing(d);
    Kokkos::parallel_for(
        "gas::correct_velocity", Kokkos::RangePolicy<ExecSpace>(0, g.num_faces(d)), KOKKOS_LAMBDA(const int f) {
          int c[3];
          g.face_coords(d, f, c[0], c[1], c[2]);
          const FaceKind kind = g.face_kind(d, c[d]);
          int below[3] = {c[0], c[1], c[2]};
          below[d] = g.cell_below_face(d, c[d]);
          double gradient = 0;
          if (kind == FaceKind::interior)
            gradient = (p(g.cell(c[0], c[1], c[2])) - p(g.cell(below[0], below[1], below[2]))) / hd;
          else if (kind == FaceKind::outflow)
            gradient = (0.0 - p(g.cell(below[0], below[1], below[2]))) / (0.5 * hd);
          u(f) = uh(f) - a(f) * gradient;
          grad(f) = kind == FaceKind::interior ? gradient : 0.0;
        });
  }
}

template <class ExecSpace>
GasStepReport GasSolver<ExecSpace>::measure() const {
  GasStepReport report;
  const GasGrid g = params_.grid;
  const double dt = params_.dt;
  const FaceTriple<Kokkos::View<double*, memory_space>> vel{u_[0], u_[1], u_[2]};
  const auto eps = eps_, eps_prev = eps_prev_;
  double residual = 0;
  Kokkos::parallel_reduce(
      "gas::continuity_residual", Kokkos::RangePolicy<ExecSpace>(0, g.num_cells()),
      KOKKOS_LAMBDA(const int cell, double& m) {
        int c[3];
        g.cell_coords(cell, c[0], c[1], c[2]);
        const double value = kx::abs((eps(cell) - eps_prev(cell)) / dt + flux_divergence(g, eps, vel, c));
        if (!(value <= m)) m = value;  // a NaN wins, so it is seen
      },
      Kokkos::Max<double>(residual));
  report.continuity_residual = residual;
  double cfl = 0;
  for (int d = 0; d < 3; ++d) {
    const auto u = u_[d];
    const double factor = dt / g.spacing(d);
    double m_d = 0;
    Kokkos::parallel_reduce(
        "gas::cfl", Kokkos::RangePolicy<ExecSpace>(0, g.num_faces(d)),
        KOKKOS_LAMBDA(const int f, double& m) {
          const double value = kx::abs(u(f)) * factor;
          if (!(value <= m)) m = value;
        },
        Kokkos::Max<double>(m_d));
    cfl = std::fmax(cfl, m_d);
  }
  report.max_cfl = cfl;
  return report;
}

template <class ExecSpace>
GasStepReport GasSolver<ExecSpace>::step(CellView porosity, CellView solid_fraction, CellView drag_coefficient,
                                         CellVecView drag_source) {
  if (have_previous_) Kokkos::deep_copy(eps_prev_, eps_);
  Kokkos::deep_copy(eps_, porosity);
  if (!have_previous_) Kokkos::deep_copy(eps_prev_, eps_);
  face_coefficients(solid_fraction, drag_coefficient, drag_source);
  predict_velocity();
  assemble_pressure_rhs();
  factor_preconditioner();
  double relative = 0;
  const int iterations = solve_pressure(relative);
  correct_velocity();
  GasStepReport report = measure();
  if (turbulence_) report.turbulence = turbulence_->advance(eps_prev_, eps_, u_);
  report.cg_iterations = iterations;
  report.cg_relative_residual = relative;
  report.cg_converged = relative <= params_.cg_tolerance;
  time_ += params_.dt;
  ++steps_;
  have_previous_ = true;
  return report;
}

// One kernel for all layers, each summed in index order by one thread: the same bits on any
// thread count, and one copy to the host instead of a reduction per layer.
template <class ExecSpace>
std::vector<double> GasSolver<ExecSpace>::layer_mean_pressures() const {
  const GasGrid g = params_.grid;
  const int n = g.nx * g.ny;
  const auto p = p_;
  Kokkos::View<double*, memory_space> means("gas.layer_pressure", g.nz);
  Kokkos::parallel_for(
      "gas::layer_pressure", Kokkos::RangePolicy<ExecSpace>(0, g.nz), KOKKOS_LAMBDA(const int k) {
        double sum = 0;
        for (int t = 0; t < n; ++t) sum += p(g.cell(t % g.nx, t / g.nx, k));
        means(k) = sum / n;
      });
  auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), means);
  return std::vector<double>(host.data(), host.data() + g.nz);
}

template <class ExecSpace>
double GasSolver<ExecSpace>::layer_superficial_velocity(int m) const {
  const GasGrid g = params_.grid;
  const int n = g.nx * g.ny;
  const auto w = u_[2];
  const auto eps = eps_;
  return deterministic_sum<ExecSpace>("gas::layer_superficial_velocity", n, KOKKOS_LAMBDA(const int t) {
           const int c[3] = {t % g.nx, t / g.nx, m};
           return face_porosity(g, eps, 2, c) * w(g.face(2, c[0], c[1], c[2]));
         }) /
         n;
}

#define FLUIDIZE_INSTANTIATE(Space) template class GasSolver<Space>;
FLUIDIZE_FOR_EACH_BACKEND(FLUIDIZE_INSTANTIATE)
#undef FLUIDIZE_INSTANTIATE

}  // namespace fluidize
