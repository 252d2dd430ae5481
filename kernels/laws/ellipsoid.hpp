#pragma once
// Space-frame shape matrices of an ellipsoid and the few surface queries built on them
// (docs/contact-algorithms.md section 1). Points are relative to the ellipsoid's centre.
#include "core/quaternion.hpp"

namespace fluidize {

// Surface x^T A x = 1. Q = A^-1 is kept alongside: support points, wall distances and the
// contact curve need it, and inverting per pair would cost a solve each time.
struct EllipsoidFrame {
  Mat3 A;  // R diag(a^-2, b^-2, c^-2) R^T
  Mat3 Q;  // R diag(a^2, b^2, c^2) R^T
};

// q is normalised here, so a slightly drifted quaternion still gives a rigid rotation.
KOKKOS_INLINE_FUNCTION EllipsoidFrame ellipsoid_frame(Quat q, Vec3 semi_axes) {
  const Mat3 R = rotation_matrix(normalized(q));
  EllipsoidFrame e;
  for (int k = 0; k < 3; ++k) {
    const Vec3 axis = R.column(k);
    const double a2 = semi_axes[k] * semi_axes[k];
    e.A = e.A + (1.0 / a2) * Mat3::outer(axis, axis);
    e.Q = e.Q + a2 * Mat3::outer(axis, axis);
  }
  return e;
}

// F(x) = x^T A x - 1: negative inside, zero on the surface.
KOKKOS_INLINE_FUNCTION double shape_function(const Mat3& A, Vec3 x) { return dot(x, A * x) - 1; }

// Outward unit normal at a surface point x (the direction of grad F = 2 A x).
KOKKOS_INLINE_FUNCTION Vec3 outward_normal(const Mat3& A, Vec3 x) { return normalized(A * x); }

// Distance from the centre to the tangent plane with outward normal n (support function).
KOKKOS_INLINE_FUNCTION double support_height(const Mat3& Q, Vec3 n) { return kx::sqrt(dot(n, Q * n)); }

// The surface point whose outward normal is the unit vector n: the point farthest along n.
KOKKOS_INLINE_FUNCTION Vec3 support_point(const Mat3& Q, Vec3 n) { return (Q * n) / support_height(Q, n); }

}  // namespace fluidize
