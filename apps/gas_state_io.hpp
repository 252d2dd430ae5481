#pragma once
// The gas side of checkpoints and snapshots: the coupler's state as named checkpoint arrays, and
// the cell-centred gas fields for the particle snapshot files.
#include <vector>

#include "coupling/cfd_dem_coupler.hpp"
#include "io/checkpoint.hpp"
#include "io/particle_snapshot.hpp"

namespace fluidize {

// Where the gas phase stands in a run, besides the fields.
// One gas step's measurements, kept for the averages of summary.json: the pressure drop and
// the bed, and the bed's vertical momentum balance (gas force + wall force - weight = dP/dt);
// and what the pseudo-steady hold tests (the drop, the coordination number, the kinetic energy).
struct GasSample {
  double time = 0;
  double level = 0;                  // the sweep level (0 without a sweep)
  double pressure_drop = 0;          // dynamic [Pa]
  double bed_height = 0, bed_porosity = 0;
  double gas_force_z = 0;            // on all particles [N]
  double floor_force_z = 0, wall_force_z = 0;  // the floor's and all walls' on the particles [N]
  double momentum_z = 0;             // of all particles [kg m/s]
  double mean_coordination = 0;      // 2 contacts / particles [-]
  double kinetic_energy = 0;         // of all particles [J]
  static constexpr int fields = 11;  // checkpoints before these last two held 9
};

struct GasPhaseRecord {
  bool active = false;
  long long start_step = 0;
  double start_time = 0;
  std::vector<GasSample> samples;    // every gas step since the start
  std::vector<long long> sweep_ends; // a sweep held until steady: its levels' ends (GasSweep::ends)
                                     //   as they stand; empty while none has ended early
};

void add_gas_state(Checkpoint& c, const CouplingHostState& s, const GasPhaseRecord& record);
// False when the checkpoint holds no gas state (it was written before the gas started or by a
// DEM-only case); throws std::runtime_error naming a missing entry otherwise.
bool read_gas_state(const Checkpoint& c, CouplingHostState& s, GasPhaseRecord& record);

template <class ExecSpace>
GasSnapshotFields gas_snapshot(const CfdDemCoupler<ExecSpace>& coupler) {
  GasSnapshotFields g;
  const GasGrid& grid = coupler.gas().grid();
  g.nx = grid.nx;
  g.ny = grid.ny;
  g.nz = grid.nz;
  const double origin[3] = {grid.lo.x, grid.lo.y, grid.lo.z}, spacing[3] = {grid.h.x, grid.h.y, grid.h.z};
  for (int k = 0; k < 3; ++k) {
    g.origin[k] = origin[k];
    g.spacing[k] = spacing[k];
  }
  auto eps = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), coupler.gas().porosity());
  auto p = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), coupler.gas().pressure());
  auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), coupler.exchange().cell_velocity());
  const int n = grid.num_cells();
  g.porosity.assign(eps.data(), eps.data() + n);
  g.pressure.assign(p.data(), p.data() + n);
  g.velocity.resize(3 * n);
  for (int c = 0; c < n; ++c)
    for (int d = 0; d < 3; ++d) g.velocity[3 * c + d] = u(c, d);
  if (const auto* t = coupler.gas().turbulence()) {
    auto k = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), t->kinetic_energy());
    auto mu_t = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), t->turbulent_viscosity());
    g.turbulent_kinetic_energy.assign(k.data(), k.data() + n);
    g.turbulent_viscosity.assign(mu_t.data(), mu_t.data() + n);
  }
  return g;
}

}  // namespace fluidize
