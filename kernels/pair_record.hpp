#pragma once
// What the pair kernels compute per candidate pair and keep in per-pair buffers: the contact
// law's load on the two particles, and the buffers themselves.
#include <Kokkos_Core.hpp>

#include "core/domain.hpp"
#include "core/shape.hpp"
#include "kernels/laws/hertz_mindlin.hpp"

namespace fluidize {

// Constants of a contact between two shapes, computed once per pair of shapes as the laws would
// per pair (same bits): the effective mass m_ij, VanDerWaals::cutoff_factor of the two, and the
// Hertz radius R* = R_i R_j / (R_i + R_j) of the first semi-axes (read for two spheres only).
struct ShapePair {
  double sphere_radius = 0;
  double mass = 0;
  double cutoff_pi = 0;
};

// What a touching pair's contact law puts on its two particles (one pair, or a lane of pairs).
template <class V>
struct PairLoadOf {
  V force_i, torque_i, torque_j;
  simd::real_of<V> approach_speed;  // -(v_rel . n) at the contact point (the time step's guard)
};
using PairLoad = PairLoadOf<Vec3>;

// Hertz-Mindlin at a contact point `point` (relative to c_i; r = c_j - c_i), the relative
// velocity of the two material points there, and the moments of the contact force about both
// centres. `tangential` is the pair's spring, read and updated. One pair (V = Vec3) or a lane of
// pairs (V = lanes::Vec3, core/simd.hpp).
template <class V, class R = simd::real_of<V>>
KOKKOS_FORCEINLINE_FUNCTION PairLoadOf<V> contact_load(const HertzMindlin& law, R overlap, R radius, V normal,
                                                       V point, V r, R m_eff, V vi, V vj, V wi, V wj,
                                                       V& tangential, double dt) {
  const V arm_i = point;
  const V arm_j = point - r;
  const V v_rel = vj + cross(wj, arm_j) - vi - cross(wi, arm_i);
  const ContactResponseOf<V> c = law.evaluate(overlap, radius, m_eff, normal, v_rel, wi - wj, tangential, dt);
  tangential = c.tangential_displacement;
  return {c.force_i, cross(arm_i, c.force_i) + c.rolling_torque_i, cross(arm_j, -c.force_i) - c.rolling_torque_i,
          -c.normal_velocity};
}

// The per-pair outputs of the pair kernels, indexed by pair.
template <class MemorySpace>
struct PairRecord {
  Kokkos::View<double*[3], MemorySpace> force, torque_i, torque_j, tangential;
  Kokkos::View<double* [2], MemorySpace> warm;
  Kokkos::View<double*, MemorySpace> overlap;  // delta_n [m] of a touching pair, else 0
  Kokkos::View<int*, MemorySpace> touching;

  // A pair not in contact: no force or torque, no tangential history, a cold GP start. A pair
  // that was not active (touching or cohesive) at the last evaluation already holds exactly that:
  // the list build zero-fills its buffers and marks the pairs it carries history for as touching.
  // So only a change is written; most candidates of elongated shapes stay apart step after step,
  // and clearing them again was a sixth of the spheroid step.
  KOKKOS_FORCEINLINE_FUNCTION void separated(int p, bool was_active) const {
    if (!was_active) return;
    store3(tangential, p, Vec3{});
    warm(p, 0) = warm(p, 1) = -1;
    touching(p) = 0;
    overlap(p) = 0;
    store_load(p, PairLoad{});
  }

  KOKKOS_FORCEINLINE_FUNCTION void store_load(int p, const PairLoad& load) const {
    store3(force, p, load.force_i);
    store3(torque_i, p, load.torque_i);
    store3(torque_j, p, load.torque_j);
  }
};

// The largest normal approach speed of touching surfaces since the run began: the time step is
// sized for an approach speed, and the run's guard compares this with it. A maximum is the same
// whatever the order of the updates, so the atomic keeps runs deterministic; it is taken only
// when the stored value is exceeded (rare after the first contacts), so threads seldom contend.
template <class MemorySpace>
struct ApproachMonitor {
  Kokkos::View<double, MemorySpace> largest;
  KOKKOS_FORCEINLINE_FUNCTION void note(double approach_speed) const {
    if (approach_speed > largest()) Kokkos::atomic_fetch_max(&largest(), approach_speed);
  }
};

// What every pair kernel reads: the step, the contact law, the list, the particles and the
// per-pair buffers (DemSolver::pair_kernel_inputs fills it).
template <class MemorySpace>
struct PairKernelInputs {
  template <class T>
  using View = Kokkos::View<T, MemorySpace>;

  explicit PairKernelInputs(const HertzMindlin& contact_law) : law(contact_law) {}

  Box box;
  double dt = 0;
  HertzMindlin law;
  int num_pairs = 0;
  View<int*> first, second;
  View<double*[3]> x, v, omega;
  View<int*> shape;
  View<Shape*> table;
  View<ShapePair*> shape_pairs;  // per (shape_i, shape_j), num_shapes^2
  int num_shapes = 0;
  PairRecord<MemorySpace> record;
  ApproachMonitor<MemorySpace> approach;  // fed with each touching pair's PairLoad::approach_speed

  KOKKOS_FORCEINLINE_FUNCTION const ShapePair& shape_pair(int p) const {
    return shape_pairs(shape(first(p)) * num_shapes + shape(second(p)));
  }
};

// The pair list and what the last force evaluation left per pair, read-only (analysis, output).
template <class MemorySpace>
struct PairState {
  int num_pairs = 0;
  Kokkos::View<const int*, MemorySpace> first, second;  // first < second
  Kokkos::View<const int*, MemorySpace> offsets;        // n + 1: pairs whose first is i
  Kokkos::View<const int*, MemorySpace> reverse_offsets, reverse_pair;  // n + 1, pairs whose second is i
  Kokkos::View<const int*, MemorySpace> touching;  // mechanical contact
  Kokkos::View<const int*, MemorySpace> cohesive;  // van der Waals alone (a gap in (0, h_max))
  Kokkos::View<const double* [3], MemorySpace> force;      // on the first particle, all parts
  Kokkos::View<const double* [3], MemorySpace> vdw_force;  // its van der Waals part; empty without cohesion
};

// A pair's overlap as the guards and diagnostics read it: per smaller volume-equivalent diameter.
KOKKOS_INLINE_FUNCTION double overlap_ratio(double overlap, const Shape& si, const Shape& sj) {
  return overlap / min_with(si.equivalent_diameter, sj.equivalent_diameter);
}

KOKKOS_INLINE_FUNCTION double effective_mass(const Shape& si, const Shape& sj) {
  return si.mass * sj.mass / (si.mass + sj.mass);
}

}  // namespace fluidize
