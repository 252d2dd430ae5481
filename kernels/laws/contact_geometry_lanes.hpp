#pragma once
// detect_contact (kernels/laws/contact_geometry.hpp) for lanes::width pairs at once, in lock-step:
// every curve evaluation runs for all lanes in SIMD registers, and a lane whose root has
// converged, or whose pair is proven apart, is masked out and keeps its values. A warm-started
// pair of a dense bed takes the same path as its neighbours (one or two evaluations per root),
// so the lanes rarely idle. Each lane performs the scalar solve's operations in the scalar
// solve's order: the result is bitwise the scalar one (tested), and a run does not depend on
// which pairs share a register. Host only (core/lanes.hpp).
#include "core/lanes.hpp"
#include "kernels/laws/contact_geometry.hpp"

#if FLUIDIZE_HOST_LANES
namespace fluidize {

namespace contact_lanes {

using contact_detail::Root;
using lanes::Mask;
using lanes::Real;
using lanes::select;

struct CurvePoint {
  Real s{};
  lanes::Vec3 x;
  Real g_i{}, g_j{};
  Real dg_i{}, dg_j{};
  lanes::Vec3 dx;
};

inline CurvePoint select(Mask m, const CurvePoint& a, const CurvePoint& b) {
  return {select(m, a.s, b.s),         lanes::select(m, a.x, b.x), select(m, a.g_i, b.g_i),
          select(m, a.g_j, b.g_j),     select(m, a.dg_i, b.dg_i),  select(m, a.dg_j, b.dg_j),
          lanes::select(m, a.dx, b.dx)};
}

// contact_detail::SymmetricInverse and evaluate_curve, operation for operation.
inline CurvePoint evaluate_curve(const lanes::Symmetric& Ai, const lanes::Symmetric& Aj, const lanes::Vec3& r,
                                 const lanes::Vec3& Aj_r, Real s) {
  const Real t = 1 - s;
  const lanes::Symmetric a{s * Ai.xx + t * Aj.xx, s * Ai.yy + t * Aj.yy, s * Ai.zz + t * Aj.zz,
                           s * Ai.xy + t * Aj.xy, s * Ai.xz + t * Aj.xz, s * Ai.yz + t * Aj.yz};
  const Real c00 = a.yy * a.zz - a.yz * a.yz;
  const Real c01 = a.xz * a.yz - a.xy * a.zz;
  const Real c02 = a.xy * a.yz - a.xz * a.yy;
  const Real inverse_det = 1.0 / (a.xx * c00 + a.xy * c01 + a.xz * c02);
  const lanes::Symmetric M{c00 * inverse_det,
                           (a.xx * a.zz - a.xz * a.xz) * inverse_det,
                           (a.xx * a.yy - a.xy * a.xy) * inverse_det,
                           c01 * inverse_det,
                           c02 * inverse_det,
                           (a.xy * a.xz - a.xx * a.yz) * inverse_det};
  CurvePoint p;
  p.s = s;
  p.x = M * (t * Aj_r);
  const lanes::Vec3 yi = Ai * p.x;
  const lanes::Vec3 yj = Aj * p.x - Aj_r;
  p.g_i = dot(p.x, yi) - 1;
  p.g_j = dot(p.x - r, yj) - 1;
  const lanes::Vec3 z = M * yi;
  const Real q = dot(yi, z);
  p.dx = (-1.0 / t) * z;
  p.dg_i = -2 * q / t;
  p.dg_j = 2 * s * q / (t * t);
  return p;
}

inline Mask proves_separation(const CurvePoint& p) { return p.s * p.g_i + (1 - p.s) * p.g_j > 0; }

struct RootBrackets {
  Real lo_i = lanes::broadcast(0), hi_i = lanes::broadcast(1), lo_j = lanes::broadcast(0),
       hi_j = lanes::broadcast(1);
  // contact_detail::RootBrackets::narrow for the lanes in m.
  void narrow(const CurvePoint& p, Mask m) {
    const Mask above_i = p.g_i > 0, below_j = p.g_j < 0;
    lo_i = select(m & above_i, lanes::max_with(lo_i, p.s), lo_i);
    hi_i = select(m & ~above_i, lanes::min_with(hi_i, p.s), hi_i);
    lo_j = select(m & below_j, lanes::max_with(lo_j, p.s), lo_j);
    hi_j = select(m & ~below_j, lanes::min_with(hi_j, p.s), hi_j);
  }
};

struct SolveState {
  Mask iterations{};  // counts down: a true lane is -1
  Mask capped{}, separated{};
  int iteration_count(int k) const { return static_cast<int>(-iterations[k]); }
};

inline CurvePoint advance(CurvePoint p, Real ds) {
  p.s += ds;
  p.x = p.x + ds * p.dx;
  p.g_i += ds * p.dg_i;
  p.g_j += ds * p.dg_j;
  return p;
}

// contact_detail::solve_root for the lanes in `active`; the others keep p as it is.
template <Root root>
void solve_root(CurvePoint& p, RootBrackets& b, const lanes::Symmetric& Ai, const lanes::Symmetric& Aj,
                const lanes::Vec3& r, const lanes::Vec3& Aj_r, Mask active, SolveState& st) {
  constexpr bool for_j = root == Root::j;
  const Real zero = lanes::broadcast(0);
  for (int k = 0;; ++k) {
    const Real g = for_j ? p.g_j : p.g_i;
    const Real dg = for_j ? p.dg_j : p.dg_i;
    const Real lo = for_j ? b.lo_j : b.lo_i;
    const Real hi = for_j ? b.hi_j : b.hi_i;
    const Mask has_newton_step = dg != 0;
    const Real ds = select(has_newton_step, -g / dg, zero);
    const Mask accepted = active & has_newton_step & (lanes::abs(ds) <= contact_detail::newton_accept);
    p = select(accepted, advance(p, ds), p);
    active &= ~accepted;
    const Mask bracketed = active & (hi - lo <= contact_detail::root_tolerance);
    p = select(bracketed, advance(p, 0.5 * (lo + hi) - p.s), p);
    active &= ~bracketed;
    if (!lanes::any(active)) return;
    if (k == contact_detail::iteration_cap) {
      st.capped |= active;
      return;
    }
    Real s_next = p.s + ds;
    s_next = select(has_newton_step & (s_next > lo) & (s_next < hi), s_next, 0.5 * (lo + hi));
    const CurvePoint next = evaluate_curve(Ai, Aj, r, Aj_r, s_next);
    p = select(active, next, p);
    st.iterations += active;
    b.narrow(next, active);
    const Mask apart = active & proves_separation(next);
    st.separated |= apart;
    active &= ~apart;
  }
}

// contact_detail::fill_from_deepest_points and effective_radius_along, for all lanes (the
// caller keeps the touching ones).
struct FilledGeometry {
  lanes::Vec3 normal, point;
  Real overlap{}, radius{};
};

inline Real effective_radius_along(const lanes::Symmetric& Ai, Real inverse_gradient_i,
                                   const lanes::Symmetric& Aj, Real inverse_gradient_j,
                                   const lanes::Vec3& d) {
  const Real ax = lanes::abs(d.x), ay = lanes::abs(d.y), az = lanes::abs(d.z);
  const Mask least_x = (ax <= ay) & (ax <= az), least_y = ~least_x & (ay <= az),
             least_z = ~least_x & ~least_y;
  const Real one = lanes::broadcast(1), zero = lanes::broadcast(0);
  const lanes::Vec3 least{select(least_x, one, zero), select(least_y, one, zero), select(least_z, one, zero)};
  const lanes::Vec3 e1 = cross(d, least);
  const lanes::Vec3 e2 = cross(d, e1);
  const lanes::Vec3 Ai_e1 = Ai * e1, Ai_e2 = Ai * e2, Aj_e1 = Aj * e1, Aj_e2 = Aj * e2;
  const Real k11 = inverse_gradient_i * dot(e1, Ai_e1) + inverse_gradient_j * dot(e1, Aj_e1);
  const Real k12 = inverse_gradient_i * dot(e2, Ai_e1) + inverse_gradient_j * dot(e2, Aj_e1);
  const Real k22 = inverse_gradient_i * dot(e2, Ai_e2) + inverse_gradient_j * dot(e2, Aj_e2);
  const Real det = k11 * k22 - k12 * k12;
  return select(det > 0, dot(e1, e1) * lanes::sqrt(dot(d, d) / det), zero);
}

inline FilledGeometry fill_from_deepest_points(const lanes::Vec3& r, const lanes::Symmetric& Ai,
                                               const lanes::Symmetric& Aj, const lanes::Vec3& Pi,
                                               const lanes::Vec3& Pj) {
  const lanes::Vec3 gradient_i = Ai * Pi, gradient_j = Aj * (Pj - r);
  const Real inverse_gradient_i = 1.0 / lanes::sqrt(dot(gradient_i, gradient_i));
  const Real inverse_gradient_j = 1.0 / lanes::sqrt(dot(gradient_j, gradient_j));
  const lanes::Vec3 difference = inverse_gradient_i * gradient_i - inverse_gradient_j * gradient_j;
  const Mask has_direction = dot(difference, difference) > 0;
  const Real zero = lanes::broadcast(0);
  const lanes::Vec3 up{zero, zero, lanes::broadcast(1)};
  FilledGeometry f;
  f.normal = lanes::select(has_direction, (1.0 / lanes::sqrt(dot(difference, difference))) * difference, up);
  f.point = 0.5 * (Pi + Pj);
  f.overlap = dot(Pi - Pj, f.normal);
  f.radius = effective_radius_along(Ai, inverse_gradient_i, Aj, inverse_gradient_j,
                                    lanes::select(has_direction, difference, f.normal));
  return f;
}

}  // namespace contact_lanes

// out[k] = detect_contact(r[k], A_i[k], A_j[k], warm_s[k], warm_s_j[k]) for the lanes k < count,
// bitwise, given the shape matrices A of both ellipsoids in lanes (lanes from count on repeat
// lane 0). Returns a bit per lane whose pair has a centre inside the other ellipsoid: GP has no
// root there, and those (rare) outputs are left to the scalar deep-overlap path of the caller.
inline int detect_contacts(int count, const lanes::Vec3& r, const lanes::Symmetric& Ai,
                           const lanes::Symmetric& Aj, lanes::Real warm_i, lanes::Real warm_j,
                           ContactGeometry* out) {
  using namespace contact_lanes;
  const lanes::Vec3 Aj_r = Aj * r;
  const Real ri_form = dot(r, Ai * r);
  const Real rj_form = dot(r, Aj_r);
  const Mask deep = (ri_form <= 1) | (rj_form <= 1);

  const Real s0 = select((warm_i > 0) & (warm_i < 1), warm_i, 1.0 / (1.0 + lanes::sqrt(ri_form / rj_form)));
  RootBrackets brackets;
  SolveState st;
  const Mask all = Mask{} - 1;
  CurvePoint p = evaluate_curve(Ai, Aj, r, Aj_r, s0);
  st.iterations = all;
  brackets.narrow(p, all);
  solve_root<Root::i>(p, brackets, Ai, Aj, r, Aj_r, ~deep & ~proves_separation(p), st);
  const Real s_i = p.s;
  const Mask touching_i = ~deep & ~st.separated & ~proves_separation(p) & ~(p.g_j >= 0);

  const lanes::Vec3 Pi = p.x;
  Mask touching = touching_i;
  FilledGeometry f;
  if (lanes::any(touching_i)) {
    brackets.lo_j = select(touching_i, lanes::max_with(brackets.lo_j, p.s), brackets.lo_j);
    const Mask warm_start_j = touching_i & (warm_j > brackets.lo_j) & (warm_j < brackets.hi_j);
    if (lanes::any(warm_start_j)) {
      const CurvePoint q = evaluate_curve(Ai, Aj, r, Aj_r, warm_j);
      p = select(warm_start_j, q, p);
      st.iterations += warm_start_j;
      brackets.narrow(q, warm_start_j);
    }
    solve_root<Root::j>(p, brackets, Ai, Aj, r, Aj_r, touching_i, st);
    touching &= ~st.separated;
    if (lanes::any(touching)) f = fill_from_deepest_points(r, Ai, Aj, Pi, p.x);
  }

  int deep_lanes = 0;
  for (int k = 0; k < count; ++k) {
    if (deep[k]) {
      deep_lanes |= 1 << k;
      continue;
    }
    // Field by field: building a ContactGeometry and copying it was a tenth of a spheroid step.
    ContactGeometry& c = out[k];
    const bool solved_j = touching_i[k] != 0, touched = touching[k] != 0;
    c.s_i = s_i[k];
    c.s_j = solved_j ? p.s[k] : 0.0;
    c.iterations = st.iteration_count(k);  // lanes that stopped at s_i counted no further
    c.hit_iteration_cap = st.capped[k] != 0;
    c.deep_overlap = false;
    c.overlap = touched ? f.overlap[k] : 0.0;
    c.touching = touched && c.overlap > 0;
    c.normal = touched ? lanes::lane(f.normal, k) : Vec3{};
    c.point = touched ? lanes::lane(f.point, k) : Vec3{};
    c.deepest_i = touched ? lanes::lane(Pi, k) : Vec3{};
    c.deepest_j = touched ? lanes::lane(p.x, k) : Vec3{};
    c.radius = touched ? f.radius[k] : 0.0;
  }
  return deep_lanes;
}

// The lanes of a Symmetric from rows idx[0..count) of a view of (n, 6) symmetric matrices, and
// of a Vec3 from host values; lanes from count on repeat lane 0.
template <class View>
inline lanes::Symmetric load_symmetric_lanes(const View& a, const int* idx, int count) {
  lanes::Symmetric m;
  for (int k = 0; k < lanes::width; ++k) {
    const int i = idx[k < count ? k : 0];
    m.xx[k] = a(i, 0), m.yy[k] = a(i, 1), m.zz[k] = a(i, 2);
    m.xy[k] = a(i, 3), m.xz[k] = a(i, 4), m.yz[k] = a(i, 5);
  }
  return m;
}
inline lanes::Vec3 load_lanes(const Vec3* v, int count) {
  lanes::Vec3 l;
  for (int k = 0; k < lanes::width; ++k) lanes::set_lane(l, k, v[k < count ? k : 0]);
  return l;
}
inline lanes::Real load_lanes(const double* v, int count) {
  lanes::Real l{};
  for (int k = 0; k < lanes::width; ++k) l[k] = v[k < count ? k : 0];
  return l;
}

}  // namespace fluidize
#endif
