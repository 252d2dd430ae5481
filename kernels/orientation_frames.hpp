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
    if (store_shape_matrices) {
      const EllipsoidFrame f = ellipsoid_frame(q, s.semi_axes);
      store_symmetric(A, i, f.A);
      store_symmetric(Q, i, f.Q);
    }
    // Isotropic inertia: w = L / I without the two rotations (which agree to rounding).
    store3(angular_velocity, i,
           is_sphere(s) ? (1.0 / s.inertia.x) * angular_momentum : angular_velocity_space(q, angular_momentum, s.inertia));
  }
};

}  // namespace fluidize
