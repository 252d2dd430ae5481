#pragma once
// A few doubles in one SIMD register, for host kernels that run independent contacts or
// particles in lock-step (kernels/*_lanes.hpp). Built on the GCC vector extensions:
// +, -, *, /, the square root and comparisons act lane by lane and are IEEE-exact like their
// scalar forms, so with no fused multiply-add (Fluidize never enables FMA contraction) a lane
// computes the very bits the scalar code computes. Host only, with GCC or Clang (both run the
// bitwise tests: the openmp and clang presets): device builds (nvcc) and other compilers get
// FLUIDIZE_HOST_LANES 0 and the one-item forms.
#include <cstring>

#include "core/mat3.hpp"

#if !defined(__CUDACC__) && !defined(__HIPCC__) && defined(__GNUC__) && \
    defined(__x86_64__)
#define FLUIDIZE_HOST_LANES 1
#include <immintrin.h>
#else
#define FLUIDIZE_HOST_LANES 0
#endif

#if FLUIDIZE_HOST_LANES
namespace fluidize::lanes {

// Eight lanes where the build targets AVX-512, four with AVX2, two (SSE2, every x86-64) otherwise
// (FLUIDIZE_SIMD).
#if defined(__AVX512F__)
#define FLUIDIZE_LANE_BYTES 64
#elif defined(__AVX__)
#define FLUIDIZE_LANE_BYTES 32
#else
#define FLUIDIZE_LANE_BYTES 16
#endif
constexpr int width = FLUIDIZE_LANE_BYTES / 8;
using Real = double __attribute__((vector_size(FLUIDIZE_LANE_BYTES)));
// The type GCC gives a comparison of Real lanes (long: 64 bits on x86-64); a true lane has all bits set.
using Mask = long __attribute__((vector_size(FLUIDIZE_LANE_BYTES)));

inline Real broadcast(double a) { return Real{} + a; }
inline Real select(Mask m, Real a, Real b) { return m ? a : b; }
inline Mask select(Mask m, Mask a, Mask b) { return m ? a : b; }
inline bool any(Mask m) {
  long long bits = 0;
  for (int k = 0; k < width; ++k) bits |= m[k];
  return bits != 0;
}
inline Real sqrt(Real a) {
#if defined(__AVX512F__)
  // The masked form with every lane on: GCC 12's _mm512_sqrt_pd trips -Wuninitialized on its
  // undefined pass-through operand.
  return _mm512_mask_sqrt_pd(a, static_cast<__mmask8>(0xff), a);
#elif defined(__AVX__)
  return _mm256_sqrt_pd(a);
#else
  return _mm_sqrt_pd(a);
#endif
}
// fabs: the sign bit cleared, so -0 and NaN come out as the scalar abs gives them.
inline Real abs(Real a) {
  const Mask magnitude = Mask{} + 0x7fffffffffffffffL;
  return reinterpret_cast<Real>(reinterpret_cast<Mask>(a) & magnitude);
}
// The lane forms of max_with / min_with (core/kokkos_compat.hpp), with the same NaN rule.
inline Real max_with(Real a, Real b) { return select(b > a, b, a); }
inline Real min_with(Real a, Real b) { return select(b < a, b, a); }

// No default member initializers: a kernel's local arrays of lanes would be zero-filled on every
// call (a memset of 14 KB per chunk of sphere pairs). Vec3{} is still zero.
struct Vec3 {
  Real x, y, z;
};
inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
inline Vec3 operator*(Real s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline Real dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline Vec3 select(Mask m, const Vec3& a, const Vec3& b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

struct Quat {
  Real w, x, y, z;
};

// A symmetric 3x3 matrix; products keep Mat3's order of operations (core/mat3.hpp).
struct Symmetric {
  Real xx, yy, zz, xy, xz, yz;
};
inline Vec3 operator*(const Symmetric& a, const Vec3& v) {
  return {a.xx * v.x + a.xy * v.y + a.xz * v.z, a.xy * v.x + a.yy * v.y + a.yz * v.z,
          a.xz * v.x + a.yz * v.y + a.zz * v.z};
}

inline void set_lane(Vec3& a, int k, fluidize::Vec3 v) {
  a.x[k] = v.x;
  a.y[k] = v.y;
  a.z[k] = v.z;
}
inline void set_lane(Symmetric& a, int k, const Mat3& m) {
  a.xx[k] = m(0, 0), a.yy[k] = m(1, 1), a.zz[k] = m(2, 2);
  a.xy[k] = m(0, 1), a.xz[k] = m(0, 2), a.yz[k] = m(1, 2);
}
inline fluidize::Vec3 lane(const Vec3& a, int k) { return {a.x[k], a.y[k], a.z[k]}; }

// n vectors of lanes laid out for reading one lane at a time. Reading lane k of a vector held in
// a register, GCC stores the whole register to the stack again for every k; stored here once,
// each read is one load.
template <int n>
struct LaneRows {
  alignas(FLUIDIZE_LANE_BYTES) double at[n][width];

  template <class... Rows>
  explicit LaneRows(const Rows&... rows) {
    static_assert(sizeof...(rows) == n, "one row per vector");
    int j = 0;
    ((std::memcpy(at[j++], &rows, sizeof(Real))), ...);
  }
  double operator()(int row, int k) const { return at[row][k]; }
  fluidize::Vec3 vec3(int first_row, int k) const { return {at[first_row][k], at[first_row + 1][k], at[first_row + 2][k]}; }
};

}  // namespace fluidize::lanes
#endif
