#pragma once
// Optional correction of the geometric-potential (GP) contact normal and overlap towards the exact
// minimum translation (docs/contact-algorithms.md sections 3c and 3e).
//
// The GP normal normalize(n_i(P_i) - n_j(P_j)) and depth (P_i - P_j).n drift from the true
// penetration normal and depth as overlap and asphericity grow: 3 deg and 3 % at 1.5-2 % of d_p for
// aspect ratio 0.25 (tests/test_contact_geometry.cpp). The separating-axis depth along a unit n,
//   depth(n) = h_i(n) + h_j(n) - n.r,   h_k(n) = sqrt(n^T Q_k n),
// bounds the true depth from above for every n and equals it at its minimiser, the true normal.
// The GP normal is already within a few degrees of that minimiser, inside Newton's quadratic
// basin, so a few Newton steps on the sphere from it (the common-normal iteration of
// kernels/laws/surface_gap.hpp) reach the minimum translation; each step is kept only if it lowers the
// depth, so the result is never worse than the GP normal's own separating-axis depth.
#include "kernels/laws/surface_gap.hpp"

namespace fluidize {

// How the contact normal and overlap of an ellipsoid pair are defined.
enum class ContactNormal : int {
  geometric_potential = 0,  // the GP normal (docs/contact-algorithms.md) and depth from the two deepest points
  minimum_translation = 1,  // GP, then Newton on the separating-axis depth: the true penetration
};

namespace contact_normal_detail {
// Steps from the GP normal: the first takes a 3 deg error to ~0.01 deg, the second to round-off.
constexpr int newton_steps = 2;
}  // namespace contact_normal_detail

// Replaces c.normal and c.overlap of a touching GP contact by the minimum-translation ones.
// The contact point (midpoint of the deepest points) and R* stay the GP ones.
// Qi, Qj: the ellipsoids' Q = A^-1 (EllipsoidFrame::Q).
KOKKOS_INLINE_FUNCTION void refine_to_minimum_translation(ContactGeometry& c, Vec3 r, const Mat3& Qi, const Mat3& Qj) {
  using namespace gap_detail;
  if (!c.touching) return;
  Support s = evaluate_support(r, Qi, Qj, c.normal);
  for (int k = 0; k < contact_normal_detail::newton_steps; ++k) {
    Vec3 e1, e2;
    tangent_basis(s.n, e1, e2);
    Sym2 H = radius_tensor(Qi, s.Qn_i, s.h_i, e1, e2) + radius_tensor(Qj, s.Qn_j, s.h_j, e1, e2);
    // phi = -depth is small against the radii of curvature, but bound it as the gap solve does so
    // that the step stays an ascent direction of phi for any overlap the guard lets through.
    const double shift = kx::fmax(s.phi, -0.5 * H.min_eigenvalue());
    H.xx += shift;
    H.yy += shift;
    const double g1 = dot(e1, s.d), g2 = dot(e2, s.d);
    const double det = H.det();
    const double t1 = (H.yy * g1 - H.xy * g2) / det, t2 = (H.xx * g2 - H.xy * g1) / det;
    const Support next = evaluate_support(r, Qi, Qj, normalized(s.n + t1 * e1 + t2 * e2));
    if (!(next.phi > s.phi)) break;  // converged to round-off, or a step that would not help
    s = next;
  }
  c.normal = s.n;
  c.overlap = -s.phi;
  c.touching = c.overlap > 0;
}

}  // namespace fluidize
