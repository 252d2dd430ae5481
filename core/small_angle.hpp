#pragma once
// sin and cos of the angles one time step turns a particle by (|x| ~ 1e-5..1e-2 rad): a Taylor
// polynomial below 0.1 rad, whose truncation error (x^11/11!, x^12/12!) is under 1e-18 of the
// result, so it agrees with libm to rounding; libm above. libm's sincos was a twentieth of a
// sphere step and the spheroid rotation calls it ten times per particle.
#include "core/kokkos_compat.hpp"
#include "core/lanes.hpp"

namespace fluidize {

struct SinCos {
  double sin = 0, cos = 1;
};

// The Taylor polynomials for |x| < 0.1, for a double or a SIMD lane type (core/simd.hpp), with
// the same bits. Horner in x^2 with the coefficients folded at compile time (a
// division per term would cost more than libm).
template <class T>
KOKKOS_FORCEINLINE_FUNCTION void small_angle_polynomials(T x, T& sin_x, T& cos_x) {
  const T x2 = x * x;
  constexpr double s3 = -1.0 / 6, s5 = 1.0 / 120, s7 = -1.0 / 5040, s9 = 1.0 / 362880, s11 = -1.0 / 39916800;
  constexpr double c2 = -1.0 / 2, c4 = 1.0 / 24, c6 = -1.0 / 720, c8 = 1.0 / 40320, c10 = -1.0 / 3628800;
  sin_x = x + x * x2 * (s3 + x2 * (s5 + x2 * (s7 + x2 * (s9 + x2 * s11))));
  cos_x = 1 + x2 * (c2 + x2 * (c4 + x2 * (c6 + x2 * (c8 + x2 * c10))));
}

KOKKOS_INLINE_FUNCTION SinCos small_angle_sincos(double x) {
  if (!(kx::abs(x) < 0.1)) return {kx::sin(x), kx::cos(x)};
  SinCos r;
  small_angle_polynomials(x, r.sin, r.cos);
  return r;
}

// The forms a law written for both value types calls (core/simd.hpp): `small` says whether the
// angle was within the polynomial's range. The scalar form takes libm beyond it, so it has no
// need to clear the flag; a lane beyond it clears it (or is NaN), and the caller redoes that
// lane's particles with the scalar form.
KOKKOS_INLINE_FUNCTION SinCos small_angle_sincos(double x, bool&) { return small_angle_sincos(x); }
#if FLUIDIZE_HOST_LANES
struct SinCosLanes {
  lanes::Real sin, cos;
};
KOKKOS_FORCEINLINE_FUNCTION SinCosLanes small_angle_sincos(lanes::Real x, lanes::Mask& small) {
  small &= lanes::abs(x) < 0.1;
  SinCosLanes r;
  small_angle_polynomials(x, r.sin, r.cos);
  return r;
}
#endif

}  // namespace fluidize
