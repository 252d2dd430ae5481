#pragma once
// Unit quaternions (w, x, y, z) for body-to-space rotations. q and -q are the same rotation.
#include "core/mat3.hpp"
#include "core/small_angle.hpp"

namespace fluidize {

struct Quat {
  double w = 1, x = 0, y = 0, z = 0;
};

// The Hamilton product of anything with members w, x, y, z: a Quat, or quaternions in SIMD
// lanes (kernels/laws/rotation_lanes.hpp), with the same operations.
template <class Q>
KOKKOS_INLINE_FUNCTION Q hamilton_product(const Q& a, const Q& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
KOKKOS_INLINE_FUNCTION Quat operator*(Quat a, Quat b) { return hamilton_product(a, b); }
KOKKOS_INLINE_FUNCTION double norm(Quat q) { return kx::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z); }
KOKKOS_INLINE_FUNCTION Quat normalized(Quat q) {
  const double s = 1.0 / norm(q);
  return {q.w * s, q.x * s, q.y * s, q.z * s};
}
KOKKOS_INLINE_FUNCTION Quat conjugate(Quat q) { return {q.w, -q.x, -q.y, -q.z}; }

// Rotation by angle about a unit axis.
KOKKOS_INLINE_FUNCTION Quat axis_angle(Vec3 axis, double angle) {
  const SinCos half = small_angle_sincos(0.5 * angle);
  return {half.cos, half.sin * axis.x, half.sin * axis.y, half.sin * axis.z};
}

// The rotation matrix of a unit quaternion's components, for a double or a SIMD lane type.
template <class T>
KOKKOS_INLINE_FUNCTION void rotation_entries(T w, T x, T y, T z, T (&m)[3][3]) {
  m[0][0] = 1 - 2 * (y * y + z * z);
  m[0][1] = 2 * (x * y - w * z);
  m[0][2] = 2 * (x * z + w * y);
  m[1][0] = 2 * (x * y + w * z);
  m[1][1] = 1 - 2 * (x * x + z * z);
  m[1][2] = 2 * (y * z - w * x);
  m[2][0] = 2 * (x * z - w * y);
  m[2][1] = 2 * (y * z + w * x);
  m[2][2] = 1 - 2 * (x * x + y * y);
}
KOKKOS_INLINE_FUNCTION Mat3 rotation_matrix(Quat q) {
  Mat3 r;
  rotation_entries(q.w, q.x, q.y, q.z, r.m);
  return r;
}

KOKKOS_INLINE_FUNCTION Vec3 rotate(Quat q, Vec3 v) { return rotation_matrix(q) * v; }
KOKKOS_INLINE_FUNCTION Vec3 rotate_inverse(Quat q, Vec3 v) { return transpose_times(rotation_matrix(q), v); }

template <class View>
KOKKOS_INLINE_FUNCTION Quat load_quat(const View& v, int i) {
  return {v(i, 0), v(i, 1), v(i, 2), v(i, 3)};
}
template <class View>
KOKKOS_INLINE_FUNCTION void store_quat(const View& v, int i, Quat q) {
  v(i, 0) = q.w;
  v(i, 1) = q.x;
  v(i, 2) = q.y;
  v(i, 3) = q.z;
}

}  // namespace fluidize
