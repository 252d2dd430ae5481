#pragma once
// A lower bound of the surface distance of two ellipsoids, cheap enough for every pair of a list
// build. By the separating-axis theorem, for any unit n the planes normal to n that touch the two
// bodies are phi(n) = n.r - h_i(n) - h_j(n) apart, h(n) = sqrt(n^T Q n) the support function, and
// no two points of the bodies are closer than that. The line of centres is one such n; the
// Perram-Wertheim normal Q(l)^-1 r, Q(l) = (1 - l) Q_i + l Q_j, at the sphere answer
// l = h_i / (h_i + h_j) (one 3x3 solve, no iteration) is usually much nearer the common normal.
// In a settled bed of alpha 2.5, two thirds of the separated candidates still look in reach by
// the line of centres alone, 5 % with the second normal too (3.4 % by the exact distance, which
// costs 7x as much).
#include "core/mat3.hpp"
#include "kernels/laws/ellipsoid.hpp"

namespace fluidize {

// r = c_j - c_i; -infinity for r = 0 (pass it in, so the function stays device code).
KOKKOS_INLINE_FUNCTION double separation_lower_bound(Vec3 r, const Mat3& Qi, const Mat3& Qj, double coincident) {
  const double d2 = norm2(r);
  if (!(d2 > 0)) return coincident;
  const double d = kx::sqrt(d2);
  const double hi = support_height(Qi, r), hj = support_height(Qj, r);  // |r| h(r^)
  const double along_centres = d - (hi + hj) / d;
  const double l = hi / (hi + hj);
  const Vec3 n = normalized(solve_spd((1 - l) * Qi + l * Qj, r));
  const double across = dot(n, r) - support_height(Qi, n) - support_height(Qj, n);
  return max_with(along_centres, across);  // a NaN normal leaves the line of centres' bound
}

}  // namespace fluidize
