#pragma once
// Narrow phase for an ellipsoid pair: the geometric-potential (GP) deepest points of Lin & Ng
// (1995) and Dziugys & Peters (2001), found as the two roots of F_i and F_j along the
// s-parametrised curve of docs/contact-algorithms.md section 2:
//   x(s) = argmin [s F_i + (1 - s) F_j] = (1 - s) M(s)^-1 A_j r,  M(s) = s A_i + (1 - s) A_j,
// in coordinates relative to c_i (so c_j = r). g_i(s) = F_i(x(s)) falls monotonically from
// F_i(c_j) > 0 to -1 and g_j(s) = F_j(x(s)) rises from -1 to F_j(c_i) > 0, so each root is unique
// and bracketed in (0, 1): P_i = x(s_i), P_j = x(s_j), and the pair overlaps iff s_i < s_j.
// The rational g's are solved directly; the sextic's coefficients span many decades at aspect
// ratio 3.5 and carry extraneous roots. The solve is written once (solve_gp) for one pair and for
// a lane of pairs in lock-step (core/simd.hpp; kernels/laws/contact_geometry_lanes.hpp packs the
// lanes): a lane whose root has converged, or whose pair is proven apart, is masked out and keeps
// its values, so each lane computes the one-pair bits.
#include <type_traits>

#include "core/simd.hpp"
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
// aspect ratio 3.5), far from where the adjugate loses accuracy against Cholesky. From the six
// entries (xx, yy, zz, xy, xz, yz) of one matrix or of a lane of matrices.
template <class R>
struct SymmetricInverseOf {
  R xx, yy, zz, xy, xz, yz;
  KOKKOS_INLINE_FUNCTION SymmetricInverseOf(R a00, R a11, R a22, R a01, R a02, R a12) {
    const R c00 = a11 * a22 - a12 * a12;
    const R c01 = a02 * a12 - a01 * a22;
    const R c02 = a01 * a12 - a02 * a11;
    const R inverse_det = 1.0 / (a00 * c00 + a01 * c01 + a02 * c02);
    xx = c00 * inverse_det;
    xy = c01 * inverse_det;
    xz = c02 * inverse_det;
    yy = (a00 * a22 - a02 * a02) * inverse_det;
    yz = (a01 * a02 - a00 * a12) * inverse_det;
    zz = (a00 * a11 - a01 * a01) * inverse_det;
  }
  template <class V>
  KOKKOS_INLINE_FUNCTION V solve(const V& b) const {
    return {xx * b.x + xy * b.y + xz * b.z, xy * b.x + yy * b.y + yz * b.z, xz * b.x + yz * b.y + zz * b.z};
  }
};

// (s A_i + t A_j)^-1, entry by entry.
KOKKOS_INLINE_FUNCTION SymmetricInverseOf<double> inverse_of_blend(double s, const Mat3& Ai, double t, const Mat3& Aj) {
  return {s * Ai(0, 0) + t * Aj(0, 0), s * Ai(1, 1) + t * Aj(1, 1), s * Ai(2, 2) + t * Aj(2, 2),
          s * Ai(0, 1) + t * Aj(0, 1), s * Ai(0, 2) + t * Aj(0, 2), s * Ai(1, 2) + t * Aj(1, 2)};
}
#if FLUIDIZE_HOST_LANES
inline SymmetricInverseOf<lanes::Real> inverse_of_blend(lanes::Real s, const lanes::Symmetric& Ai, lanes::Real t,
                                                        const lanes::Symmetric& Aj) {
  return {s * Ai.xx + t * Aj.xx, s * Ai.yy + t * Aj.yy, s * Ai.zz + t * Aj.zz,
          s * Ai.xy + t * Aj.xy, s * Ai.xz + t * Aj.xz, s * Ai.yz + t * Aj.yz};
}
#endif

// One point of the curve with what both root solves need. With y = A_i x and z = M^-1 y:
// dx/ds = -z/(1-s), dg_i/ds = -2 y.z/(1-s), dg_j/ds = 2 s y.z/(1-s)^2 (one solve serves both).
template <class V>
struct CurvePointOf {
  using R = simd::real_of<V>;
  R s;
  V x;
  R g_i, g_j;
  R dg_i, dg_j;
  V dx;
};
using CurvePoint = CurvePointOf<Vec3>;

