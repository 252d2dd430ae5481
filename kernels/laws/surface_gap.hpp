#pragma once
// Minimum surface separation of two ellipsoids by the normal-parametrised common-normal Newton of
// docs/contact-algorithms.md section 3c. The unknown is the unit normal n; the support points
//   x_i(n) = Q_i n / h_i(n),   x_j(n) = r - Q_j n / h_j(n),   h_k(n) = sqrt(n^T Q_k n),
// (relative to c_i, r = c_j - c_i) touch the two tangent planes normal to n, and
//   phi(n) = n.r - h_i(n) - h_j(n)
// is the separation of those planes. Its gradient is d = x_j - x_i, so the common normal (zero
// tangential residual (I - n n^T) d) is the maximiser of phi over the unit sphere: the minimum
// gap when phi > 0, minus the separating-axis penetration depth when phi < 0. phi is concave
// (support functions are convex), so for a separated pair the maximiser is unique.
//
// Newton on the sphere: the Riemannian Hessian of -phi on the tangent plane is B_i + B_j + phi I,
// with B_k = E^T J_k E and J_k = [Q_k - Q_k n n^T Q_k / h_k^2] / h_k the Hessian of h_k; B_k is the
// tensor of principal radii of curvature of k at its support point, so the curvature of the gap
// profile K = B_i^-1 + B_j^-1 comes for free at the solution.
// Everything is relative to c_i in double precision: h/d ~ 2e-5 at h = 1 nm, d = 50 um.
#include "kernels/laws/contact_geometry.hpp"
#include "kernels/laws/curvature.hpp"
#include "kernels/laws/ellipsoid.hpp"

