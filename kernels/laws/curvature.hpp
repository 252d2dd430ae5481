#pragma once
// Surface curvature of ellipsoids at a contact and the Hertz effective radius
// (docs/contact-algorithms.md section 5, tensor form: no eigen-solve).
#include "core/mat3.hpp"

namespace fluidize {

// Curvature tensor (second fundamental form) of the surface x^T A x = 1 at x, expressed in the
// plane with unit normal n: W = P A P / |A x|, P = I - n n^T. When n is the surface's own normal
// at x its two non-zero eigenvalues are the principal curvatures; at a contact n is the common
// normal, which differs from each surface normal only by the small GP tilt.
KOKKOS_INLINE_FUNCTION Mat3 surface_curvature_tensor(const Mat3& A, Vec3 x, Vec3 n) {
  const Mat3 P = Mat3::identity() - Mat3::outer(n, n);
  return (1.0 / norm(A * x)) * (P * A * P);
}

// An orthonormal pair (e1, e2) spanning the plane normal to the unit vector n. Built from the
// coordinate axis least aligned with n so the cross product never degenerates.
KOKKOS_INLINE_FUNCTION void tangent_basis(Vec3 n, Vec3& e1, Vec3& e2) {
  const double ax = kx::abs(n.x), ay = kx::abs(n.y), az = kx::abs(n.z);
  const Vec3 least = (ax <= ay && ax <= az) ? Vec3{1, 0, 0} : (ay <= az ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
  e1 = normalized(cross(n, least));
  e2 = cross(n, e1);
}

// det K for the 2x2 gap Hessian K = E^T (W_i + W_j) E (E = tangent basis of n). It equals
// (1/R_i - 1/R_i')(1/R_j - 1/R_j') sin^2(theta) + (1/R_i + 1/R_j)(1/R_i' + 1/R_j'), the factor the
// paper's van der Waals term and Johnson's Hertz radius share. A flat wall passes W_j = 0.
KOKKOS_INLINE_FUNCTION double gap_hessian_determinant(const Mat3& Wi, const Mat3& Wj, Vec3 n) {
  Vec3 e1, e2;
  tangent_basis(n, e1, e2);
  const Mat3 W = Wi + Wj;
  const double k11 = dot(e1, W * e1), k12 = dot(e1, W * e2);
  const double k21 = dot(e2, W * e1), k22 = dot(e2, W * e2);
  return k11 * k22 - k12 * k21;
}

KOKKOS_INLINE_FUNCTION double radius_from_hessian_determinant(double det) { return det > 0 ? 1.0 / kx::sqrt(det) : 0.0; }

// Hertz effective radius R* = 1/sqrt(det K) (Johnson 1985, section 4.2): R1 R2/(R1 + R2) for
// spheres, the Gaussian radius sqrt(R R') for an ellipsoid on a flat wall. det K > 0 for any pair
// of strictly convex surfaces; a degenerate (flat-on-flat) input returns 0 rather than inf/NaN.
KOKKOS_INLINE_FUNCTION double effective_radius(const Mat3& Wi, const Mat3& Wj, Vec3 n) {
  return radius_from_hessian_determinant(gap_hessian_determinant(Wi, Wj, n));
}

}  // namespace fluidize
