#include "coupling/cfd_dem_coupler.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/backends.hpp"
#include "core/kokkos_compat.hpp"
#include "kernels/parallel/deterministic_sum.hpp"
#include "kernels/parallel/host_arrays.hpp"

namespace fluidize {

namespace {

// The entries of a field that are NaN or infinite (an integer sum: the same for any thread count).
template <class ExecSpace, class View>
int count_non_finite(const View& v) {
  int count = 0;
  Kokkos::parallel_reduce(
      "cfd_dem::count_non_finite", Kokkos::RangePolicy<ExecSpace>(0, v.extent(0)),
      KOKKOS_LAMBDA(const int c, int& sum) { sum += kx::isfinite(v(c)) ? 0 : 1; }, count);
  return count;
}

}  // namespace

template <class ExecSpace>
CfdDemCoupler<ExecSpace>::CfdDemCoupler(const CouplingSettings& settings, DemSolver<ExecSpace>& dem)
    : settings_(settings),
      dem_(dem),
      gas_(settings.gas),
      coupling_(settings.gas.grid, settings.gas.density, settings.gas.viscosity, settings.drag_law, dem.shapes(),
                dem.particles().size()),
      force_("cfd_dem.particle_fluid_force", dem.particles().size()) {
  if (settings.dem_steps_per_gas_step < 1) throw std::invalid_argument("CfdDemCoupler: dem_steps_per_gas_step < 1");
  particle_volume_ = sum_particle_volume();
}

// The particles' volume, fixed for the run (shapes and count do not change).
template <class ExecSpace>
double CfdDemCoupler<ExecSpace>::sum_particle_volume() const {
  const auto shape = dem_.particles().shape;
  const auto table = dem_.shapes().device;
  return deterministic_sum<ExecSpace>("cfd_dem::particle_volume", dem_.particles().size(),
                                      KOKKOS_LAMBDA(const int i) { return table(shape(i)).volume; });
}

template <class ExecSpace>
void CfdDemCoupler<ExecSpace>::start() {
  coupling_.locate(dem_.particles());
  gas_.initialize(coupling_.porosity());
  couple();
}

template <class ExecSpace>
void CfdDemCoupler<ExecSpace>::couple() {
  const auto t0 = std::chrono::steady_clock::now();
  const auto& particles = dem_.particles();
  coupling_.locate(particles);
  coupling_.exchange_coefficients(particles, gas_);
  const GasStepReport report = gas_.step(coupling_.porosity(), coupling_.solid_fraction(), coupling_.drag_coefficient(), coupling_.drag_source());
  coupling_.particle_forces(particles, gas_, force_);
  if (force_ids_.extent(0) != particles.id.extent(0))
    force_ids_ = Kokkos::View<long long*, typename ExecSpace::memory_space>("cfd_dem.force_ids", particles.id.extent(0));
  Kokkos::deep_copy(force_ids_, particles.id);
  hand_force_to_dem();
  Kokkos::fence();
  gas_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  last_ = measure();
  last_.step = report;
  last_.non_finite_gas_values = count_non_finite<ExecSpace>(gas_.porosity()) +
                                count_non_finite<ExecSpace>(gas_.pressure());
  for (int d = 0; d < 3; ++d) last_.non_finite_gas_values += count_non_finite<ExecSpace>(gas_.face_velocity(d));
  if (const auto* t = gas_.turbulence())
    last_.non_finite_gas_values +=
        count_non_finite<ExecSpace>(t->kinetic_energy()) + count_non_finite<ExecSpace>(t->dissipation());
}

// The DEM's stored force already holds the previous external force: swap it for the new one, so
// the next half-kick and every later evaluation use the same force.
template <class ExecSpace>
void CfdDemCoupler<ExecSpace>::hand_force_to_dem() {
  const auto external = dem_.external_force();
  const auto total = dem_.particles().force;
  const auto fresh = force_;
  Kokkos::parallel_for(
      "cfd_dem::hand_force_to_dem", Kokkos::RangePolicy<ExecSpace>(0, dem_.particles().size()),
      KOKKOS_LAMBDA(const int i) {
        for (int d = 0; d < 3; ++d) {
          total(i, d) += fresh(i, d) - external(i, d);
          external(i, d) = fresh(i, d);
        }
      });
}

template <class ExecSpace>
CouplingMeasurement CfdDemCoupler<ExecSpace>::measure() const {
  CouplingMeasurement m;
  const GasGrid& g = gas_.grid();
  const GasParameters& gp = gas_.parameters();
  // Pressure at a height: layer means joined linearly, and the fixed p = 0 at the open top. The
  // distributor's (z = 0) is the bottom layer's extrapolated by the first interior face's
  // gradient: that face's momentum control volume reaches down to the distributor (it takes the
  // bottom cells' particles, GasSolver::face_volume_factor), so over a steady bed
  // A (p(0) - p(z)) = the gas force on the particles below z plus the gas's weight, exactly.
  const std::vector<double> layer = gas_.layer_mean_pressures();
  auto pressure_at = [&](double z) {
    const double t = (z - g.lo.z) / g.h.z - 0.5;  // in layer-centre units
    if (t <= 0) return layer[0];
    if (t >= g.nz - 1) {
      const double s = (t - (g.nz - 1)) / 0.5;  // 0 at the last centre, 1 at the top
      return layer[g.nz - 1] * (1 - std::fmin(s, 1.0));
    }
    const int k = static_cast<int>(t);
    const double w = t - k;
    return layer[k] * (1 - w) + layer[k + 1] * w;
  };
  const double z_distributor = g.lo.z;
  const double z_probe = std::fmax(settings_.probe_height, z_distributor + 0.5 * g.h.z);
  m.superficial_velocity = gp.superficial_velocity;
  m.pressure_drop = 1.5 * layer[0] - 0.5 * layer[1] - pressure_at(z_probe);
  m.pressure_drop_dynamic = m.pressure_drop - gp.density * (-gp.gravity.z) * (z_probe - z_distributor);
  const CouplingTotals t = coupling_.totals(gas_);
  m.gas_force_z = t.on_particles.z;
  m.drag_force_z = t.drag.z;
  const double scale = norm(t.on_particles);
  m.momentum_imbalance = scale > 0 ? norm(t.on_particles + t.on_gas) / scale : 0.0;

  const auto x = dem_.particles().position;
  const auto shape = dem_.particles().shape;
  const auto table = dem_.shapes().device;
  const double floor = g.lo.z;
  const int n = dem_.particles().size();
  const double volume = particle_volume_;
  const double moment = deterministic_sum<ExecSpace>(
      "cfd_dem::volume_height", n, KOKKOS_LAMBDA(const int i) { return table(shape(i)).volume * (x(i, 2) - floor); });
  m.bed_height = volume > 0 ? 2 * moment / volume : 0.0;
  const double area = g.nx * g.h.x * g.ny * g.h.y;
  m.bed_porosity = m.bed_height > 0 ? 1 - volume / (area * m.bed_height) : 1.0;
  m.bubble_fraction = bubble_fraction(m.bed_height, m.bed_porosity);
  m.step = last_.step;
  return m;
}

// The porosity field's bubble criterion (docs/experiments.md, U_mb): a cell is a bubble when its
// solid fraction is below half the bed's mean, 1 - eps > (1 - eps_bed) / 2; counted over the
// cells lying wholly below the bed height, so that the half-filled surface row is not one.
template <class ExecSpace>
double CfdDemCoupler<ExecSpace>::bubble_fraction(double bed_height, double bed_porosity) const {
  const GasGrid g = gas_.grid();
  const int rows = static_cast<int>(std::floor(bed_height / g.h.z));
  const int cells = std::min(rows, g.nz) * g.nx * g.ny;
  if (cells <= 0) return 0.0;
  const double limit = 1 - 0.5 * (1 - bed_porosity);
  const auto eps = gas_.porosity();
  int bubbles = 0;
  Kokkos::parallel_reduce(
      "cfd_dem::bubble_cells", Kokkos::RangePolicy<ExecSpace>(0, cells),
      KOKKOS_LAMBDA(const int c, int& count) { count += eps(c) > limit ? 1 : 0; }, bubbles);
  return static_cast<double>(bubbles) / cells;
}

// The gas fields and the particle-fluid force (n x 3) row-major whatever the layout
// (kernels/parallel/host_arrays.hpp).
template <class ExecSpace>
CouplingHostState CfdDemCoupler<ExecSpace>::export_state() const {
  CouplingHostState s;
  s.gas_steps = gas_.steps();
  s.gas_time = gas_.time();
  s.porosity = to_host_vector(gas_.porosity());
  s.previous_porosity = to_host_vector(gas_.previous_porosity());
  s.pressure = to_host_vector(gas_.pressure());
  s.velocity_x = to_host_vector(gas_.face_velocity(0));
  s.velocity_y = to_host_vector(gas_.face_velocity(1));
  s.velocity_z = to_host_vector(gas_.face_velocity(2));
  if (const auto* t = gas_.turbulence()) {
    s.turbulent_kinetic_energy = to_host_vector(t->kinetic_energy());
    s.turbulent_dissipation = to_host_vector(t->dissipation());
  }
  s.external_force = to_host_vector(dem_.external_force());
  s.last = last_;
  return s;
}

template <class ExecSpace>
void CfdDemCoupler<ExecSpace>::restore(const CouplingHostState& s) {
  from_host_vector(gas_.porosity(), s.porosity, "gas_porosity");
  from_host_vector(gas_.previous_porosity(), s.previous_porosity, "gas_previous_porosity");
  from_host_vector(gas_.pressure(), s.pressure, "gas_pressure");
  from_host_vector(gas_.face_velocity(0), s.velocity_x, "gas_velocity_x");
  from_host_vector(gas_.face_velocity(1), s.velocity_y, "gas_velocity_y");
  from_host_vector(gas_.face_velocity(2), s.velocity_z, "gas_velocity_z");
  from_host_vector(dem_.external_force(), s.external_force, "particle_fluid_force");
  force_ids_ = {};  // the parts are known again at the next coupling
  if (auto* t = gas_.turbulence()) {
    if (s.turbulent_kinetic_energy.empty())
      throw std::runtime_error("checkpoint: the case has gas.turbulence: k_epsilon, but the checkpoint holds no k-epsilon "
                               "state (written by a laminar run)");
    typename GasSolver<ExecSpace>::CellView k("k", t->kinetic_energy().extent(0)), e("e", k.extent(0));
    from_host_vector(k, s.turbulent_kinetic_energy, "gas_turbulent_kinetic_energy");
    from_host_vector(e, s.turbulent_dissipation, "gas_turbulent_dissipation");
    t->set_state(k, e);
  }
  gas_.set_state(s.gas_time, s.gas_steps, true);
  last_ = s.last;
}

#define FLUIDIZE_INSTANTIATE(Space) template class CfdDemCoupler<Space>;
FLUIDIZE_FOR_EACH_BACKEND(FLUIDIZE_INSTANTIATE)
#undef FLUIDIZE_INSTANTIATE

}  // namespace fluidize