template <class M, class V>
KOKKOS_INLINE_FUNCTION CurvePointOf<V> select(M m, const CurvePointOf<V>& a, const CurvePointOf<V>& b) {
  return {simd::select(m, a.s, b.s),       simd::select(m, a.x, b.x),       simd::select(m, a.g_i, b.g_i),
          simd::select(m, a.g_j, b.g_j),   simd::select(m, a.dg_i, b.dg_i), simd::select(m, a.dg_j, b.dg_j),
          simd::select(m, a.dx, b.dx)};
}

template <class S, class V, class R>
KOKKOS_INLINE_FUNCTION CurvePointOf<V> evaluate_curve(const S& Ai, const S& Aj, const V& r, const V& Aj_r, R s) {
  const R t = 1 - s;
  const auto M = inverse_of_blend(s, Ai, t, Aj);
  CurvePointOf<V> p;
  p.s = s;
  p.x = M.solve(t * Aj_r);
  const V yi = Ai * p.x;
  const V yj = Aj * p.x - Aj_r;  // A_j (x - r) without forming x - r twice
  p.g_i = dot(p.x, yi) - 1;
  p.g_j = dot(p.x - r, yj) - 1;
  const V z = M.solve(yi);
  const R q = dot(yi, z);
  p.dx = (-1.0 / t) * z;
  p.dg_i = -2 * q / t;
  p.dg_j = 2 * s * q / (t * t);
  return p;
}

// PW's f(s) = s(1-s) r^T [(1-s)Q_i + s Q_j]^-1 r equals 1 + s g_i + (1-s) g_j, and
// max f > 1 means separated, so any evaluated point with f > 1 proves separation.
template <class V>
KOKKOS_INLINE_FUNCTION auto proves_separation(const CurvePointOf<V>& p) {
  return p.s * p.g_i + (1 - p.s) * p.g_j > 0;
}

// Brackets of both roots, narrowed by every evaluation (g_i decreases, g_j increases) of the
// lanes in m.
template <class R>
struct RootBracketsOf {
  R lo_i, hi_i, lo_j, hi_j;
  KOKKOS_INLINE_FUNCTION RootBracketsOf()
      : lo_i(simd::broadcast<R>(0.0)), hi_i(simd::broadcast<R>(1.0)), lo_j(simd::broadcast<R>(0.0)),
        hi_j(simd::broadcast<R>(1.0)) {}
  template <class V, class M>
  KOKKOS_INLINE_FUNCTION void narrow(const CurvePointOf<V>& p, M m) {
    const M above_i = p.g_i > 0, below_j = p.g_j < 0;
    lo_i = simd::select(m & above_i, simd::max_with(lo_i, p.s), lo_i);
    hi_i = simd::select(m & simd::mask_not(above_i), simd::min_with(hi_i, p.s), hi_i);
    lo_j = simd::select(m & below_j, simd::max_with(lo_j, p.s), lo_j);
    hi_j = simd::select(m & simd::mask_not(below_j), simd::min_with(hi_j, p.s), hi_j);
  }
};

// Curve evaluations so far, and the lanes that hit the cap or were proven apart.
template <class V>
struct SolveStateOf {
  simd::count_of<V> iterations{};
  simd::mask_of<V> capped{}, separated{};
};

// First-order move along the curve: after a converged step |ds| <= 1e-11 this leaves an O(ds^2)
// error instead of the O(ds) of stopping at the last evaluation, at no extra solve.
template <class V, class R>
KOKKOS_INLINE_FUNCTION CurvePointOf<V> advance(CurvePointOf<V> p, R ds) {
  p.s += ds;
  p.x = p.x + ds * p.dx;
  p.g_i += ds * p.dg_i;
  p.g_j += ds * p.dg_j;
  return p;
}

enum class Root { i, j };

