#pragma once
// Shape factors of a spheroid for the Hoelzer-Sommerfeld drag law (docs/model.md section 6).
//
// The spheroid has semi-axes (r_e, r_e, r_p) [m] and aspect ratio alpha = r_p / r_e; the flow
// direction makes the angle beta with its symmetry axis, passed as cos_beta (its sign does not
// matter). Every function depends only on the shape, not the size: results are dimensionless
// except the areas [m^2]. d_p is the volume-equivalent diameter, pi d_p^2 / 4 = pi r_e^2 alpha^(2/3).
//
// Only sqrt-based iterations are used (Carlson's R_C, the arithmetic-geometric mean), so the same
// expressions hold for prolate, oblate and spherical particles without branches or 0/0 near
// alpha = 1, and no inverse trigonometric function is needed on the device.
#include "core/constants.hpp"
#include "core/kokkos_compat.hpp"

namespace fluidize {

// Carlson's degenerate elliptic integral R_C(x, y) = 1/2 int_0^inf (t + x)^(-1/2) (t + y)^(-1) dt,
// x >= 0, y > 0. It is the closed form of both spheroid cases:
//   x < y: R_C = acos(sqrt(x/y)) / sqrt(y - x),   x > y: R_C = atanh(sqrt(1 - y/x)) / sqrt(x - y).
// Duplication x, y -> (x + l)/4, (y + l)/4 with l = 2 sqrt(x y) + y leaves R_C unchanged and
// shrinks s = (y - x) / (x + 2y) fourfold; once |s| < 1e-3 the series in s (Carlson, Numer. Math.
// 33 (1979) 1, and 10 (1995) 13) truncated after s^5 is exact to ~1e-18.
KOKKOS_INLINE_FUNCTION double carlson_rc(double x, double y) {
  double mean = (x + 2 * y) / 3;
  double s = (y - x) / (3 * mean);
  for (int iteration = 0; iteration < 40 && kx::abs(s) > 1e-3; ++iteration) {
    const double lambda = 2 * kx::sqrt(x) * kx::sqrt(y) + y;
    x = 0.25 * (x + lambda);
    y = 0.25 * (y + lambda);
    mean = (x + 2 * y) / 3;
    s = (y - x) / (3 * mean);
  }
  const double series = 1 + s * s * (3.0 / 10 + s * (1.0 / 7 + s * (3.0 / 8 + s * (9.0 / 22))));
  return series / kx::sqrt(mean);
}

// Perimeter of an ellipse with semi-axes a, b > 0 [same unit as a, b], by Gauss's AGM:
// P = (2 pi / M(a, b)) (a^2 - sum_n 2^(n-1) c_n^2), c_0^2 = a^2 - b^2, c_(n+1) = (a_n - b_n)/2.
// Converges quadratically (5 steps for b/a = 0.25).
KOKKOS_INLINE_FUNCTION double ellipse_perimeter(double a, double b) {
  double an = kx::fmax(a, b);
  double bn = kx::fmin(a, b);
  const double major2 = an * an;
  double weight = 0.5;  // 2^(n-1)
  double deficit = weight * (an - bn) * (an + bn);
  for (int iteration = 0; iteration < 16 && an - bn > 1e-15 * an; ++iteration) {
    const double c = 0.5 * (an - bn);
    const double a_next = 0.5 * (an + bn);
    bn = kx::sqrt(an) * kx::sqrt(bn);
    an = a_next;
    weight *= 2;
    deficit += weight * c * c;
  }
  return 2 * pi * (major2 - deficit) / an;
}

// S = 2 pi r_e^2 (1 + alpha^2 R_C(1, alpha^2)) [m^2]; with R_C's closed forms this is the familiar
// 2 pi r_e^2 + 2 pi r_e r_p asin(e)/e (prolate) and 2 pi r_e^2 + pi r_p^2 ln((1+e)/(1-e))/e (oblate).
KOKKOS_INLINE_FUNCTION double spheroid_surface_area(double r_e, double r_p) {
  const double alpha2 = (r_p / r_e) * (r_p / r_e);
  return 2 * pi * r_e * r_e * (1 + alpha2 * carlson_rc(1.0, alpha2));
}

// phi = (area of the volume-equivalent sphere) / (surface area) = 2 alpha^(2/3) / (1 + alpha^2 R_C(1,
// alpha^2)), exactly 1 for r_e == r_p.
KOKKOS_INLINE_FUNCTION double spheroid_sphericity(double r_e, double r_p) {
  const double alpha = r_p / r_e;
  const double alpha2 = alpha * alpha;
  return 2 * kx::cbrt(alpha2) / (1 + alpha2 * carlson_rc(1.0, alpha2));
}

// Area of the shadow on the plane normal to the flow [m^2]: pi r_e sqrt(r_e^2 cos^2 b + r_p^2 sin^2 b)
// (docs/model.md section 6), written as r_p^2 + (r_e^2 - r_p^2) cos^2 b so that a sphere gives pi r^2 exactly.
KOKKOS_INLINE_FUNCTION double spheroid_projected_area(double r_e, double r_p, double cos_beta) {
  const double c2 = kx::fmin(cos_beta * cos_beta, 1.0);
  return pi * r_e * kx::sqrt(r_p * r_p + (r_e * r_e - r_p * r_p) * c2);
}

// Mean longitudinal projected area [m^2]: the shadow seen from a direction n normal to the flow,
// averaged over all such n (a turn about the flow axis). With e_1 the unit normal to the flow in
// the plane of flow and axis, n = cos(t) e_1 + sin(t) e_2 makes cos(axis, n) = sin(beta) cos(t), so
//   A_long = (1/2pi) int_0^2pi pi r_e sqrt(r_p^2 + (r_e^2 - r_p^2) sin^2(beta) cos^2(t)) dt
//          = (r_e / 2) P(sqrt(r_p^2 cos^2 b + r_e^2 sin^2 b), r_p),
// P the ellipse perimeter: the integrand is the speed along that ellipse. Axis along the flow gives
// pi r_e r_p (every side view is the same); a sphere gives pi r^2.
KOKKOS_INLINE_FUNCTION double spheroid_mean_longitudinal_projected_area(double r_e, double r_p,
                                                                        double cos_beta) {
  const double c2 = kx::fmin(cos_beta * cos_beta, 1.0);
  const double a = kx::sqrt(r_e * r_e + (r_p * r_p - r_e * r_e) * c2);
  return 0.5 * r_e * ellipse_perimeter(a, r_p);
}

// Crosswise sphericity phi_perp = (pi d_p^2 / 4) / (projected area normal to the flow).
KOKKOS_INLINE_FUNCTION double crosswise_sphericity(double r_e, double r_p, double cos_beta) {
  const double alpha = r_p / r_e;
  const double c2 = kx::fmin(cos_beta * cos_beta, 1.0);
  return kx::cbrt(alpha * alpha) / kx::sqrt(alpha * alpha + (1 - alpha * alpha) * c2);
}

// Lengthwise sphericity phi_par = (pi d_p^2 / 4) / (S/2 - A_long) (Hoelzer & Sommerfeld 2008), with
// A_long the mean longitudinal projected area above. S/2 - A_long > 0 for every spheroid (a convex
// body's shadow is at most half its surface, equal only for a flat disc seen face-on).
KOKKOS_INLINE_FUNCTION double lengthwise_sphericity(double r_e, double r_p, double cos_beta) {
  const double alpha = r_p / r_e;
  const double equivalent_cross_section = pi * r_e * r_e * kx::cbrt(alpha * alpha);
  return equivalent_cross_section / (0.5 * spheroid_surface_area(r_e, r_p) -
                                     spheroid_mean_longitudinal_projected_area(r_e, r_p, cos_beta));
}

}  // namespace fluidize
