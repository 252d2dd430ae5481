#pragma once
// From a validated case to a ready solver: shapes, box, time step, inserted particles.
#include <optional>
#include <string>
#include <vector>

#include "core/particles.hpp"
#include "core/time_step.hpp"
#include "coupling/cfd_dem_coupler.hpp"
#include "io/case_config.hpp"
#include "kernels/dem_solver.hpp"
#include "kernels/setup/particle_insertion.hpp"

namespace fluidize {

struct PreparedCase {
  std::vector<Shape> shapes;
  std::vector<int> counts;
  DemParameters params;
  TimeStepBounds bounds;
  InsertionResult insertion;
  int total_particles = 0;
  std::optional<CouplingSettings> coupling;  // set when the case has a gas section
};

// The solver's parameters from a case the reader has validated and derived (time step, cut-offs,
// gas step), and the inserted particles. Insertion failures (std::runtime_error) name the setting
// to change.
PreparedCase prepare_case(const CaseConfig& config);
// The same without the insertion (for a state that comes from elsewhere: a tiled bed).
PreparedCase prepare_case_settings(const CaseConfig& config);

template <class MemorySpace>
ParticleState<MemorySpace> upload_particles(const InsertionResult& insertion) {
  const int n = static_cast<int>(insertion.particles.size());
  ParticleState<MemorySpace> state(n);
  auto id = Kokkos::create_mirror_view(state.id);
  auto shape = Kokkos::create_mirror_view(state.shape);
  auto x = Kokkos::create_mirror_view(state.position);
  auto v = Kokkos::create_mirror_view(state.velocity);
  auto q = Kokkos::create_mirror_view(state.quaternion);
  for (int i = 0; i < n; ++i) {
    const InsertedParticle& p = insertion.particles[i];
    id(i) = i;
    shape(i) = p.shape;
    store3(x, i, p.position);
    store3(v, i, p.velocity);
    store_quat(q, i, p.orientation);
  }
  Kokkos::deep_copy(state.id, id);
  Kokkos::deep_copy(state.shape, shape);
  Kokkos::deep_copy(state.position, x);
  Kokkos::deep_copy(state.velocity, v);
  Kokkos::deep_copy(state.quaternion, q);
  return state;
}

}  // namespace fluidize
