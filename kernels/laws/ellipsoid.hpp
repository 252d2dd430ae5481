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

// The six distinct entries (xx, yy, zz, xy, xz, yz) of A and Q, for one body or a lane of bodies,
// summed over the axes from zero. q is normalised here, so a slightly drifted quaternion still
// gives a rigid rotation.
template <class Q, class V, class R>
KOKKOS_INLINE_FUNCTION void frame_entries(const Q& q, const V& semi_axes, R (&A)[6], R (&Qm)[6]) {
  const auto rotation = rotation_of(normalized_quaternion(q));
  const R semi[3] = {semi_axes.x, semi_axes.y, semi_axes.z};
  constexpr int row[6] = {0, 1, 2, 0, 0, 1}, col[6] = {0, 1, 2, 1, 2, 2};
  for (int e = 0; e < 6; ++e) A[e] = Qm[e] = simd::broadcast<R>(0.0);
  for (int k = 0; k < 3; ++k) {
    const R a2 = semi[k] * semi[k];
    const R inverse_a2 = 1.0 / a2;
    for (int e = 0; e < 6; ++e) {
      const R outer = rotation.m[row[e]][k] * rotation.m[col[e]][k];
      A[e] = A[e] + inverse_a2 * outer;
      Qm[e] = Qm[e] + a2 * outer;
    }
  }
}

KOKKOS_INLINE_FUNCTION Mat3 symmetric_from_entries(const double (&s)[6]) {
  Mat3 m;
  m.m[0][0] = s[0], m.m[1][1] = s[1], m.m[2][2] = s[2];
  m.m[0][1] = m.m[1][0] = s[3];
  m.m[0][2] = m.m[2][0] = s[4];
  m.m[1][2] = m.m[2][1] = s[5];
  return m;
}

KOKKOS_INLINE_FUNCTION EllipsoidFrame ellipsoid_frame(Quat q, Vec3 semi_axes) {
  double a[6], qm[6];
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
