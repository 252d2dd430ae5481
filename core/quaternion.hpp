#pragma once
// Unit quaternions (w, x, y, z) for body-to-space rotations. q and -q are the same rotation.
#include "core/mat3.hpp"
#include "core/simd.hpp"
#include "core/small_angle.hpp"

namespace fluidize {

struct Quat {
  double w = 1, x = 0, y = 0, z = 0;
};

// The quaternion type of a vector type: Quat for Vec3, lanes::Quat for lanes::Vec3.
template <class V>
struct quaternion_for;
template <>
struct quaternion_for<Vec3> {
  using type = Quat;
};
#if FLUIDIZE_HOST_LANES
template <>
struct quaternion_for<lanes::Vec3> {
  using type = lanes::Quat;
};
#endif

namespace simd {
KOKKOS_INLINE_FUNCTION Quat select(bool m, Quat a, Quat b) { return m ? a : b; }
#if FLUIDIZE_HOST_LANES
inline lanes::Quat select(lanes::Mask m, const lanes::Quat& a, const lanes::Quat& b) {
  return {lanes::select(m, a.w, b.w), lanes::select(m, a.x, b.x), lanes::select(m, a.y, b.y),
          lanes::select(m, a.z, b.z)};
}
#endif
}  // namespace simd

// The Hamilton product of anything with members w, x, y, z: a Quat, or quaternions in SIMD
// lanes, with the same operations.
template <class Q>
KOKKOS_FORCEINLINE_FUNCTION Q hamilton_product(const Q& a, const Q& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
KOKKOS_INLINE_FUNCTION Quat operator*(Quat a, Quat b) { return hamilton_product(a, b); }
KOKKOS_INLINE_FUNCTION double norm(Quat q) { return kx::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z); }
template <class Q>
KOKKOS_FORCEINLINE_FUNCTION Q normalized_quaternion(const Q& q) {
  const auto s = 1.0 / simd::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w * s, q.x * s, q.y * s, q.z * s};
}
KOKKOS_INLINE_FUNCTION Quat normalized(Quat q) { return normalized_quaternion(q); }
KOKKOS_INLINE_FUNCTION Quat conjugate(Quat q) { return {q.w, -q.x, -q.y, -q.z}; }

// Rotation by angle about a unit axis (`small`: small_angle_sincos).
template <class V, class R, class M>
KOKKOS_FORCEINLINE_FUNCTION typename quaternion_for<V>::type axis_angle(const V& axis, R angle, M& small) {
  const auto half = small_angle_sincos(0.5 * angle, small);
  return {half.cos, half.sin * axis.x, half.sin * axis.y, half.sin * axis.z};
}
KOKKOS_INLINE_FUNCTION Quat axis_angle(Vec3 axis, double angle) {
  bool small = true;
  return axis_angle(axis, angle, small);
}

// The rotation matrix of a unit quaternion's components, for a double or a SIMD lane type.
template <class T>
KOKKOS_FORCEINLINE_FUNCTION void rotation_entries(T w, T x, T y, T z, T (&m)[3][3]) {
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

// The rotation matrix of a quaternion of either value type, and its products with Mat3's order
// of operations.
template <class R>
struct RotationOf {
  R m[3][3];
};
template <class Q>
KOKKOS_FORCEINLINE_FUNCTION auto rotation_of(const Q& q) {
  RotationOf<decltype(Q::w)> r;
  rotation_entries(q.w, q.x, q.y, q.z, r.m);
  return r;
}
template <class R, class V>
KOKKOS_FORCEINLINE_FUNCTION V times(const RotationOf<R>& a, const V& v) {
  return {a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z, a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z,
          a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z};
}
template <class R, class V>
KOKKOS_FORCEINLINE_FUNCTION V transpose_times(const RotationOf<R>& a, const V& v) {
  return {a.m[0][0] * v.x + a.m[1][0] * v.y + a.m[2][0] * v.z, a.m[0][1] * v.x + a.m[1][1] * v.y + a.m[2][1] * v.z,
          a.m[0][2] * v.x + a.m[1][2] * v.y + a.m[2][2] * v.z};
}

KOKKOS_INLINE_FUNCTION Vec3 rotate(Quat q, Vec3 v) { return times(rotation_of(q), v); }
KOKKOS_INLINE_FUNCTION Vec3 rotate_inverse(Quat q, Vec3 v) { return transpose_times(rotation_of(q), v); }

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
