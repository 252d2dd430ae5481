#pragma once
// What the force evaluation reads of a particle's orientation, derived once per step rather than
// once per pair: the shape matrices A = R diag(a^-2..) R^T and Q = A^-1, and the angular
// velocity w = R I^-1 R^T L.
#include <Kokkos_Core.hpp>

#include "core/quaternion.hpp"
#include "core/shape.hpp"
#include "kernels/laws/ellipsoid.hpp"
#include "kernels/laws/rigid_rotation.hpp"

namespace fluidize {

template <class MemorySpace>
struct OrientationFrames {
  Kokkos::View<double* [6], MemorySpace> A, Q;
  Kokkos::View<double* [3], MemorySpace> angular_velocity;
  bool store_shape_matrices = true;  // false: only w (closed-form spheres read no A, Q)

  KOKKOS_INLINE_FUNCTION void store(int i, Quat q, Vec3 angular_momentum, const Shape& s) const {
    store_with(i, q, angular_velocity_of(q, angular_momentum, s.inertia, is_sphere(s)), s);
  }
  // The same with w already computed (kernels/kick_and_drift.hpp).
  KOKKOS_INLINE_FUNCTION void store_with(int i, Quat q, Vec3 w, const Shape& s) const {
    if (store_shape_matrices) {
      SymmetricEntries<double> a, qm;
      frame_entries(q, s.semi_axes, a, qm);
      store_entries(i, a, qm);
    }
    store3(angular_velocity, i, w);
  }
  // Row i of A and Q, in frame_entries' order: xx, yy, zz, xy, xz, yz.
  KOKKOS_INLINE_FUNCTION void store_entries(int i, const SymmetricEntries<double>& a,
                                            const SymmetricEntries<double>& qm) const {
    A(i, 0) = a.xx, A(i, 1) = a.yy, A(i, 2) = a.zz, A(i, 3) = a.xy, A(i, 4) = a.xz, A(i, 5) = a.yz;
    Q(i, 0) = qm.xx, Q(i, 1) = qm.yy, Q(i, 2) = qm.zz, Q(i, 3) = qm.xy, Q(i, 4) = qm.xz, Q(i, 5) = qm.yz;
  }
#if FLUIDIZE_HOST_LANES
  // Lane k of A's then Q's entries, in the same order.
  void store_entries(int i, const lanes::LaneRows<12>& entries, int k) const {
    for (int e = 0; e < 6; ++e) A(i, e) = entries(e, k), Q(i, e) = entries(6 + e, k);
  }
#endif
};

}  // namespace fluidize