// Safeguarded Newton (rtsafe) from an already evaluated point p, for the lanes in `active` (the
// others keep p as it is). Convergence is tested before the bracket: once converged, the next
// step may leave the bracket by round-off (its end is the current point), and treating that as a
// bad step sends the solve into a bisection tail.
template <Root root, class S, class V, class M>
FLUIDIZE_LOOP_FUNCTION void solve_root(CurvePointOf<V>& p, RootBracketsOf<simd::real_of<V>>& b, const S& Ai,
                                       const S& Aj, const V& r, const V& Aj_r, M active, SolveStateOf<V>& st) {
  using R = simd::real_of<V>;
  constexpr bool for_j = root == Root::j;
  for (int k = 0;; ++k) {
    const R g = for_j ? p.g_j : p.g_i;
    const R dg = for_j ? p.dg_j : p.dg_i;
    const R lo = for_j ? b.lo_j : b.lo_i;
    const R hi = for_j ? b.hi_j : b.hi_i;
    const M has_newton_step = dg != 0;
    const R ds = simd::select(has_newton_step, -g / dg, simd::broadcast<R>(0.0));
    const M accepted = active & has_newton_step & (simd::abs(ds) <= newton_accept);
    p = select(accepted, advance(p, ds), p);
    active = active & simd::mask_not(accepted);
    const M bracketed = active & (hi - lo <= root_tolerance);
    p = select(bracketed, advance(p, 0.5 * (lo + hi) - p.s), p);
    active = active & simd::mask_not(bracketed);
    if (!simd::any(active)) return;
    if (k == iteration_cap) {
      st.capped = st.capped | active;
      return;
    }
    R s_next = p.s + ds;
    s_next = simd::select(has_newton_step & (s_next > lo) & (s_next < hi), s_next, 0.5 * (lo + hi));
    const CurvePointOf<V> next = evaluate_curve(Ai, Aj, r, Aj_r, s_next);
    p = select(active, next, p);
    simd::count_where(st.iterations, active);
    b.narrow(next, active);
    const M apart = active & proves_separation(next);
    st.separated = st.separated | apart;
    active = active & simd::mask_not(apart);
  }
}

// R* = 1/sqrt(det K) for the plane normal to d, any non-zero vector along the normal, with the
// tangent basis left unnormalised: e1 = d x a, e2 = d x e1 make every entry of K scale so that
// its determinant grows by |d|^2 |e1|^4, which is divided out at the end. Normalising d and e1
// were two sqrt-and-divide steps on the pair's dependency chain.
template <class S, class V, class R>
KOKKOS_INLINE_FUNCTION R effective_radius_along(const S& Ai, R inverse_gradient_i, const S& Aj, R inverse_gradient_j,
                                                const V& d) {
  using M = simd::mask_of<V>;
  const R ax = simd::abs(d.x), ay = simd::abs(d.y), az = simd::abs(d.z);
  const M least_x = (ax <= ay) & (ax <= az);
  const M least_y = simd::mask_not(least_x) & (ay <= az);
  const M least_z = simd::mask_not(least_x) & simd::mask_not(least_y);
  const R one = simd::broadcast<R>(1.0), zero = simd::broadcast<R>(0.0);
  const V least{simd::select(least_x, one, zero), simd::select(least_y, one, zero), simd::select(least_z, one, zero)};
  const V e1 = cross(d, least);
  const V e2 = cross(d, e1);
  const V Ai_e1 = Ai * e1, Ai_e2 = Ai * e2, Aj_e1 = Aj * e1, Aj_e2 = Aj * e2;
  const R k11 = inverse_gradient_i * dot(e1, Ai_e1) + inverse_gradient_j * dot(e1, Aj_e1);
  const R k12 = inverse_gradient_i * dot(e2, Ai_e1) + inverse_gradient_j * dot(e2, Aj_e1);
  const R k22 = inverse_gradient_i * dot(e2, Ai_e2) + inverse_gradient_j * dot(e2, Aj_e2);
  const R det = k11 * k22 - k12 * k12;
  return simd::select(det > 0, dot(e1, e1) * simd::sqrt(dot(d, d) / det), zero);
}

// Geometry of a pair from its two deepest points (relative to c_i), with the GP normal
// n = normalize(n_i(P_i) - n_j(P_j)) and delta_n = (P_i - P_j).n. The line P_i -> P_j and
// |P_i - P_j| are not used: at 1 % overlap they were up to 45 deg and 40 % off the true values.
template <class V>
struct DeepestPointGeometryOf {
  V normal, point;
  simd::real_of<V> overlap, radius;
};

