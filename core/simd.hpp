#pragma once
// The value types a physical law is written for, once: double in device kernels and in host
// scalar code, and on GCC host builds lanes::Real, several contacts or particles in one SIMD
// register (core/lanes.hpp). A law is a template over its vector type V (Vec3 or lanes::Vec3);
// arithmetic, dot and cross overload for both, and the few operations that differ are here,
// called as simd::name:
//   real_of<V>, mask_of<V>   the scalar type and the per-lane truth type (bool for double);
//   select(m, a, b)          a where m holds, else b (both already computed);
//   any(m), mask_not(m), broadcast<R>(x), sqrt(x), abs(x), max_with(a, b), min_with(a, b),
//   count_of<V> and count_where(c, m) (adds one where m holds).
// A law written this way computes, in every lane, the operations of its scalar form in the same
// order, so a lane returns the scalar bits (no fused multiply-add: FluidizeWarnings.cmake).
#include "core/kokkos_compat.hpp"
#include "core/lanes.hpp"
#include "core/vec3.hpp"

// A law's lock-step loop (the GP root solve): out of line on the host, where inlined into its
// caller it made the caller spill its lanes (spheroid beds 4-6 % slower, measured); inline in
// device code.
#if defined(__CUDACC__) || defined(__HIPCC__)
#define FLUIDIZE_LOOP_FUNCTION KOKKOS_INLINE_FUNCTION
#else
#define FLUIDIZE_LOOP_FUNCTION inline __attribute__((noinline))
#endif

namespace fluidize::simd {

template <class V>
struct traits;
template <>
struct traits<Vec3> {
  using real = double;
  using mask = bool;
  using count = int;
};
template <class V>
using real_of = typename traits<V>::real;
template <class V>
using mask_of = typename traits<V>::mask;
// A count per lane (curve evaluations): int, or lanes::Mask counting up by one per true lane.
template <class V>
using count_of = typename traits<V>::count;

template <class R>
KOKKOS_FORCEINLINE_FUNCTION R broadcast(double x) {
  return x;
}
KOKKOS_FORCEINLINE_FUNCTION double select(bool m, double a, double b) { return m ? a : b; }
KOKKOS_FORCEINLINE_FUNCTION Vec3 select(bool m, Vec3 a, Vec3 b) { return m ? a : b; }
KOKKOS_FORCEINLINE_FUNCTION bool any(bool m) { return m; }
KOKKOS_FORCEINLINE_FUNCTION bool mask_not(bool m) { return !m; }
KOKKOS_FORCEINLINE_FUNCTION void count_where(int& count, bool m) { count += m; }
KOKKOS_FORCEINLINE_FUNCTION double sqrt(double x) { return kx::sqrt(x); }
KOKKOS_FORCEINLINE_FUNCTION double abs(double x) { return kx::abs(x); }
KOKKOS_FORCEINLINE_FUNCTION double max_with(double a, double b) { return fluidize::max_with(a, b); }
KOKKOS_FORCEINLINE_FUNCTION double min_with(double a, double b) { return fluidize::min_with(a, b); }

#if FLUIDIZE_HOST_LANES
template <>
struct traits<lanes::Vec3> {
  using real = lanes::Real;
  using mask = lanes::Mask;
  using count = lanes::Mask;
};
template <>
inline lanes::Real broadcast<lanes::Real>(double x) {
  return lanes::broadcast(x);
}
inline lanes::Real select(lanes::Mask m, lanes::Real a, lanes::Real b) { return lanes::select(m, a, b); }
inline lanes::Mask select(lanes::Mask m, lanes::Mask a, lanes::Mask b) { return lanes::select(m, a, b); }
inline lanes::Vec3 select(lanes::Mask m, const lanes::Vec3& a, const lanes::Vec3& b) { return lanes::select(m, a, b); }
inline bool any(lanes::Mask m) { return lanes::any(m); }
inline lanes::Mask mask_not(lanes::Mask m) { return ~m; }
inline void count_where(lanes::Mask& count, lanes::Mask m) { count -= m; }  // a true lane is -1
inline lanes::Real sqrt(lanes::Real x) { return lanes::sqrt(x); }
inline lanes::Real abs(lanes::Real x) { return lanes::abs(x); }
inline lanes::Real max_with(lanes::Real a, lanes::Real b) { return lanes::max_with(a, b); }
inline lanes::Real min_with(lanes::Real a, lanes::Real b) { return lanes::min_with(a, b); }
#endif

}  // namespace fluidize::simd
