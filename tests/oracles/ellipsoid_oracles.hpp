#pragma once
// Host-only brute-force references for the ellipsoid contact tests (docs/contact-algorithms.md
// section 3e). They share no code with kernels/: shapes are rebuilt with Eigen's quaternion,
// global minima come from dense sampling, and only then a local refinement adds the digits.
// Host-only: without CUDA annotations nvcc has no __host__ __device__ defaults of Eigen to warn about.
#ifndef EIGEN_NO_CUDA
#define EIGEN_NO_CUDA
#endif
#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "core/constants.hpp"

namespace fluidize::oracle {

using Vec = Eigen::Vector3d;
using Mat = Eigen::Matrix3d;
using fluidize::pi;

struct Ellipsoid {
  Mat R;     // body -> space
  Vec semi;  // body semi-axes
  Mat A, Q;  // R diag(semi^-2) R^T, R diag(semi^2) R^T
};

inline Ellipsoid make_ellipsoid(double qw, double qx, double qy, double qz, const Vec& semi) {
  Ellipsoid e;
  e.R = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
  e.semi = semi;
  e.A = e.R * semi.cwiseInverse().cwiseAbs2().asDiagonal() * e.R.transpose();
  e.Q = e.R * semi.cwiseAbs2().asDiagonal() * e.R.transpose();
  return e;
}

inline Vec surface_point(const Ellipsoid& e, double theta, double phi) {
  const Vec body(e.semi.x() * std::sin(theta) * std::cos(phi), e.semi.y() * std::sin(theta) * std::sin(phi),
                 e.semi.z() * std::cos(theta));
  return e.R * body;
}

// Minimises f(u) over R^2 by Nelder-Mead until the simplex is smaller than tol.
template <class F>
std::array<double, 2> nelder_mead(F f, std::array<double, 2> start, double step, double tol, int max_iter = 4000) {
  std::array<std::array<double, 2>, 3> x = {start, start, start};
  x[1][0] += step;
  x[2][1] += step;
  std::array<double, 3> fx = {f(x[0]), f(x[1]), f(x[2])};
  auto at = [](const std::array<double, 2>& a, const std::array<double, 2>& b, double t) {
    return std::array<double, 2>{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])};
  };
  for (int it = 0; it < max_iter; ++it) {
    std::array<int, 3> o = {0, 1, 2};
    std::sort(o.begin(), o.end(), [&](int a, int b) { return fx[a] < fx[b]; });
    const auto best = x[o[0]], mid = x[o[1]], worst = x[o[2]];
    const double f_best = fx[o[0]], f_mid = fx[o[1]], f_worst = fx[o[2]];
    const double size = std::max(std::hypot(mid[0] - best[0], mid[1] - best[1]),
                                 std::hypot(worst[0] - best[0], worst[1] - best[1]));
    if (size < tol) break;
    const std::array<double, 2> centroid = {0.5 * (best[0] + mid[0]), 0.5 * (best[1] + mid[1])};
    const auto reflected = at(centroid, worst, -1.0);
    const double f_reflected = f(reflected);
    std::array<std::array<double, 2>, 3> nx = {best, mid, worst};
    std::array<double, 3> nf = {f_best, f_mid, f_worst};
    if (f_reflected < f_best) {
      const auto expanded = at(centroid, worst, -2.0);
      const double f_expanded = f(expanded);
      nx[2] = f_expanded < f_reflected ? expanded : reflected;
      nf[2] = std::min(f_expanded, f_reflected);
    } else if (f_reflected < f_mid) {
      nx[2] = reflected;
      nf[2] = f_reflected;
    } else {
      const auto contracted = at(centroid, worst, f_reflected < f_worst ? -0.5 : 0.5);
      const double f_contracted = f(contracted);
      if (f_contracted < std::min(f_reflected, f_worst)) {
        nx[2] = contracted;
        nf[2] = f_contracted;
      } else {
        for (int k = 1; k < 3; ++k) {
          nx[k] = at(best, nx[k], 0.5);
          nf[k] = f(nx[k]);
        }
      }
    }
    x = nx;
    fx = nf;
  }
  int b = 0;
  for (int k = 1; k < 3; ++k)
    if (fx[k] < fx[b]) b = k;
  return x[b];
}

// Orthonormal tangent pair of a unit vector, for local charts on the unit sphere.
inline std::pair<Vec, Vec> tangent_pair(const Vec& n) {
  const Vec helper = std::abs(n.x()) < 0.6 ? Vec::UnitX() : Vec::UnitY();
  const Vec e1 = n.cross(helper).normalized();
  return {e1, n.cross(e1)};
}