template <class S, class V>
KOKKOS_INLINE_FUNCTION DeepestPointGeometryOf<V> geometry_from_deepest_points(const V& r, const S& Ai, const S& Aj,
                                                                             const V& Pi, const V& Pj) {
  using R = simd::real_of<V>;
  const V gradient_i = Ai * Pi, gradient_j = Aj * (Pj - r);
  const R inverse_gradient_i = 1.0 / simd::sqrt(dot(gradient_i, gradient_i));
  const R inverse_gradient_j = 1.0 / simd::sqrt(dot(gradient_j, gradient_j));
  const V difference = inverse_gradient_i * gradient_i - inverse_gradient_j * gradient_j;
  const auto has_direction = dot(difference, difference) > 0;
  const R zero = simd::broadcast<R>(0.0);
  const V up{zero, zero, simd::broadcast<R>(1.0)};
  DeepestPointGeometryOf<V> f;
  f.normal = simd::select(has_direction, (1.0 / simd::sqrt(dot(difference, difference))) * difference, up);
  f.point = 0.5 * (Pi + Pj);
  f.overlap = dot(Pi - Pj, f.normal);
  f.radius = effective_radius_along(Ai, inverse_gradient_i, Aj, inverse_gradient_j,
                                    simd::select(has_direction, difference, f.normal));
  return f;
}

// The two GP roots and what follows from them, for one pair or a lane of pairs. `deep`: a
// centre inside the other ellipsoid (no root; the caller takes the deep-overlap path);
// `solved_j`: s_i converged with F_j(P_i) < 0, so s_j was solved; `touching_roots`: both roots
// found and not proven apart, so `geometry` holds (its overlap may still be <= 0 at tangency).
template <class V>
struct GpSolveOf {
  using R = simd::real_of<V>;
  using M = simd::mask_of<V>;
  M deep, solved_j, touching_roots;
  R s_i, s_j;
  V deepest_i, deepest_j;
  DeepestPointGeometryOf<V> geometry;
  SolveStateOf<V> state;
};

