#pragma once
// Inserted particles into a solver's particle arrays: ids 0 .. n-1 in insertion order, at rest
// in rotation.
#include <Kokkos_Core.hpp>

#include "core/particles.hpp"
#include "kernels/setup/particle_insertion.hpp"

namespace fluidize {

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