// ---- Deepest point (GP definition): the point of surface i with the smallest F_j. ----
// Global search on a (theta, phi) grid of surface i, then Newton on the Lagrange conditions
// A_j (x - r) + lambda A_i x = 0, x^T A_i x = 1 from the best sample. Centre of i at 0, of j at r.
inline Vec deepest_point(const Ellipsoid& ei, const Ellipsoid& ej, const Vec& r, int n_theta = 160) {
  auto Fj = [&](const Vec& x) { return (x - r).dot(ej.A * (x - r)) - 1; };
  Vec best = surface_point(ei, 0, 0);
  double f_best = Fj(best);
  for (int a = 0; a <= n_theta; ++a)
    for (int b = 0; b < 2 * n_theta; ++b) {
      const Vec x = surface_point(ei, pi * a / n_theta, pi * b / n_theta);
      const double f = Fj(x);
      if (f < f_best) {
        f_best = f;
        best = x;
      }
    }
  Vec x = best;
  double lambda = -(ei.A * x).dot(ej.A * (x - r)) / (ei.A * x).squaredNorm();
  for (int it = 0; it < 50; ++it) {
    Eigen::Vector4d residual;
    residual.head<3>() = ej.A * (x - r) + lambda * ei.A * x;
    residual(3) = 0.5 * (x.dot(ei.A * x) - 1);
    Eigen::Matrix4d jac = Eigen::Matrix4d::Zero();
    jac.topLeftCorner<3, 3>() = ej.A + lambda * ei.A;
    jac.topRightCorner<3, 1>() = ei.A * x;
    jac.bottomLeftCorner<1, 3>() = (ei.A * x).transpose();
    const Eigen::Vector4d step = jac.fullPivLu().solve(-residual);
    x += step.head<3>();
    lambda += step(3);
    if (step.head<3>().norm() < 1e-16 * ei.semi.maxCoeff()) break;
  }
  return x;
}

// ---- Exact contact normal and depth (minimum translation, separating-axis form). ----
// s = max_{|n|=1} [n.r - sqrt(n^T Q_i n) - sqrt(n^T Q_j n)]: -s is the penetration depth when
// the pair overlaps (s is the gap otherwise) and the maximiser is the contact normal, i -> j.
struct Translation {
  double depth = 0;
  Vec normal;
};

inline double axis_separation(const Mat& Qi, const Mat& Qj, const Vec& r, const Vec& n) {
  return n.dot(r) - std::sqrt(n.dot(Qi * n)) - std::sqrt(n.dot(Qj * n));
}

inline Translation minimum_translation(const Mat& Qi, const Mat& Qj, const Vec& r, std::mt19937_64& rng,
                                       int samples = 4000) {
  std::normal_distribution<double> gauss;
  std::vector<std::pair<double, Vec>> seeds;
  seeds.emplace_back(axis_separation(Qi, Qj, r, r.normalized()), r.normalized());
  for (int k = 0; k < samples; ++k) {
    const Vec n = Vec(gauss(rng), gauss(rng), gauss(rng)).normalized();
    seeds.emplace_back(axis_separation(Qi, Qj, r, n), n);
  }
  std::partial_sort(seeds.begin(), seeds.begin() + 3, seeds.end(),
                    [](const auto& a, const auto& b) { return a.first > b.first; });
  Translation best{std::numeric_limits<double>::infinity(), Vec::UnitZ()};
  for (int k = 0; k < 3; ++k) {
    Vec n = seeds[k].second;
    for (int restart = 0; restart < 2; ++restart) {  // re-centre the chart on the current optimum
      const std::pair<Vec, Vec> t = tangent_pair(n);
      auto chart = [&](const std::array<double, 2>& u) { return Vec((n + u[0] * t.first + u[1] * t.second).normalized()); };
      const auto u = nelder_mead([&](const std::array<double, 2>& v) { return -axis_separation(Qi, Qj, r, chart(v)); },
                                 {0.0, 0.0}, restart == 0 ? 0.02 : 1e-5, 1e-14);
      n = chart(u);
    }
    const double depth = -axis_separation(Qi, Qj, r, n);
    if (depth < best.depth) best = {depth, n};
  }
  return best;
}

