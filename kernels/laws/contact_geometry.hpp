#pragma once
// Narrow phase for an ellipsoid pair: the geometric-potential (GP) deepest points of Lin & Ng
// (1995) and Dziugys & Peters (2001), found as the two roots of F_i and F_j along the
// s-parametrised curve of docs/contact-algorithms.md section 2:
//   x(s) = argmin [s F_i + (1 - s) F_j] = (1 - s) M(s)^-1 A_j r,  M(s) = s A_i + (1 - s) A_j,
// in coordinates relative to c_i (so c_j = r). g_i(s) = F_i(x(s)) falls monotonically from
// F_i(c_j) > 0 to -1 and g_j(s) = F_j(x(s)) rises from -1 to F_j(c_i) > 0, so each root is unique
// and bracketed in (0, 1): P_i = x(s_i), P_j = x(s_j), and the pair overlaps iff s_i < s_j.
// The rational g's are solved directly; the sextic's coefficients span many decades at aspect
// ratio 3.5 and carry extraneous roots.
#include "kernels/laws/curvature.hpp"
#include "kernels/laws/ellipsoid.hpp"

namespace fluidize {

struct ContactGeometry {
  bool touching = false;     // overlap > 0
  double overlap = 0;        // delta_n > 0 when touching
  Vec3 normal;               // unit, pointing from i to j
  Vec3 point;                // contact point relative to c_i: midpoint of the two deepest points
  Vec3 deepest_i, deepest_j; // P_i (point of surface i deepest inside j), P_j; relative to c_i
  double s_i = 0, s_j = 0;   // GP roots on the s-parametrised curve; pass s_i back as warm_s
  double radius = 0;         // Hertz effective radius R* = 1/sqrt(det K) at the contact
  int iterations = 0;        // total Newton iterations used (curve evaluations)
  bool hit_iteration_cap = false;
  bool deep_overlap = false; // centre of one inside the other: GP has no root; clamp and flag
};

namespace contact_detail {

constexpr double root_tolerance = 1e-11;  // |ds|; gives the deepest points to ~1e-12 of the size
// A Newton step of at most this size is accepted (and applied by `advance`): convergence is
// quadratic, so the step's own error is O(ds^2), far below root_tolerance, and the solve saves
// the evaluation that would only confirm it.
constexpr double newton_accept = 1e-7;
constexpr int iteration_cap = 30;         // per root; the bracket makes hitting it a round-off event

// Cholesky factor of a 3x3 SPD matrix, kept so that two right-hand sides share one factorisation.
struct SpdFactor {
  double l00, l10, l20, l11, l21, l22;  // lower factor; diagonal entries stored inverted
  KOKKOS_INLINE_FUNCTION explicit SpdFactor(const Mat3& a) {
    l00 = 1.0 / kx::sqrt(a(0, 0));
    l10 = a(1, 0) * l00;
    l20 = a(2, 0) * l00;
    l11 = 1.0 / kx::sqrt(a(1, 1) - l10 * l10);
    l21 = (a(2, 1) - l20 * l10) * l11;
    l22 = 1.0 / kx::sqrt(a(2, 2) - l20 * l20 - l21 * l21);
  }
  KOKKOS_INLINE_FUNCTION Vec3 solve(Vec3 b) const {
    const double y0 = b.x * l00;
    const double y1 = (b.y - l10 * y0) * l11;
    const double y2 = (b.z - l20 * y0 - l21 * y1) * l22;
    const double x2 = y2 * l22;
    const double x1 = (y1 - l21 * x2) * l11;
    const double x0 = (y0 - l10 * x1 - l20 * x2) * l00;
    return {x0, x1, x2};
  }
};

// Inverse of a 3x3 SPD matrix through its adjugate, for the curve evaluation. The Cholesky
// factor chains three sqrt-and-divide steps (each waits for the last), so one curve point took
// ~150 cycles of latency; the cofactors are independent products and need one division.
// M = s A_i + (1 - s) A_j has the condition number of the shapes' axis ratios squared (< 15 for
// aspect ratio 3.5), far from where the adjugate loses accuracy against Cholesky.
struct SymmetricInverse {
  double xx, yy, zz, xy, xz, yz;
  KOKKOS_INLINE_FUNCTION explicit SymmetricInverse(const Mat3& a) {
    const double c00 = a(1, 1) * a(2, 2) - a(1, 2) * a(1, 2);
    const double c01 = a(0, 2) * a(1, 2) - a(0, 1) * a(2, 2);
    const double c02 = a(0, 1) * a(1, 2) - a(0, 2) * a(1, 1);
    const double inverse_det = 1.0 / (a(0, 0) * c00 + a(0, 1) * c01 + a(0, 2) * c02);
    xx = c00 * inverse_det;
    xy = c01 * inverse_det;
    xz = c02 * inverse_det;
    yy = (a(0, 0) * a(2, 2) - a(0, 2) * a(0, 2)) * inverse_det;
    yz = (a(0, 1) * a(0, 2) - a(0, 0) * a(1, 2)) * inverse_det;
    zz = (a(0, 0) * a(1, 1) - a(0, 1) * a(0, 1)) * inverse_det;
  }
  KOKKOS_INLINE_FUNCTION Vec3 solve(Vec3 b) const {
    return {xx * b.x + xy * b.y + xz * b.z, xy * b.x + yy * b.y + yz * b.z, xz * b.x + yz * b.y + zz * b.z};
  }
};

// One point of the curve with what both root solves need. With y = A_i x and z = M^-1 y:
// dx/ds = -z/(1-s), dg_i/ds = -2 y.z/(1-s), dg_j/ds = 2 s y.z/(1-s)^2 (one solve serves both).
struct CurvePoint {
  double s = 0;
  Vec3 x;
  double g_i = 0, g_j = 0;
  double dg_i = 0, dg_j = 0;
  Vec3 dx;
};

KOKKOS_INLINE_FUNCTION CurvePoint evaluate_curve(const Mat3& Ai, const Mat3& Aj, Vec3 r, Vec3 Aj_r, double s) {
  const double t = 1 - s;
  const SymmetricInverse M(s * Ai + t * Aj);
  CurvePoint p;
  p.s = s;
  p.x = M.solve(t * Aj_r);
  const Vec3 yi = Ai * p.x;
  const Vec3 yj = Aj * p.x - Aj_r;  // A_j (x - r) without forming x - r twice
  p.g_i = dot(p.x, yi) - 1;
  p.g_j = dot(p.x - r, yj) - 1;
  const Vec3 z = M.solve(yi);
  const double q = dot(yi, z);
  p.dx = (-1.0 / t) * z;
  p.dg_i = -2 * q / t;
  p.dg_j = 2 * s * q / (t * t);
  return p;
}

// PW's f(s) = s(1-s) r^T [(1-s)Q_i + s Q_j]^-1 r equals 1 + s g_i + (1-s) g_j, and
// max f > 1 means separated, so any evaluated point with f > 1 proves separation.
KOKKOS_INLINE_FUNCTION bool proves_separation(const CurvePoint& p) { return p.s * p.g_i + (1 - p.s) * p.g_j > 0; }

// Brackets of both roots, narrowed by every evaluation (g_i decreases, g_j increases).
struct RootBrackets {
  double lo_i = 0, hi_i = 1, lo_j = 0, hi_j = 1;
  KOKKOS_INLINE_FUNCTION void narrow(const CurvePoint& p) {
    if (p.g_i > 0) lo_i = max_with(lo_i, p.s); else hi_i = min_with(hi_i, p.s);
    if (p.g_j < 0) lo_j = max_with(lo_j, p.s); else hi_j = min_with(hi_j, p.s);
  }
};

struct SolveState {
  int iterations = 0;
  bool capped = false;
  bool separated = false;
};

// First-order move along the curve: after a converged step |ds| <= 1e-11 this leaves an O(ds^2)
// error instead of the O(ds) of stopping at the last evaluation, at no extra solve.
KOKKOS_INLINE_FUNCTION CurvePoint advance(CurvePoint p, double ds) {
  p.s += ds;
  p.x += ds * p.dx;
  p.g_i += ds * p.dg_i;
  p.g_j += ds * p.dg_j;
  return p;
}

enum class Root { i, j };

// Safeguarded Newton (rtsafe) from an already evaluated point p. Convergence is tested before
// the bracket: once converged, the next step may leave the bracket by round-off (its end is the
// current point), and treating that as a bad step sends the solve into a bisection tail.
KOKKOS_INLINE_FUNCTION CurvePoint solve_root(Root root, CurvePoint p, RootBrackets& b, const Mat3& Ai, const Mat3& Aj,
                                             Vec3 r, Vec3 Aj_r, SolveState& st) {
  const bool for_j = root == Root::j;
  for (int k = 0;; ++k) {
    const double g = for_j ? p.g_j : p.g_i;
    const double dg = for_j ? p.dg_j : p.dg_i;
    const double lo = for_j ? b.lo_j : b.lo_i;
    const double hi = for_j ? b.hi_j : b.hi_i;
    const bool has_newton_step = dg != 0;
    const double ds = has_newton_step ? -g / dg : 0;
    if (has_newton_step && kx::abs(ds) <= newton_accept) return advance(p, ds);
    if (hi - lo <= root_tolerance) return advance(p, 0.5 * (lo + hi) - p.s);
    if (k == iteration_cap) {
      st.capped = true;
      return p;
    }
    double s_next = p.s + ds;
    if (!(has_newton_step && s_next > lo && s_next < hi)) s_next = 0.5 * (lo + hi);
    p = evaluate_curve(Ai, Aj, r, Aj_r, s_next);
    ++st.iterations;
    b.narrow(p);
    if (proves_separation(p)) {
      st.separated = true;
      return p;
    }
  }
}

// Geometry of a pair from its two deepest points (relative to c_i), with the GP normal
// n = normalize(n_i(P_i) - n_j(P_j)) and delta_n = (P_i - P_j).n. The line P_i -> P_j and
// |P_i - P_j| are not used: at 1 % overlap they were up to 45 deg and 40 % off the true values.
KOKKOS_INLINE_FUNCTION void fill_from_deepest_points(ContactGeometry& c, Vec3 r, const EllipsoidFrame& ei,
                                                     const EllipsoidFrame& ej, Vec3 Pi, Vec3 Pj) {
  const Vec3 gradient_i = ei.A * Pi, gradient_j = ej.A * (Pj - r);
  const double inverse_gradient_i = 1.0 / norm(gradient_i), inverse_gradient_j = 1.0 / norm(gradient_j);
  const Vec3 difference = inverse_gradient_i * gradient_i - inverse_gradient_j * gradient_j;
  const bool has_direction = norm2(difference) > 0;
  c.normal = has_direction ? normalized(difference) : Vec3{0, 0, 1};
  c.deepest_i = Pi;
  c.deepest_j = Pj;
  c.point = 0.5 * (Pi + Pj);
  c.overlap = dot(Pi - Pj, c.normal);
  c.touching = c.overlap > 0;
  c.radius = effective_radius_along(ei.A, inverse_gradient_i, ej.A, inverse_gradient_j,
                                    has_direction ? difference : c.normal);
}

// A centre lies inside the other ellipsoid: g has no root in (0, 1). Clamp the roots to the ends
// of the curve and take the geometry from the PW normal at s = 1/2, n ~ (Q_i + Q_j)^-1 r, with
// the support points along it; then delta_n is the separating-axis depth along n, an upper
// bound of the true depth that stays finite and continuous.
KOKKOS_INLINE_FUNCTION ContactGeometry deep_overlap_geometry(Vec3 r, const EllipsoidFrame& ei,
                                                             const EllipsoidFrame& ej) {
  ContactGeometry c;
  const Vec3 m = solve_spd(ei.Q + ej.Q, r);
  const Vec3 n = norm2(m) > 0 ? normalized(m) : Vec3{0, 0, 1};
  // n is the outward normal of i at its support point and minus that of j at its own, so the
  // GP formulas below reproduce n itself and delta_n = h_i(n) + h_j(n) - n.r.
  fill_from_deepest_points(c, r, ei, ej, support_point(ei.Q, n), r - support_point(ej.Q, n));
  c.touching = true;
  c.deep_overlap = true;
  c.s_i = 0;
  c.s_j = 1;
  return c;
}

}  // namespace contact_detail

// r = c_j - c_i (minimum image already applied). warm_s in (0, 1) starts the s_i solve there
// (pass the previous step's s_i); anything else is a cold start from the sphere estimate
// s0 = rho_i/(rho_i + rho_j), rho_k = centre-to-surface distance of k along r, which is exact for
// touching spheres. Separated pairs leave as soon as one evaluation has f(s) > 1, and at the
// latest when s_i has converged (f(s_i) = 1 + (1 - s_i) F_j(P_i) > 1 iff separated).
KOKKOS_INLINE_FUNCTION ContactGeometry detect_contact(Vec3 r, const EllipsoidFrame& ei, const EllipsoidFrame& ej,
                                                      double warm_s, double warm_s_j = -1) {
  using namespace contact_detail;
  const Vec3 Aj_r = ej.A * r;
  const double ri_form = dot(r, ei.A * r);  // F_i(c_j) + 1
  const double rj_form = dot(r, Aj_r);      // F_j(c_i) + 1
  if (ri_form <= 1 || rj_form <= 1) return deep_overlap_geometry(r, ei, ej);

  const double s0 = (warm_s > 0 && warm_s < 1) ? warm_s : 1.0 / (1.0 + kx::sqrt(ri_form / rj_form));
  RootBrackets brackets;
  SolveState st;
  CurvePoint p = evaluate_curve(ei.A, ej.A, r, Aj_r, s0);
  st.iterations = 1;
  brackets.narrow(p);

  ContactGeometry c;
  if (!proves_separation(p)) p = solve_root(Root::i, p, brackets, ei.A, ej.A, r, Aj_r, st);
  c.s_i = p.s;
  c.iterations = st.iterations;
  c.hit_iteration_cap = st.capped;
  if (st.separated || proves_separation(p) || p.g_j >= 0) return c;  // F_j(P_i) >= 0: not touching

  const Vec3 Pi = p.x;
  brackets.lo_j = max_with(brackets.lo_j, p.s);  // g_j(s_i) < 0 was just established
  // The previous step's s_j is usually a Newton step or two from the new root, where s_i is
  // several away.
  if (warm_s_j > brackets.lo_j && warm_s_j < brackets.hi_j) {
    p = evaluate_curve(ei.A, ej.A, r, Aj_r, warm_s_j);
    ++st.iterations;
    brackets.narrow(p);
  }
  p = solve_root(Root::j, p, brackets, ei.A, ej.A, r, Aj_r, st);
  c.s_j = p.s;
  c.iterations = st.iterations;
  c.hit_iteration_cap = st.capped;
  if (st.separated) return c;  // only round-off at exact tangency gets here
  fill_from_deepest_points(c, r, ei, ej, Pi, p.x);
  return c;
}

// Two spheres, in closed form; the same definitions as the geometric-potential path reduces to
// (deepest points on the line of centres, their midpoint, R* = R_i R_j / (R_i + R_j)).
KOKKOS_INLINE_FUNCTION ContactGeometry detect_sphere_contact(Vec3 r, double radius_i, double radius_j) {
  ContactGeometry c;
  const double distance = norm(r);
  c.overlap = radius_i + radius_j - distance;
  c.touching = c.overlap > 0 && distance > 0;
  if (!c.touching) return c;
  c.normal = r / distance;
  c.deepest_i = radius_i * c.normal;
  c.deepest_j = r - radius_j * c.normal;
  c.point = 0.5 * (c.deepest_i + c.deepest_j);
  c.radius = radius_i * radius_j / (radius_i + radius_j);
  c.deep_overlap = distance < radius_i || distance < radius_j;
  return c;
}

}  // namespace fluidize
