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

// The six distinct entries of a symmetric matrix, of one body or of a lane of bodies.
template <class R>
struct SymmetricEntries {
  R xx, yy, zz, xy, xz, yz;
};

// A and Q of one body or of a lane of bodies, summed over the axes from zero. Named fields, not
// an array: an array of lanes was kept in memory, each sum a load and a store. q is normalised
// here, so a slightly drifted quaternion still gives a rigid rotation.
template <class Q, class V, class R>
KOKKOS_FORCEINLINE_FUNCTION void frame_entries(const Q& q, const V& semi_axes, SymmetricEntries<R>& A,
                                               SymmetricEntries<R>& Qm) {
  const auto rotation = rotation_of(normalized_quaternion(q));
  const R zero = simd::broadcast<R>(0.0);
  A = {zero, zero, zero, zero, zero, zero};
  Qm = A;
  const R semi[3] = {semi_axes.x, semi_axes.y, semi_axes.z};
  for (int k = 0; k < 3; ++k) {
    const R u0 = rotation.m[0][k], u1 = rotation.m[1][k], u2 = rotation.m[2][k];
    const R a2 = semi[k] * semi[k];
    const R inverse_a2 = 1.0 / a2;
    A.xx = A.xx + inverse_a2 * (u0 * u0), Qm.xx = Qm.xx + a2 * (u0 * u0);
    A.yy = A.yy + inverse_a2 * (u1 * u1), Qm.yy = Qm.yy + a2 * (u1 * u1);
    A.zz = A.zz + inverse_a2 * (u2 * u2), Qm.zz = Qm.zz + a2 * (u2 * u2);
    A.xy = A.xy + inverse_a2 * (u0 * u1), Qm.xy = Qm.xy + a2 * (u0 * u1);
    A.xz = A.xz + inverse_a2 * (u0 * u2), Qm.xz = Qm.xz + a2 * (u0 * u2);
    A.yz = A.yz + inverse_a2 * (u1 * u2), Qm.yz = Qm.yz + a2 * (u1 * u2);
  }
}

KOKKOS_INLINE_FUNCTION Mat3 symmetric_from_entries(const SymmetricEntries<double>& s) {
  Mat3 m;
  m.m[0][0] = s.xx, m.m[1][1] = s.yy, m.m[2][2] = s.zz;
  m.m[0][1] = m.m[1][0] = s.xy;
  m.m[0][2] = m.m[2][0] = s.xz;
  m.m[1][2] = m.m[2][1] = s.yz;
  return m;
}

KOKKOS_INLINE_FUNCTION EllipsoidFrame ellipsoid_frame(Quat q, Vec3 semi_axes) {
  SymmetricEntries<double> a, qm;
  frame_entries(q, semi_axes, a, qm);
  return {symmetric_from_entries(a), symmetric_from_entries(qm)};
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
