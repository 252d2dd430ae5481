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
      store_entries(i, a, qm, 0);
    }
    store3(angular_velocity, i, w);
  }
  // Row i of A and Q from frame_entries of one body, or of lane k of a lane of bodies.
  template <class R>
  KOKKOS_FORCEINLINE_FUNCTION void store_entries(int i, const SymmetricEntries<R>& a, const SymmetricEntries<R>& qm,
                                                 int k) const {
    A(i, 0) = lane_of(a.xx, k), A(i, 1) = lane_of(a.yy, k), A(i, 2) = lane_of(a.zz, k);
    A(i, 3) = lane_of(a.xy, k), A(i, 4) = lane_of(a.xz, k), A(i, 5) = lane_of(a.yz, k);
    Q(i, 0) = lane_of(qm.xx, k), Q(i, 1) = lane_of(qm.yy, k), Q(i, 2) = lane_of(qm.zz, k);
    Q(i, 3) = lane_of(qm.xy, k), Q(i, 4) = lane_of(qm.xz, k), Q(i, 5) = lane_of(qm.yz, k);
  }
  KOKKOS_INLINE_FUNCTION static double lane_of(double x, int) { return x; }
#if FLUIDIZE_HOST_LANES
  static double lane_of(lanes::Real x, int k) { return x[k]; }
#endif
};

}  // namespace fluidize