// r = c_j - c_i (minimum image already applied). warm_i in (0, 1) starts the s_i solve there
// (the previous step's s_i); anything else is a cold start from the sphere estimate
// s0 = rho_i/(rho_i + rho_j), rho_k = centre-to-surface distance of k along r, which is exact for
// touching spheres. Separated pairs leave as soon as one evaluation has f(s) > 1, and at the
// latest when s_i has converged (f(s_i) = 1 + (1 - s_i) F_j(P_i) > 1 iff separated). warm_j,
// inside the bracket, starts the s_j solve (usually a Newton step or two from the new root,
// where s_i is several away).
template <class S, class V, class R>
KOKKOS_FORCEINLINE_FUNCTION GpSolveOf<V> solve_gp(const V& r, const S& Ai, const S& Aj, R warm_i, R warm_j) {
  using M = simd::mask_of<V>;
  // Not zero-filled (a kilobyte of lanes per group): each field is written before it is read,
  // and the callers read a field only where the masks say it was solved.
  GpSolveOf<V> out;
  const V Aj_r = Aj * r;
  const R ri_form = dot(r, Ai * r);  // F_i(c_j) + 1
  const R rj_form = dot(r, Aj_r);    // F_j(c_i) + 1
  out.deep = (ri_form <= 1) | (rj_form <= 1);
  out.solved_j = out.touching_roots = M{};
  out.state = SolveStateOf<V>{};
  if (!simd::any(simd::mask_not(out.deep))) return out;

  const R s0 = simd::select((warm_i > 0) & (warm_i < 1), warm_i, 1.0 / (1.0 + simd::sqrt(ri_form / rj_form)));
  RootBracketsOf<R> brackets;
  SolveStateOf<V> st;
  const M all = simd::mask_not(M{});
  CurvePointOf<V> p = evaluate_curve(Ai, Aj, r, Aj_r, s0);
  // In lanes the point at warm_j, which does not depend on the s_i solve, is evaluated next to
  // s0's, so that the two chains of divisions overlap (+2 % on a settled bed); it is used below
  // only where the s_j solve starts there. One pair (a GPU thread) evaluates it there, where it
  // is needed: kept live across the s_i solve it would cost registers.
  constexpr bool in_lanes = !std::is_same_v<V, Vec3>;
  CurvePointOf<V> q;
  if (in_lanes && simd::any((warm_j > 0) & (warm_j < 1))) q = evaluate_curve(Ai, Aj, r, Aj_r, warm_j);
  simd::count_where(st.iterations, all);
  brackets.narrow(p, all);
  solve_root<Root::i>(p, brackets, Ai, Aj, r, Aj_r, simd::mask_not(out.deep) & simd::mask_not(proves_separation(p)),
                      st);
  out.s_i = p.s;
  out.solved_j = simd::mask_not(out.deep) & simd::mask_not(st.separated) & simd::mask_not(proves_separation(p)) &
                 simd::mask_not(p.g_j >= 0);  // F_j(P_i) >= 0: not touching
  out.deepest_i = p.x;
  out.touching_roots = out.solved_j;
  if (simd::any(out.solved_j)) {
    // g_j(s_i) < 0 was just established
    brackets.lo_j = simd::select(out.solved_j, simd::max_with(brackets.lo_j, p.s), brackets.lo_j);
    const M warm_start_j = out.solved_j & (warm_j > brackets.lo_j) & (warm_j < brackets.hi_j);
    if (simd::any(warm_start_j)) {
      if (!in_lanes) q = evaluate_curve(Ai, Aj, r, Aj_r, warm_j);
      p = select(warm_start_j, q, p);
      simd::count_where(st.iterations, warm_start_j);
      brackets.narrow(q, warm_start_j);
    }
    solve_root<Root::j>(p, brackets, Ai, Aj, r, Aj_r, out.solved_j, st);
    out.s_j = p.s;
    out.deepest_j = p.x;
    out.touching_roots = out.solved_j & simd::mask_not(st.separated);  // only round-off at tangency separates here
    if (simd::any(out.touching_roots))
      out.geometry = geometry_from_deepest_points(r, Ai, Aj, out.deepest_i, out.deepest_j);
  }
  out.state = st;
  return out;
}

// The GP geometry written into a ContactGeometry.
KOKKOS_INLINE_FUNCTION void fill_from_deepest_points(ContactGeometry& c, Vec3 r, const EllipsoidFrame& ei,
                                                     const EllipsoidFrame& ej, Vec3 Pi, Vec3 Pj) {
  const DeepestPointGeometryOf<Vec3> f = geometry_from_deepest_points(r, ei.A, ej.A, Pi, Pj);
  c.normal = f.normal;
  c.deepest_i = Pi;
  c.deepest_j = Pj;
  c.point = f.point;
  c.overlap = f.overlap;
  c.touching = c.overlap > 0;
  c.radius = f.radius;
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

// One pair: solve_gp, then the deep-overlap path where a centre lies inside the other. warm_s,
// warm_s_j: the previous step's roots (anything outside (0, 1) is a cold start).
KOKKOS_INLINE_FUNCTION ContactGeometry detect_contact(Vec3 r, const EllipsoidFrame& ei, const EllipsoidFrame& ej,
                                                      double warm_s, double warm_s_j = -1) {
  using namespace contact_detail;
  const GpSolveOf<Vec3> gp = solve_gp(r, ei.A, ej.A, warm_s, warm_s_j);
  if (gp.deep) return deep_overlap_geometry(r, ei, ej);
  ContactGeometry c;
  c.s_i = gp.s_i;
  c.iterations = gp.state.iterations;
  c.hit_iteration_cap = gp.state.capped;
  if (!gp.solved_j) return c;  // apart
  c.s_j = gp.s_j;
  if (!gp.touching_roots) return c;  // only round-off at exact tangency gets here
  c.normal = gp.geometry.normal;
  c.deepest_i = gp.deepest_i;
  c.deepest_j = gp.deepest_j;
  c.point = gp.geometry.point;
  c.overlap = gp.geometry.overlap;
  c.touching = c.overlap > 0;
  c.radius = gp.geometry.radius;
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