// ---- Perram-Wertheim contact function F = max_l l(1-l) r^T [(1-l)Q_i + l Q_j]^-1 r. ----
// F < 1 overlap, F > 1 separated; F(t r) = t^2 F(r) gives the tangency distance along a direction.
inline double pw_contact_function(const Mat& Qi, const Mat& Qj, const Vec& r) {
  auto f = [&](double l) { return l * (1 - l) * r.dot(((1 - l) * Qi + l * Qj).llt().solve(r)); };
  double best_l = 0.5, best_f = f(0.5);
  for (int k = 1; k < 64; ++k) {
    const double l = k / 64.0, v = f(l);
    if (v > best_f) {
      best_f = v;
      best_l = l;
    }
  }
  double lo = std::max(0.0, best_l - 1.0 / 64), hi = std::min(1.0, best_l + 1.0 / 64);
  const double golden = 0.5 * (std::sqrt(5.0) - 1);
  double a = hi - golden * (hi - lo), b = lo + golden * (hi - lo), fa = f(a), fb = f(b);
  while (hi - lo > 1e-13) {
    if (fa > fb) {
      hi = b;
      b = a;
      fb = fa;
      a = hi - golden * (hi - lo);
      fa = f(a);
    } else {
      lo = a;
      a = b;
      fa = fb;
      b = lo + golden * (hi - lo);
      fb = f(b);
    }
  }
  return std::max({best_f, fa, fb});
}

inline double tangency_distance(const Mat& Qi, const Mat& Qj, const Vec& direction) {
  return 1.0 / std::sqrt(pw_contact_function(Qi, Qj, direction.normalized()));
}

// ---- Lowest point against a plane: min of w.x over the surface (x relative to the centre). ----
// Returns the minimising surface point; dense grid, then Nelder-Mead in (theta, phi).
inline Vec lowest_point_along(const Ellipsoid& e, const Vec& w, int n_theta = 200) {
  double best_t = 0, best_p = 0, f_best = w.dot(surface_point(e, 0, 0));
  for (int a = 0; a <= n_theta; ++a)
    for (int b = 0; b < 2 * n_theta; ++b) {
      const double t = pi * a / n_theta, p = pi * b / n_theta, f = w.dot(surface_point(e, t, p));
      if (f < f_best) {
        f_best = f;
        best_t = t;
        best_p = p;
      }
    }
  // The (theta, phi) chart is singular at its poles: refine in a chart of body directions centred
  // on the best sample instead.
  const Vec guess = surface_point(e, best_t, best_p);
  const Vec body_dir = (e.R.transpose() * guess).cwiseQuotient(e.semi).normalized();
  const std::pair<Vec, Vec> t = tangent_pair(body_dir);
  auto point = [&](const std::array<double, 2>& u) {
    const Vec dir = (body_dir + u[0] * t.first + u[1] * t.second).normalized();
    return Vec(e.R * dir.cwiseProduct(e.semi));
  };
  auto height = [&](const std::array<double, 2>& u) { return w.dot(point(u)); };
  auto v = nelder_mead(height, {0.0, 0.0}, 0.01, 1e-14);
  v = nelder_mead(height, v, 1e-6, 1e-15);
  return point(v);
}

// ---- Curvatures of an ellipsoid at a surface point (body-frame closed forms, notes section 5). ----
inline double gaussian_curvature(const Vec& semi, const Vec& body_point) {
  const Vec s2 = semi.cwiseAbs2();
  const double g = (body_point.cwiseAbs2().cwiseQuotient(s2.cwiseAbs2())).sum();
  return 1.0 / (s2.prod() * g * g);
}

inline double mean_curvature(const Vec& semi, const Vec& body_point) {
  const Vec s2 = semi.cwiseAbs2();
  const double g = (body_point.cwiseAbs2().cwiseQuotient(s2.cwiseAbs2())).sum();
  return std::abs(body_point.squaredNorm() - s2.sum()) / (2 * s2.prod() * std::pow(g, 1.5));
}

inline std::array<double, 4> random_quaternion(std::mt19937_64& rng) {
  std::normal_distribution<double> gauss;
  std::array<double, 4> q = {gauss(rng), gauss(rng), gauss(rng), gauss(rng)};
  const double s = 1.0 / std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& c : q) c *= s;
  return q;
}

inline Vec random_direction(std::mt19937_64& rng) {
  std::normal_distribution<double> gauss;
  return Vec(gauss(rng), gauss(rng), gauss(rng)).normalized();
}

// ---- Closest points of two separated ellipsoids (and the common normal of a small overlap). ----
// Global part: the support-function maximum over directions (minimum_translation). Refinement:
// Newton on the Lagrange conditions of the two closest points x (on i) and y (on j),
//   y - x = l_i A_i x,   x - y = l_j A_j (y - r),   x^T A_i x = 1,   (y - r)^T A_j (y - r) = 1,
// which converges quadratically and shares nothing with the normal-parametrised kernel.
struct ClosestPoints {
  double gap = 0;  // n.(y - x): > 0 separated, < 0 overlapping
  Vec normal;      // outward normal of i at x, i -> j
  Vec x_i, x_j;    // relative to c_i
  int newton_steps = 0;
};

