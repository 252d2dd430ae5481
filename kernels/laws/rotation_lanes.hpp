#pragma once
// The rotation half of the integrator for lanes::width particles in SIMD lanes: quaternion
// products, the small-angle sin/cos, the free rotation's splitting (kernels/laws/rigid_rotation.hpp)
// and the shape frames and angular velocity (kernels/orientation_frames.hpp). Each function
// performs its scalar twin's operations in the same order, so a lane gets the scalar bits.
// The sin/cos polynomial holds below 0.1 rad; a lane beyond clears `small`, and the caller
// redoes that group with the scalar code. Host only (core/lanes.hpp).
#include "core/lanes.hpp"
#include "core/quaternion.hpp"

#if FLUIDIZE_HOST_LANES
namespace fluidize::lanes {

struct Quat {
  Real w, x, y, z;
};

inline Quat operator*(const Quat& a, const Quat& b) { return hamilton_product(a, b); }
inline Quat normalized(const Quat& q) {
  const Real s = 1.0 / sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w * s, q.x * s, q.y * s, q.z * s};
}
inline Quat select(Mask m, const Quat& a, const Quat& b) {
  return {select(m, a.w, b.w), select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

struct SinCos {
  Real sin, cos;
};

// small_angle_sincos without its libm branch: lanes at or beyond 0.1 rad (or NaN) clear `small`.
inline SinCos small_angle_sincos(Real x, Mask& small) {
  small &= abs(x) < 0.1;
  SinCos r;
  small_angle_polynomials(x, r.sin, r.cos);
  return r;
}

inline Quat axis_angle(const Vec3& axis, Real angle, Mask& small) {
  const SinCos half = small_angle_sincos(0.5 * angle, small);
  return {half.cos, half.sin * axis.x, half.sin * axis.y, half.sin * axis.z};
}

struct Rotation {
  Real m[3][3];
};

inline Rotation rotation_matrix(const Quat& q) {
  Rotation r;
  rotation_entries(q.w, q.x, q.y, q.z, r.m);
  return r;
}
inline Vec3 operator*(const Rotation& a, const Vec3& v) {
  return {a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z,
          a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z,
          a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z};
}
inline Vec3 transpose_times(const Rotation& a, const Vec3& v) {
  return {a.m[0][0] * v.x + a.m[1][0] * v.y + a.m[2][0] * v.z,
          a.m[0][1] * v.x + a.m[1][1] * v.y + a.m[2][1] * v.z,
          a.m[0][2] * v.x + a.m[1][2] * v.y + a.m[2][2] * v.z};
}

// turn_about_body_axis; k is a compile-time axis so that l_body's components are fixed fields.
template <int k>
inline void turn_about_body_axis(Quat& q, Vec3& l_body, Real angle, Mask& small) {
  const SinCos half = small_angle_sincos(0.5 * angle, small);
  const Real zero = broadcast(0);
  q = q * Quat{half.cos, k == 0 ? half.sin : zero, k == 1 ? half.sin : zero, k == 2 ? half.sin : zero};
  Real* l[3] = {&l_body.x, &l_body.y, &l_body.z};
  Real& la = *l[(k + 1) % 3];
  Real& lb = *l[(k + 2) % 3];
  const SinCos full = small_angle_sincos(angle, small);
  const Real c = full.cos, sn = full.sin;
  const Real a_old = la, b_old = lb;
  la = c * a_old + sn * b_old;
  lb = -sn * a_old + c * b_old;
}

inline Quat rotate_free(Quat q, const Vec3& angular_momentum_space, const Vec3& inertia_body, double dt,
                        Mask& small) {
  Vec3 l_body = transpose_times(rotation_matrix(q), angular_momentum_space);
  const double h = 0.5 * dt;
  turn_about_body_axis<0>(q, l_body, h * l_body.x / inertia_body.x, small);
  turn_about_body_axis<1>(q, l_body, h * l_body.y / inertia_body.y, small);
  turn_about_body_axis<2>(q, l_body, dt * l_body.z / inertia_body.z, small);
  turn_about_body_axis<1>(q, l_body, h * l_body.y / inertia_body.y, small);
  turn_about_body_axis<0>(q, l_body, h * l_body.x / inertia_body.x, small);
  return normalized(q);
}

inline Vec3 angular_velocity_space(const Quat& q, const Vec3& angular_momentum_space,
                                   const Vec3& inertia_body) {
  const Rotation r = rotation_matrix(q);
  const Vec3 l_body = transpose_times(r, angular_momentum_space);
  return r * Vec3{l_body.x / inertia_body.x, l_body.y / inertia_body.y, l_body.z / inertia_body.z};
}

// ellipsoid_frame's A and Q (symmetric parts), summed over the axes from zero as it does.
inline void ellipsoid_frame(const Quat& q, const Vec3& semi_axes, Symmetric& A, Symmetric& Q) {
  const Rotation R = rotation_matrix(normalized(q));
  const Real* semi[3] = {&semi_axes.x, &semi_axes.y, &semi_axes.z};
  const Real zero = broadcast(0);
  A = {zero, zero, zero, zero, zero, zero};
  Q = A;
  for (int k = 0; k < 3; ++k) {
    const Real u0 = R.m[0][k], u1 = R.m[1][k], u2 = R.m[2][k];
    const Real a2 = *semi[k] * *semi[k];
    const Real inverse_a2 = 1.0 / a2;
    A.xx = A.xx + inverse_a2 * (u0 * u0), Q.xx = Q.xx + a2 * (u0 * u0);
    A.yy = A.yy + inverse_a2 * (u1 * u1), Q.yy = Q.yy + a2 * (u1 * u1);
    A.zz = A.zz + inverse_a2 * (u2 * u2), Q.zz = Q.zz + a2 * (u2 * u2);
    A.xy = A.xy + inverse_a2 * (u0 * u1), Q.xy = Q.xy + a2 * (u0 * u1);
    A.xz = A.xz + inverse_a2 * (u0 * u2), Q.xz = Q.xz + a2 * (u0 * u2);
    A.yz = A.yz + inverse_a2 * (u1 * u2), Q.yz = Q.yz + a2 * (u1 * u2);
  }
}

}  // namespace fluidize::lanes
#endif