namespace fluidize {

struct SurfaceGap {
  double gap = 0;               // minimum separation h (> 0 separated; <= 0: -gap is the depth along normal)
  Vec3 normal;                  // common normal, unit, from i to j
  Vec3 point_i, point_j;        // closest points on i and j, relative to c_i
  double curvature_factor = 0;  // eta chi sigma = 2 / sqrt(det K), K = W_i + W_j at the closest points (= 2 R*)
  int iterations = 0;           // Newton steps to convergence (line-search trials and the final polish not counted)
  int start_iterations = 0;     // Perram-Wertheim iterations of a cold start (0 when warm)
  bool converged = false;       // |(I - n n^T)(x_j - x_i)| < residual_tolerance * (h_i + h_j), then one more step
  // Stopped once the gap was known to exceed the caller's limit: `gap` is then a lower bound and
  // the normal and points those of the last iterate, not the closest ones.
  bool beyond = false;
};

namespace gap_detail {

constexpr double residual_tolerance = 1e-10;  // relative to h_i + h_j ~ the centre distance
constexpr int iteration_cap = 20;
constexpr int line_search_cap = 30;
constexpr double armijo_slope = 1e-4;
// A step whose predicted gain of phi is below this (relative to h_i + h_j) is inside phi's own
// round-off; Armijo would then reject good quadratic-phase steps at random and stall the solve.
constexpr double round_off_gain = 1e-13;
// The margin of stop_above, relative to h_i + h_j: a million times round_off_gain, and at 50 um
// still 5e-14 m, a thousandth of h_max's smallest derived value.
constexpr double beyond_margin = 1e-9;
constexpr double max_turn = 0.5;  // largest tangent step [rad]: keeps normalize(n + E t) meaningful

constexpr double pw_tolerance = 1e-6;  // |d lambda|; only a starting normal, Newton on n does the rest
constexpr int pw_iteration_cap = 12;

// Symmetric 2x2 matrix on the tangent plane.
struct Sym2 {
  double xx = 0, xy = 0, yy = 0;
  KOKKOS_INLINE_FUNCTION double det() const { return xx * yy - xy * xy; }
  KOKKOS_INLINE_FUNCTION double min_eigenvalue() const {
    const double half_trace = 0.5 * (xx + yy);
    const double half_diff = 0.5 * (xx - yy);
    return half_trace - kx::sqrt(half_diff * half_diff + xy * xy);
  }
};
KOKKOS_INLINE_FUNCTION Sym2 operator+(const Sym2& a, const Sym2& b) { return {a.xx + b.xx, a.xy + b.xy, a.yy + b.yy}; }

// Support data of both ellipsoids for one normal.
struct Support {
  Vec3 n;
  double h_i = 0, h_j = 0;  // support heights
  Vec3 Qn_i, Qn_j;          // Q_k n
  Vec3 x_i, x_j;            // support points relative to c_i
  double phi = 0;           // n.r - h_i - h_j
  Vec3 d;                   // x_j - x_i = gradient of phi
};

KOKKOS_INLINE_FUNCTION Support evaluate_support(Vec3 r, const Mat3& Qi, const Mat3& Qj, Vec3 n) {
  Support s;
  s.n = n;
  s.Qn_i = Qi * n;
  s.Qn_j = Qj * n;
  s.h_i = kx::sqrt(dot(n, s.Qn_i));
  s.h_j = kx::sqrt(dot(n, s.Qn_j));
  s.x_i = s.Qn_i / s.h_i;
  s.x_j = r - s.Qn_j / s.h_j;
  s.phi = dot(n, r) - s.h_i - s.h_j;
  s.d = s.x_j - s.x_i;
  return s;
}

// B = E^T J E with J = [Q - (Q n)(Q n)^T / h^2] / h: the principal-radius tensor at the support point.
KOKKOS_INLINE_FUNCTION Sym2 radius_tensor(const Mat3& Q, Vec3 Qn, double h, Vec3 e1, Vec3 e2) {
  const double s1 = dot(e1, Qn) / h, s2 = dot(e2, Qn) / h;
  const Vec3 Qe1 = Q * e1;
  return {(dot(e1, Qe1) - s1 * s1) / h, (dot(e2, Qe1) - s1 * s2) / h, (dot(e2, Q * e2) - s2 * s2) / h};
}

// The Perram-Wertheim normal Q(lambda*)^-1 r, lambda* = argmax of
// f(l) = l (1 - l) r^T Q(l)^-1 r, Q(l) = (1 - l) Q_i + l Q_j: the normal of the scaled pair at
// tangency, which is the exact common normal for spheres and close to it for near contacts.
// f' is positive at 0 and negative at 1 with one root, so Newton is bracketed; the start
// l0 = h_i/(h_i + h_j) along r is the sphere answer. The normal is taken at the last evaluated l.
KOKKOS_INLINE_FUNCTION Vec3 perram_wertheim_normal(Vec3 r, const Mat3& Qi, const Mat3& Qj, int& iterations) {
  const Vec3 r_hat = normalized(r);
  const double hi = support_height(Qi, r_hat), hj = support_height(Qj, r_hat);
  const Mat3 dQ = Qj - Qi;
  double l = hi / (hi + hj), lo = 0, up = 1;
  Vec3 u = r_hat;
  for (int k = 0; k < pw_iteration_cap; ++k) {
    iterations = k + 1;
    const contact_detail::SpdFactor Q(Qi + l * dQ);
    u = Q.solve(r);
    const Vec3 v = dQ * u;
    const double S = dot(r, u), S1 = -dot(u, v), S2 = 2 * dot(v, Q.solve(v));
    const double f1 = (1 - 2 * l) * S + l * (1 - l) * S1;
    const double f2 = -2 * S + 2 * (1 - 2 * l) * S1 + l * (1 - l) * S2;
    // Convergence before the bracket test: a converged step may touch the bracket's end (the
    // current point), and bisecting then would throw the answer away.
    const double newton = f2 < 0 ? -f1 / f2 : 1.0;
    if (kx::abs(newton) < pw_tolerance) break;
    if (f1 > 0) lo = l; else up = l;
    double next = l + newton;
    if (!(f2 < 0 && next > lo && next < up)) next = 0.5 * (lo + up);
    l = next;
  }
  return normalized(u);
}

KOKKOS_INLINE_FUNCTION Vec3 start_normal(Vec3 r, const Mat3& Qi, const Mat3& Qj, Vec3 warm_normal, int& iterations) {
  iterations = 0;
  // A stored normal pointing away from j cannot be a contact normal (n.r = h_i + h_j + gap > 0).
  if (norm2(warm_normal) > 0 && dot(warm_normal, r) > 0) return normalized(warm_normal);
  if (norm2(r) == 0) return {0, 0, 1};
  return perram_wertheim_normal(r, Qi, Qj, iterations);
}

}  // namespace gap_detail

inline constexpr double no_stop = 1e300;  // stop_above: solve to convergence

// r = c_j - c_i (minimum image applied by the caller). warm_normal: the previous step's normal,
// or a zero vector for a cold start from the Perram-Wertheim normal. Well posed for separated
// pairs and for overlaps smaller than the smallest radii of curvature; for overlapping pairs the
// contact detection's normal is the one to use for forces.
// stop_above: phi at any normal is a lower bound of the gap (the planes normal to n touching the
// two bodies are phi apart), and the iterates only climb (the line search accepts no loss beyond
// round_off_gain); so once an iterate's phi exceeds stop_above plus a margin far above that
// round-off, the gap does too and the solve stops there (`beyond`): a caller that needs no more
// than "farther than h_max" gets the same answer without the rest of the iterations.
KOKKOS_INLINE_FUNCTION SurfaceGap minimum_surface_gap(Vec3 r, const EllipsoidFrame& ei, const EllipsoidFrame& ej,
                                                      Vec3 warm_normal, double stop_above = no_stop) {
  using namespace gap_detail;
  SurfaceGap out;
  Support s = evaluate_support(r, ei.Q, ej.Q, start_normal(r, ei.Q, ej.Q, warm_normal, out.start_iterations));
  Vec3 e1, e2;
  Sym2 Bi, Bj;
  const double stop_at = stop_above + beyond_margin * (s.h_i + s.h_j);
  for (int it = 0;; ++it) {
    if (s.phi > stop_at) {
      out.beyond = true;
      out.gap = s.phi;
      out.normal = s.n;
      out.point_i = s.x_i;
      out.point_j = s.x_j;
      return out;
    }
    tangent_basis(s.n, e1, e2);
    Bi = radius_tensor(ei.Q, s.Qn_i, s.h_i, e1, e2);
    Bj = radius_tensor(ej.Q, s.Qn_j, s.h_j, e1, e2);
    const double g1 = dot(e1, s.d), g2 = dot(e2, s.d);
    const double scale = s.h_i + s.h_j;
    const double tol = residual_tolerance * scale;
    const bool converged = g1 * g1 + g2 * g2 < tol * tol;
    if (!converged && it == iteration_cap) break;

    // Exact Newton while the Hessian stays safely positive (always when separated); for deeper
    // overlaps the phi I term is bounded so the step stays an ascent direction.
    Sym2 H = Bi + Bj;
    const double shift = kx::fmax(s.phi, -0.5 * H.min_eigenvalue());
    H.xx += shift;
    H.yy += shift;
    const double det = H.det();
    double t1 = (H.yy * g1 - H.xy * g2) / det, t2 = (H.xx * g2 - H.xy * g1) / det;
    if (converged) {
      // The step is already computed and, in the quadratic phase, squares the residual: taking it
      // costs one support evaluation and leaves the points and normal at round-off instead of at
      // the 1e-10 stopping level (the gap itself is second order and was already there).
      s = evaluate_support(r, ei.Q, ej.Q, normalized(s.n + t1 * e1 + t2 * e2));
      out.converged = true;
      break;
    }
    const double length = kx::sqrt(t1 * t1 + t2 * t2);
    if (length > max_turn) {
      t1 *= max_turn / length;
      t2 *= max_turn / length;
    }
    const Vec3 step = t1 * e1 + t2 * e2;
    const double predicted_gain = t1 * g1 + t2 * g2;  // directional derivative of phi along the step

    double alpha = 1;
    Support trial;
    for (int ls = 0; ls < line_search_cap; ++ls) {
      trial = evaluate_support(r, ei.Q, ej.Q, normalized(s.n + alpha * step));
      if (alpha * predicted_gain < round_off_gain * scale ||
          trial.phi >= s.phi + armijo_slope * alpha * predicted_gain)
        break;
      alpha *= 0.5;
    }
    s = trial;
    out.iterations = it + 1;
  }
  out.gap = s.phi;
  out.normal = s.n;
  out.point_i = s.x_i;
  out.point_j = s.x_j;
  // det K = det(B_i^-1 + B_j^-1) = det(B_i + B_j) / (det B_i det B_j): no inverse needed.
  const double det_sum = (Bi + Bj).det();
  out.curvature_factor = det_sum > 0 ? 2 * kx::sqrt(Bi.det() * Bj.det() / det_sum) : 0.0;
  return out;
}

}  // namespace fluidize
