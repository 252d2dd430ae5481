#pragma once
// The force on each particle taken apart, at the state of the last force evaluation:
//   f = m g + f_external + f_contact + f_cohesion,
// with f_cohesion the van der Waals forces of the neighbours and the walls and f_contact all the
// mechanical contacts (particles and walls); and the neighbours each particle holds by cohesion
// alone (within h_max and not touching). For the snapshots and the structure columns.
#include <Kokkos_Core.hpp>

#include "kernels/box_walls.hpp"
#include "kernels/dem_solver.hpp"
#include "kernels/laws/van_der_waals.hpp"
#include "kernels/laws/wall_contact.hpp"

namespace fluidize {

template <class MemorySpace>
struct ParticleForceParts {
  Kokkos::View<double* [3], MemorySpace> contact;   // [N]
  Kokkos::View<double* [3], MemorySpace> cohesion;  // [N]
  Kokkos::View<int*, MemorySpace> cohesive_neighbours;
};

// The neighbours each particle holds by cohesion alone (within h_max, not touching).
template <class ExecSpace>
Kokkos::View<int*, typename ExecSpace::memory_space> cohesive_neighbours(
    const PairState<typename ExecSpace::memory_space>& pairs, int n) {
  Kokkos::View<int*, typename ExecSpace::memory_space> held("force_parts.cohesive_neighbours", n);
  Kokkos::parallel_for(
      "dem::cohesive_neighbours", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(const int i) {
        int count = 0;
        for (int p = pairs.offsets(i); p < pairs.offsets(i + 1); ++p) count += pairs.cohesive(p);
        for (int k = pairs.reverse_offsets(i); k < pairs.reverse_offsets(i + 1); ++k)
          count += pairs.cohesive(pairs.reverse_pair(k));
        held(i) = count;
      });
  return held;
}

template <class ExecSpace>
ParticleForceParts<typename ExecSpace::memory_space> particle_force_parts(const DemSolver<ExecSpace>& solver) {
  using memory_space = typename ExecSpace::memory_space;
  const int n = solver.particles().size();
  const PairState<memory_space> pairs = solver.pair_state();
  ParticleForceParts<memory_space> out{Kokkos::View<double* [3], memory_space>("force_parts.contact", n),
                                       Kokkos::View<double* [3], memory_space>("force_parts.cohesion", n),
                                       cohesive_neighbours<ExecSpace>(pairs, n)};
  const DemParameters& params = solver.parameters();
  const VanDerWaals vdw = params.vdw;
  const bool pair_cohesion = pairs.vdw_force.extent(0) == static_cast<std::size_t>(pairs.num_pairs);
  const bool wall_cohesion = params.wall_cohesion && vdw.hamaker > 0 && vdw.h_max > 0;
  const WallSet walls = make_walls(params.box);
  const Vec3 g = params.gravity;
  const OrientationFrames<memory_space> frames = solver.orientation_frames();
  const auto x = solver.particles().position;
  const auto f = solver.particles().force;
  const auto shape = solver.particles().shape;
  const auto table = solver.shapes().device;
  const auto external = solver.external_force();
  const auto contact = out.contact;
  const auto cohesion = out.cohesion;
  Kokkos::parallel_for(
      "dem::force_parts", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(const int i) {
        const Shape& s = table(shape(i));
        Vec3 from_vdw{};
        for (int p = pairs.offsets(i); pair_cohesion && p < pairs.offsets(i + 1); ++p)
          from_vdw += load3(pairs.vdw_force, p);
        for (int k = pairs.reverse_offsets(i); pair_cohesion && k < pairs.reverse_offsets(i + 1); ++k)
          from_vdw -= load3(pairs.vdw_force, pairs.reverse_pair(k));
        // The walls' attraction is a function of the position alone (no history): the same
        // law, reach and geometry as the force evaluation's wall loop.
        const Vec3 c = load3(x, i);
        for (int w = 0; wall_cohesion && w < wall_count; ++w) {
          if (!walls.active[w] || dot(c - walls.point[w], walls.normal[w]) >= s.bounding_radius + vdw.h_max) continue;
          const WallContact wc =
              is_sphere(s) ? sphere_wall_contact(c, s.semi_axes.x, walls.point[w], walls.normal[w])
                           : detect_wall_contact(c, EllipsoidFrame{load_symmetric(frames.A, i), load_symmetric(frames.Q, i)},
                                                 walls.point[w], walls.normal[w]);
          from_vdw += van_der_waals_wall(vdw, wc, s.semi_axes).force;
        }
        store3(cohesion, i, from_vdw);
        store3(contact, i, load3(f, i) - s.mass * g - load3(external, i) - from_vdw);
      });
  return out;
}

// Particles touching nobody that hold a neighbour by cohesion alone (the seed's Fig. 8 members).
template <class ExecSpace>
int count_cohesion_only(const Kokkos::View<int*, typename ExecSpace::memory_space>& coordination,
                        const Kokkos::View<int*, typename ExecSpace::memory_space>& held) {
  int count = 0;
  Kokkos::parallel_reduce(
      "structure::cohesion_only", Kokkos::RangePolicy<ExecSpace>(0, static_cast<int>(held.extent(0))),
      KOKKOS_LAMBDA(const int i, int& c) { c += coordination(i) == 0 && held(i) > 0 ? 1 : 0; }, count);
  return count;
}

}  // namespace fluidize