inline ClosestPoints closest_points(const Ellipsoid& ei, const Ellipsoid& ej, const Vec& r, std::mt19937_64& rng) {
  const Translation t = minimum_translation(ei.Q, ej.Q, r, rng);
  const Vec n0 = t.normal;
  Vec x = ei.Q * n0 / std::sqrt(n0.dot(ei.Q * n0));
  Vec y = r - ej.Q * n0 / std::sqrt(n0.dot(ej.Q * n0));
  double li = (y - x).dot(ei.A * x) / (ei.A * x).squaredNorm();
  double lj = (x - y).dot(ej.A * (y - r)) / (ej.A * (y - r)).squaredNorm();
  const double size = std::max(ei.semi.maxCoeff(), ej.semi.maxCoeff());
  ClosestPoints out;
  for (int it = 0; it < 40; ++it) {
    Eigen::Matrix<double, 8, 1> residual;
    residual.segment<3>(0) = y - x - li * (ei.A * x);
    residual.segment<3>(3) = x - y - lj * (ej.A * (y - r));
    residual(6) = 0.5 * (x.dot(ei.A * x) - 1);
    residual(7) = 0.5 * ((y - r).dot(ej.A * (y - r)) - 1);
    Eigen::Matrix<double, 8, 8> jac = Eigen::Matrix<double, 8, 8>::Zero();
    jac.block<3, 3>(0, 0) = -Mat::Identity() - li * ei.A;
    jac.block<3, 3>(0, 3) = Mat::Identity();
    jac.block<3, 1>(0, 6) = -(ei.A * x);
    jac.block<3, 3>(3, 0) = Mat::Identity();
    jac.block<3, 3>(3, 3) = -Mat::Identity() - lj * ej.A;
    jac.block<3, 1>(3, 7) = -(ej.A * (y - r));
    jac.block<1, 3>(6, 0) = (ei.A * x).transpose();
    jac.block<1, 3>(7, 3) = (ej.A * (y - r)).transpose();
    const Eigen::Matrix<double, 8, 1> step = jac.fullPivLu().solve(-residual);
    x += step.segment<3>(0);
    y += step.segment<3>(3);
    li += step(6);
    lj += step(7);
    out.newton_steps = it + 1;
    if (std::max(step.segment<3>(0).norm(), step.segment<3>(3).norm()) < 1e-17 * size) break;
  }
  out.x_i = x;
  out.x_j = y;
  out.normal = (ei.A * x).normalized();
  out.gap = out.normal.dot(y - x);
  return out;
}

// ---- Gap profile Hessian by finite differences (the curvature factor's oracle). ----
// Along the line x_mid + u + t n (u in the tangent plane, x_mid the midpoint of the closest
// points) each surface is crossed near its closest point at t_i(u), t_j(u); the local gap
// g(u) = t_j - t_i = h + u^T K u / 2 + O(u^4) has Hessian K = W_i + W_j. Central second
// differences at steps u and u/2, Richardson-extrapolated, give det K to ~1e-9 relative.
inline double line_crossing_near(const Mat& A, const Vec& base_rel_centre, const Vec& n) {
  // Root of (p + t n)^T A (p + t n) = 1 of smaller magnitude, in the cancellation-free form.
  const double a = n.dot(A * n), b = n.dot(A * base_rel_centre), c = base_rel_centre.dot(A * base_rel_centre) - 1;
  return -c / (b + std::copysign(std::sqrt(b * b - a * c), b));
}

inline double gap_profile_determinant(const Ellipsoid& ei, const Ellipsoid& ej, const Vec& r, const ClosestPoints& cp,
                                      double step) {
  const Vec mid = 0.5 * (cp.x_i + cp.x_j);
  const std::pair<Vec, Vec> t = tangent_pair(cp.normal);
  auto gap_at = [&](double u1, double u2) {
    const Vec p = mid + u1 * t.first + u2 * t.second;
    return line_crossing_near(ej.A, p - r, cp.normal) - line_crossing_near(ei.A, p, cp.normal);
  };
  auto hessian = [&](double u) {
    const double g0 = gap_at(0, 0);
    Eigen::Matrix2d K;
    K(0, 0) = (gap_at(u, 0) - 2 * g0 + gap_at(-u, 0)) / (u * u);
    K(1, 1) = (gap_at(0, u) - 2 * g0 + gap_at(0, -u)) / (u * u);
    K(0, 1) = K(1, 0) = (gap_at(u, u) - gap_at(u, -u) - gap_at(-u, u) + gap_at(-u, -u)) / (4 * u * u);
    return K;
  };
  const Eigen::Matrix2d K = (4 * hessian(0.5 * step) - hessian(step)) / 3;
  return K.determinant();
}

}  // namespace fluidize::oracle
