#pragma once
// Small DEM set-ups for physics tests: a few particles placed by hand in a box.
#include <vector>

#include "core/particles.hpp"
#include "core/quaternion.hpp"
#include "kernels/dem_solver.hpp"
#include "tests/test_harness.hpp"

namespace fluidize::testing {

struct PlacedParticle {
  int shape = 0;
  Vec3 position;
  Quat orientation;
  Vec3 velocity;
  Vec3 angular_momentum;
};

inline ParticleState<TestMemSpace> make_particles(const std::vector<PlacedParticle>& placed) {
  const int n = static_cast<int>(placed.size());
  ParticleState<TestMemSpace> s(n);
  auto id = Kokkos::create_mirror_view(s.id);
  auto shape = Kokkos::create_mirror_view(s.shape);
  auto x = Kokkos::create_mirror_view(s.position);
  auto v = Kokkos::create_mirror_view(s.velocity);
  auto q = Kokkos::create_mirror_view(s.quaternion);
  auto L = Kokkos::create_mirror_view(s.angular_momentum);
  for (int i = 0; i < n; ++i) {
    id(i) = 100 + i;  // ids differ from indices on purpose (index_of_placed relies on this offset)
    shape(i) = placed[i].shape;
    store3(x, i, placed[i].position);
    store3(v, i, placed[i].velocity);
    store_quat(q, i, placed[i].orientation);
    store3(L, i, placed[i].angular_momentum);
  }
  Kokkos::deep_copy(s.id, id);
  Kokkos::deep_copy(s.shape, shape);
  Kokkos::deep_copy(s.position, x);
  Kokkos::deep_copy(s.velocity, v);
  Kokkos::deep_copy(s.quaternion, q);
  Kokkos::deep_copy(s.angular_momentum, L);
  return s;
}

// Host copies of the fields tests look at, entry k for the k-th placed particle: the solver
// reorders its particles by cell (DemParameters::spatial_sort), so indices are not stable.
struct HostView {
  std::vector<Vec3> position, velocity, angular_momentum, force;
  std::vector<Quat> orientation;
};

// The solver's current index of the k-th particle given to make_particles.
inline std::vector<int> index_of_placed(const ParticleState<TestMemSpace>& s) {
  auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.id);
  std::vector<int> index(s.size(), -1);
  for (int i = 0; i < s.size(); ++i) index.at(id(i) - 100) = i;
  return index;
}

inline HostView read_back(const ParticleState<TestMemSpace>& s) {
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.position);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.velocity);
  auto q = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.quaternion);
  auto L = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.angular_momentum);
  auto f = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.force);
  HostView h;
  for (const int i : index_of_placed(s)) {
    h.position.push_back(load3(x, i));
    h.velocity.push_back(load3(v, i));
    h.orientation.push_back(load_quat(q, i));
    h.angular_momentum.push_back(load3(L, i));
    h.force.push_back(load3(f, i));
  }
  return h;
}

inline Box open_box(Vec3 lo, Vec3 hi, bool periodic_y = false) {
  Box b;
  b.lo = lo;
  b.hi = hi;
  b.periodic_y = periodic_y;
  return b;
}

}  // namespace fluidize::testing
