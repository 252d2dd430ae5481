#pragma once
// 3x3 matrices for shape tensors and rotations; generic algebra beat a spheroid-specialised
// closed form in the prototype (shorter dependency chains), so this stays plain.
#include "core/vec3.hpp"

namespace fluidize {

struct Mat3 {
  double m[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};

  KOKKOS_INLINE_FUNCTION double operator()(int r, int c) const { return m[r][c]; }
  KOKKOS_INLINE_FUNCTION double& operator()(int r, int c) { return m[r][c]; }

  KOKKOS_INLINE_FUNCTION static Mat3 identity() { return diagonal({1, 1, 1}); }
  KOKKOS_INLINE_FUNCTION static Mat3 diagonal(Vec3 d) {
    Mat3 a;
    a.m[0][0] = d.x;
    a.m[1][1] = d.y;
    a.m[2][2] = d.z;
    return a;
  }
  KOKKOS_INLINE_FUNCTION static Mat3 outer(Vec3 u, Vec3 v) {
    Mat3 a;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) a.m[r][c] = u[r] * v[c];
    return a;
  }
  KOKKOS_INLINE_FUNCTION Vec3 column(int c) const { return {m[0][c], m[1][c], m[2][c]}; }
};

KOKKOS_INLINE_FUNCTION Vec3 operator*(const Mat3& a, Vec3 v) {
  return {a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z,
          a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z,
          a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z};
}
KOKKOS_INLINE_FUNCTION Mat3 operator*(const Mat3& a, const Mat3& b) {
  Mat3 c;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k)
      c.m[r][k] = a.m[r][0] * b.m[0][k] + a.m[r][1] * b.m[1][k] + a.m[r][2] * b.m[2][k];
  return c;
}
KOKKOS_INLINE_FUNCTION Mat3 operator+(const Mat3& a, const Mat3& b) {
  Mat3 c;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) c.m[r][k] = a.m[r][k] + b.m[r][k];
  return c;
}
KOKKOS_INLINE_FUNCTION Mat3 operator-(const Mat3& a, const Mat3& b) {
  Mat3 c;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) c.m[r][k] = a.m[r][k] - b.m[r][k];
  return c;
}
KOKKOS_INLINE_FUNCTION Mat3 operator*(double s, const Mat3& a) {
  Mat3 c;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) c.m[r][k] = s * a.m[r][k];
  return c;
}
KOKKOS_INLINE_FUNCTION Mat3 transpose(const Mat3& a) {
  Mat3 t;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) t.m[r][k] = a.m[k][r];
  return t;
}
KOKKOS_INLINE_FUNCTION Vec3 transpose_times(const Mat3& a, Vec3 v) {
  return {a.m[0][0] * v.x + a.m[1][0] * v.y + a.m[2][0] * v.z,
          a.m[0][1] * v.x + a.m[1][1] * v.y + a.m[2][1] * v.z,
          a.m[0][2] * v.x + a.m[1][2] * v.y + a.m[2][2] * v.z};
}
KOKKOS_INLINE_FUNCTION double determinant(const Mat3& a) {
  return a.m[0][0] * (a.m[1][1] * a.m[2][2] - a.m[1][2] * a.m[2][1]) -
         a.m[0][1] * (a.m[1][0] * a.m[2][2] - a.m[1][2] * a.m[2][0]) +
         a.m[0][2] * (a.m[1][0] * a.m[2][1] - a.m[1][1] * a.m[2][0]);
}
KOKKOS_INLINE_FUNCTION double quadratic_form(const Mat3& a, Vec3 v) { return dot(v, a * v); }

// Solves a x = b for symmetric positive definite a (Cholesky, no pivoting needed).
KOKKOS_INLINE_FUNCTION Vec3 solve_spd(const Mat3& a, Vec3 b) {
  const double l00 = kx::sqrt(a.m[0][0]);
  const double l10 = a.m[1][0] / l00;
  const double l20 = a.m[2][0] / l00;
  const double l11 = kx::sqrt(a.m[1][1] - l10 * l10);
  const double l21 = (a.m[2][1] - l20 * l10) / l11;
  const double l22 = kx::sqrt(a.m[2][2] - l20 * l20 - l21 * l21);
  const double y0 = b.x / l00;
  const double y1 = (b.y - l10 * y0) / l11;
  const double y2 = (b.z - l20 * y0 - l21 * y1) / l22;
  const double x2 = y2 / l22;
  const double x1 = (y1 - l21 * x2) / l11;
  const double x0 = (y0 - l10 * x1 - l20 * x2) / l00;
  return {x0, x1, x2};
}

}  // namespace fluidize

namespace fluidize {

// Symmetric matrices stored as 6 values (xx, yy, zz, xy, xz, yz) in (n, 6) views.
template <class View>
KOKKOS_INLINE_FUNCTION void store_symmetric(const View& v, int i, const Mat3& a) {
  v(i, 0) = a.m[0][0];
  v(i, 1) = a.m[1][1];
  v(i, 2) = a.m[2][2];
  v(i, 3) = a.m[0][1];
  v(i, 4) = a.m[0][2];
  v(i, 5) = a.m[1][2];
}
// v^T A v from the six stored values, without forming a Mat3: the pair kernel's rejection test
// runs it for every candidate, where building the matrix first kept it out of line.
template <class View>
KOKKOS_FORCEINLINE_FUNCTION double stored_quadratic_form(const View& a, int i, Vec3 v) {
  return a(i, 0) * v.x * v.x + a(i, 1) * v.y * v.y + a(i, 2) * v.z * v.z +
         2 * (a(i, 3) * v.x * v.y + a(i, 4) * v.x * v.z + a(i, 5) * v.y * v.z);
}
template <class View>
KOKKOS_INLINE_FUNCTION Mat3 load_symmetric(const View& v, int i) {
  Mat3 a;
  a.m[0][0] = v(i, 0);
  a.m[1][1] = v(i, 1);
  a.m[2][2] = v(i, 2);
  a.m[0][1] = a.m[1][0] = v(i, 3);
  a.m[0][2] = a.m[2][0] = v(i, 4);
  a.m[1][2] = a.m[2][1] = v(i, 5);
  return a;
}

}  // namespace fluidize
