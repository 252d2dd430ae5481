#include "fluid/particle_gas_coupling.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/backends.hpp"
#include "core/quaternion.hpp"
#include "fluid/drag_laws.hpp"
#include "fluid/gas_stencils.hpp"
#include "kernels/parallel/csr_sort.hpp"
#include "kernels/parallel/deterministic_sum.hpp"

namespace fluidize {

namespace coupling_detail {

double radical_inverse(int i, int base) {
  double result = 0, scale = 1.0 / base;
  for (; i > 0; i /= base, scale /= base) result += (i % base) * scale;
  return result;
}

// `count` points of the Halton sequence (bases 2, 3, 5) mapped to [-1, 1]^3 that fall in the unit
// ball: a uniform, low-discrepancy sampling of its volume. Unlike a lattice it has no planes of
// points, so a particle crossing a face hands its volume over a few samples at a time.
std::vector<Vec3> unit_ball_samples(int count) {
  std::vector<Vec3> points;
  for (int i = 1; static_cast<int>(points.size()) < count; ++i) {
    const Vec3 p{2 * radical_inverse(i, 2) - 1, 2 * radical_inverse(i, 3) - 1, 2 * radical_inverse(i, 5) - 1};
    if (dot(p, p) <= 1) points.push_back(p);
  }
  return points;
}

KOKKOS_INLINE_FUNCTION int clamp_index(double t, int lo, int hi) {
  if (!(t >= lo)) return lo;  // also NaN
  if (t >= hi) return hi;
  return static_cast<int>(t);
}

KOKKOS_INLINE_FUNCTION int wrap_index(double t, int n) {
  if (!(kx::abs(t) < 1e9)) return 0;
  const int i = static_cast<int>(kx::floor(t));
  return ((i % n) + n) % n;
}

// The cell of stencil slot s (bits: x, y, z) of a particle whose stencil starts at base cell
// (i0, j0, k0).
KOKKOS_INLINE_FUNCTION int slot_cell(const GasGrid& g, int i0, int j0, int k0, int s) {
  const int i = i0 + (s & 1), k = k0 + ((s >> 2) & 1);
  int j = j0 + ((s >> 1) & 1);
  if (j >= g.ny) j = g.periodic_y ? j - g.ny : g.ny - 1;
  return g.cell(i < g.nx ? i : g.nx - 1, j, k < g.nz ? k : g.nz - 1);
}

// What particle p reads of a cell field: sum over its stencil slots of fraction * value(cell),
// the adjoint of gather_to_cells. value(c) returns a double or a Vec3.
template <class T, class Fraction, class Value>
KOKKOS_INLINE_FUNCTION T read_at_particle(const GasGrid& g, int base, const Fraction& fraction, int p,
                                          const Value& value) {
  int i0, j0, k0;
  g.cell_coords(base, i0, j0, k0);
  T sum{};
  for (int s = 0; s < 8; ++s) {
    const double f = fraction(p, s);
    if (f == 0) continue;
    sum = sum + f * value(slot_cell(g, i0, j0, k0, s));
  }
  return sum;
}

}  // namespace coupling_detail

using coupling_detail::clamp_index;
using coupling_detail::read_at_particle;
using coupling_detail::slot_cell;
using coupling_detail::wrap_index;

template <class ExecSpace>
ParticleGasCoupling<ExecSpace>::ParticleGasCoupling(const GasGrid& grid, double gas_density, double gas_viscosity,
                                                    DragLaw law, const ShapeTable<memory_space>& shapes,
                                                    int num_particles)
    : grid_(grid), rho_(gas_density), mu_(gas_viscosity), law_(law), shapes_(shapes), n_(num_particles) {
  double widest = 0;
  for (int s = 0; s < shapes.size(); ++s) widest = std::fmax(widest, 2 * shapes.host(s).bounding_radius);
  const double narrowest = std::fmin(grid.h.x, std::fmin(grid.ny > 1 ? grid.h.y : grid.h.x, grid.h.z));
  if (widest > narrowest) {
    std::ostringstream msg;
    msg << "gas cells of " << narrowest << " m are narrower than the largest particle (bounding diameter " << widest
        << " m); a particle must fit in a cell (the seed uses cells of 3 d_p)";
    throw std::invalid_argument(msg.str());
  }
  const std::vector<Vec3> points = coupling_detail::unit_ball_samples(256);
  samples_ = Kokkos::View<double* [3], memory_space>("coupling.samples", points.size());
  auto host = Kokkos::create_mirror_view(samples_);
  for (std::size_t k = 0; k < points.size(); ++k) {
    host(k, 0) = points[k].x;
    host(k, 1) = points[k].y;
    host(k, 2) = points[k].z;
  }
  Kokkos::deep_copy(samples_, host);
  const int cells = grid.num_cells();
  base_cell_ = Kokkos::View<int*, memory_space>("coupling.base_cell", n_);
  fraction_ = Kokkos::View<double* [8], memory_space>("coupling.fraction", n_);
  porosity_ = CellView("coupling.porosity", cells);
  solid_fraction_ = CellView("coupling.solid_fraction", cells);
  drag_coefficient_ = CellView("coupling.drag_coefficient", cells);
  drag_source_ = CellVecView("coupling.drag_source", cells);
  cell_velocity_ = CellVecView("coupling.cell_velocity", cells);
  cell_gradient_ = CellVecView("coupling.cell_pressure_gradient", cells);
  particle_values_ = Kokkos::View<double* [4], memory_space>("coupling.particle_values", n_);
  cell_values_ = Kokkos::View<double* [4], memory_space>("coupling.cell_values", cells);
  beta_ = Kokkos::View<double*, memory_space>("coupling.beta", n_);
  particle_eps_ = Kokkos::View<double*, memory_space>("coupling.particle_porosity", n_);
  particle_velocity_ = Kokkos::View<double* [3], memory_space>("coupling.particle_velocity", n_);
  drag_force_ = Kokkos::View<double* [3], memory_space>("coupling.drag_force", n_);
  pressure_force_ = Kokkos::View<double* [3], memory_space>("coupling.pressure_force", n_);
}

template <class ExecSpace>
void ParticleGasCoupling<ExecSpace>::locate(const ParticleState<memory_space>& particles) {
  const GasGrid g = grid_;
  const auto position = particles.position;
  const auto quaternion = particles.quaternion;
  const auto shape = particles.shape;
  const auto table = shapes_.device;
  const auto samples = samples_;
  const auto base = base_cell_;
  const auto fraction = fraction_;
  const int num_samples = static_cast<int>(samples.extent(0));
  Kokkos::parallel_for(
      "coupling::stencils", Kokkos::RangePolicy<ExecSpace>(0, n_), KOKKOS_LAMBDA(const int p) {
        const Shape s = table(shape(p));
        const Vec3 c = load3(position, p);
        const Mat3 R = rotation_matrix(load_quat(quaternion, p));
        const double rb = s.bounding_radius;
        const int i0 = clamp_index((c.x - rb - g.lo.x) / g.h.x, 0, g.nx - 2);
        const int k0 = clamp_index((c.z - rb - g.lo.z) / g.h.z, 0, g.nz - 2);
        const int j0 = g.periodic_y ? wrap_index((c.y - rb - g.lo.y) / g.h.y, g.ny)
                                    : clamp_index((c.y - rb - g.lo.y) / g.h.y, 0, g.ny > 1 ? g.ny - 2 : 0);
        int count[8] = {0, 0, 0, 0, 0, 0, 0, 0};
        // The cell index of a point along x and z, for the samples and the bounding box alike.
        const auto cell_x = [&](double t) { return clamp_index((t - g.lo.x) / g.h.x, 0, g.nx - 1); };
        const auto cell_z = [&](double t) { return clamp_index((t - g.lo.z) / g.h.z, 0, g.nz - 1); };
        // A particle whose bounding box maps to one cell index along every axis puts all its
        // samples in that cell (the index of a coordinate is monotonic in it, and every sample
        // lies within the bounding radius, widened here past round-off): the same counts without
        // the samples. Most particles are a third of a cell wide, so this is most of them.
        const double reach = rb * (1 + 1e-12);
        const int ix = cell_x(c.x - reach), iz = cell_z(c.z - reach);
        const bool one_cell = g.ny == 1 && ix == cell_x(c.x + reach) && iz == cell_z(c.z + reach);
        if (one_cell) count[(ix > i0 ? 1 : 0) + 4 * (iz > k0 ? 1 : 0)] = num_samples;
        for (int k = 0; k < num_samples && !one_cell; ++k) {
          const Vec3 local{s.semi_axes.x * samples(k, 0), s.semi_axes.y * samples(k, 1), s.semi_axes.z * samples(k, 2)};
          const Vec3 x = c + R * local;
          const int sx = cell_x(x.x) - i0;
          const int sz = cell_z(x.z) - k0;
          int sy = 0;
          if (g.ny > 1) {
            const int j = g.periodic_y ? wrap_index((x.y - g.lo.y) / g.h.y, g.ny)
                                       : clamp_index((x.y - g.lo.y) / g.h.y, 0, g.ny - 1);
            sy = g.periodic_y ? ((j - j0) % g.ny + g.ny) % g.ny : j - j0;
          }
          const int slot = (sx > 0 ? 1 : 0) + 2 * (sy > 0 ? 1 : 0) + 4 * (sz > 0 ? 1 : 0);
          ++count[slot];
        }
        base(p) = g.cell(i0, j0, k0);
        for (int slot = 0; slot < 8; ++slot) fraction(p, slot) = static_cast<double>(count[slot]) / num_samples;
      });
  csr::bin_by_key<ExecSpace>(
      n_, g.num_cells(), KOKKOS_LAMBDA(const int p) { return base(p); }, bins_);

  const auto values = particle_values_;
  Kokkos::parallel_for(
      "coupling::particle_volumes", Kokkos::RangePolicy<ExecSpace>(0, n_), KOKKOS_LAMBDA(const int p) {
        values(p, 0) = table(shape(p)).volume;
        values(p, 1) = values(p, 2) = values(p, 3) = 0;
      });
  gather_to_cells(particle_values_, cell_values_);
  const auto cell_values = cell_values_;
  const auto eps = porosity_;
  const auto solid = solid_fraction_;
  const double volume = g.cell_volume();
  Kokkos::parallel_for(
      "coupling::porosity", Kokkos::RangePolicy<ExecSpace>(0, g.num_cells()), KOKKOS_LAMBDA(const int c) {
        solid(c) = cell_values(c, 0) / volume;
        eps(c) = 1 - solid(c);
      });
}

// per_cell(c, q) = sum over particles p and slots s with slot_cell(p, s) = c of fraction(p, s) *
// per_particle(p, q), gathered per cell from the (at most 8) base cells that can reach it.
template <class ExecSpace>
void ParticleGasCoupling<ExecSpace>::gather_to_cells(Kokkos::View<double* [4], memory_space> per_particle,
                                                     Kokkos::View<double* [4], memory_space> per_cell) {
  const GasGrid g = grid_;
  const auto offsets = bins_.offsets;
  const auto members = bins_.members;
  const auto fraction = fraction_;
  Kokkos::parallel_for(
      "coupling::gather_to_cells", Kokkos::RangePolicy<ExecSpace>(0, g.num_cells()), KOKKOS_LAMBDA(const int c) {
        int i, j, k;
        g.cell_coords(c, i, j, k);
        double sum[4] = {0, 0, 0, 0};
        const int y_shifts = g.ny > 1 ? 2 : 1;
        for (int sz = 0; sz < 2; ++sz)
          for (int sy = 0; sy < y_shifts; ++sy)
            for (int sx = 0; sx < 2; ++sx) {
              const int i0 = i - sx, k0 = k - sz;
              int j0 = j - sy;
              if (g.periodic_y) j0 = (j0 + g.ny) % g.ny;
              if (i0 < 0 || i0 > g.nx - 2 || k0 < 0 || k0 > g.nz - 2 || j0 < 0 || (!g.periodic_y && j0 > g.ny - 2))
                continue;
              // The base cells that can reach c with this slot; stencils clamped at the top and
              // right ends reach the last cell through slot 1 only, which is what this counts.
              const int slot = sx + 2 * sy + 4 * sz;
              const int b = g.cell(i0, j0, k0);
              for (int t = offsets(b); t < offsets(b + 1); ++t) {
                const int p = members(t);
                const double f = fraction(p, slot);
                if (f == 0) continue;
                for (int q = 0; q < 4; ++q) sum[q] += f * per_particle(p, q);
              }
            }
        for (int q = 0; q < 4; ++q) per_cell(c, q) = sum[q];
      });
}

// Cell-centre gas velocity and pressure gradient per axis: the velocity through
// gas_detail::cell_velocity_stencil (the faces' superficial flux over the cell's porosity, the
// distributor's and walls' known values included: with the plain mean of the interior faces'
// velocities a bed's top cell read about 3/4 of its slip and the bottom cell only the flux that
// had not yet turned sideways), the pressure gradient as the plain mean over the interior faces.
template <class ExecSpace>
void ParticleGasCoupling<ExecSpace>::cell_centre_values(const GasSolver<ExecSpace>& gas) {
  const GasGrid g = grid_;
  const auto ux = gas.face_velocity(0), uy = gas.face_velocity(1), uz = gas.face_velocity(2);
  const auto gx = gas.face_pressure_gradient(0), gy = gas.face_pressure_gradient(1),
             gz = gas.face_pressure_gradient(2);
  const auto eps = gas.porosity();
  const double U = gas.parameters().superficial_velocity;
  const auto velocity = cell_velocity_;
  const auto gradient = cell_gradient_;
  Kokkos::parallel_for(
      "coupling::cell_centre_values", Kokkos::RangePolicy<ExecSpace>(0, g.num_cells()), KOKKOS_LAMBDA(const int c) {
        int ijk[3];
        g.cell_coords(c, ijk[0], ijk[1], ijk[2]);
        for (int d = 0; d < 3; ++d) {
          const auto& u = d == 0 ? ux : (d == 1 ? uy : uz);
          const auto& gr = d == 0 ? gx : (d == 1 ? gy : gz);
          const gas_detail::CellVelocityStencil st = gas_detail::cell_velocity_stencil(g, eps, d, ijk, U);
          double su = eps(c) > 0 ? st.known_flux / eps(c) : 0.0, sg = 0;
          for (int t = 0; t < st.interior; ++t) {
            int f[3] = {ijk[0], ijk[1], ijk[2]};
            f[d] = st.position[t];
            const int index = g.face(d, f[0], f[1], f[2]);
            su += st.factor[t] * u(index);
            sg += gr(index);
          }
          velocity(c, d) = st.count > 0 ? su / st.count : 0.0;
          gradient(c, d) = st.interior > 0 ? sg / st.interior : 0.0;
        }
      });
}

template <class ExecSpace>
void ParticleGasCoupling<ExecSpace>::exchange_coefficients(const ParticleState<memory_space>& particles,
                                                           const GasSolver<ExecSpace>& gas) {
  cell_centre_values(gas);
  const GasGrid g = grid_;
  const double rho = rho_, mu = mu_;
  const DragLaw law = law_;
  const auto velocity = particles.velocity;
  const auto quaternion = particles.quaternion;
  const auto shape = particles.shape;
  const auto table = shapes_.device;
  const auto base = base_cell_;
  const auto fraction = fraction_;
  const auto eps = gas.porosity();
  const auto cell_velocity = cell_velocity_;
  const auto beta = beta_;
  const auto particle_eps = particle_eps_;
  const auto v_exchange = particle_velocity_;
  const auto values = particle_values_;
  Kokkos::parallel_for(
      "coupling::drag_coefficients", Kokkos::RangePolicy<ExecSpace>(0, n_), KOKKOS_LAMBDA(const int p) {
        const double e = read_at_particle<double>(g, base(p), fraction, p, [&](int c) { return eps(c); });
        const Vec3 u = read_at_particle<Vec3>(g, base(p), fraction, p, [&](int c) { return load3(cell_velocity, c); });
        const Shape sh = table(shape(p));
        const Vec3 v = load3(velocity, p);
        DragInput in;
        in.slip = u - v;
        in.porosity = e;
        in.d_p = sh.equivalent_diameter;
        in.rho_f = rho;
        in.mu_f = mu;
        // Spheroids have their symmetry axis along body z; a general ellipsoid is taken as the
        // spheroid of the same polar axis and equal equatorial area.
        in.r_e = kx::sqrt(sh.semi_axes.x * sh.semi_axes.y);
        in.r_p = sh.semi_axes.z;
        in.axis = rotate(load_quat(quaternion, p), Vec3{0, 0, 1});
        const double speed = norm(in.slip);
        constexpr double probe = 1e-12;  // [m/s]: beta at zero slip is the law's finite limit
        if (!(speed > probe)) in.slip = Vec3{0, 0, probe};
        const double b = norm(drag_force(law, in)) / (speed > probe ? speed : probe);
        beta(p) = b;
        particle_eps(p) = e;
        store3(v_exchange, p, v);
        values(p, 0) = b;
        values(p, 1) = b * v.x;
        values(p, 2) = b * v.y;
        values(p, 3) = b * v.z;
      });
  gather_to_cells(particle_values_, cell_values_);
  const auto cell_values = cell_values_;
  const auto B = drag_coefficient_;
  const auto S = drag_source_;
  const double inverse_volume = 1 / g.cell_volume();
  Kokkos::parallel_for(
      "coupling::exchange_fields", Kokkos::RangePolicy<ExecSpace>(0, g.num_cells()), KOKKOS_LAMBDA(const int c) {
        B(c) = cell_values(c, 0) * inverse_volume;
        for (int d = 0; d < 3; ++d) S(c, d) = cell_values(c, d + 1) * inverse_volume;
      });
}

template <class ExecSpace>
void ParticleGasCoupling<ExecSpace>::particle_forces(const ParticleState<memory_space>& particles,
                                                     const GasSolver<ExecSpace>& gas,
                                                     Kokkos::View<double* [3], memory_space> force) {
  cell_centre_values(gas);
  const GasGrid g = grid_;
  const auto shape = particles.shape;
  const auto table = shapes_.device;
  const auto base = base_cell_;
  const auto fraction = fraction_;
  const auto cell_velocity = cell_velocity_;
  const auto cell_gradient = cell_gradient_;
  const auto beta = beta_;
  const auto v_exchange = particle_velocity_;
  const auto drag = drag_force_;
  const auto pressure = pressure_force_;
  Kokkos::parallel_for(
      "coupling::particle_forces", Kokkos::RangePolicy<ExecSpace>(0, n_), KOKKOS_LAMBDA(const int p) {
        const Vec3 u = read_at_particle<Vec3>(g, base(p), fraction, p, [&](int c) { return load3(cell_velocity, c); });
        const Vec3 grad =
            read_at_particle<Vec3>(g, base(p), fraction, p, [&](int c) { return load3(cell_gradient, c); });
        const Vec3 fd = beta(p) * (u - load3(v_exchange, p));
        const Vec3 fp = pressure_gradient_force(table(shape(p)).volume, grad);
        store3(drag, p, fd);
        store3(pressure, p, fp);
        store3(force, p, fd + fp);
      });
}

template <class ExecSpace>
CouplingTotals ParticleGasCoupling<ExecSpace>::totals(const GasSolver<ExecSpace>& gas) const {
  CouplingTotals t;
  const auto drag = drag_force_;
  const auto pressure = pressure_force_;
  double fd[3], fp[3], fg[3];
  const GasGrid g = grid_;
  const double volume = g.cell_volume();
  for (int d = 0; d < 3; ++d) {
    fd[d] = deterministic_sum<ExecSpace>("coupling::sum_drag", n_, KOKKOS_LAMBDA(const int p) { return drag(p, d); });
    fp[d] = deterministic_sum<ExecSpace>("coupling::sum_pressure", n_,
                                         KOKKOS_LAMBDA(const int p) { return pressure(p, d); });
    const auto u = gas.face_velocity(d);
    const auto grad = gas.face_pressure_gradient(d);
    const auto solid = gas.face_solid_fraction(d);
    const auto B = gas.face_drag_coefficient(d);
    const auto S = gas.face_drag_source(d);
    const auto w = gas.face_volume_factor(d);
    // Per unit volume the gas momentum equation holds -(B u - S) + s grad p from the particles,
    // over a control volume of w cells.
    fg[d] = volume * deterministic_sum<ExecSpace>("coupling::sum_on_gas", g.num_faces(d), KOKKOS_LAMBDA(const int f) {
              return w(f) * (-(B(f) * u(f) - S(f)) + solid(f) * grad(f));
            });
  }
  t.drag = {fd[0], fd[1], fd[2]};
  t.pressure = {fp[0], fp[1], fp[2]};
  t.on_particles = t.drag + t.pressure;
  t.on_gas = {fg[0], fg[1], fg[2]};
  return t;
}

#define FLUIDIZE_INSTANTIATE(Space) template class ParticleGasCoupling<Space>;
FLUIDIZE_FOR_EACH_BACKEND(FLUIDIZE_INSTANTIATE)
#undef FLUIDIZE_INSTANTIATE

}  // namespace fluidize
