// Minimum surface separation of two ellipsoids (kernels/laws/surface_gap.hpp) against an independent
// closest-point oracle (support-function search + Newton on the Lagrange conditions), a
// finite-difference oracle of the gap profile's curvature, and the analytic configurations of
// docs/contact-algorithms.md section 8. Device functions run in a parallel_for on TEST_EXECSPACE.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "core/shape.hpp"
#include "kernels/laws/surface_gap.hpp"
#include "tests/device_map.hpp"
#include "tests/geometry_fixtures.hpp"
#include "tests/oracles/oracle_conversions.hpp"
#include "tests/test_harness.hpp"

namespace {

using fluidize::Quat;
using fluidize::SurfaceGap;
using fluidize::Vec3;
namespace oracle = fluidize::oracle;

using fluidize::testing::map_on_device;

struct PairInput {
  Vec3 r;  // c_j - c_i
  Quat qi, qj;
  Vec3 semi_i, semi_j;
  Vec3 warm_normal;  // zero: cold start
};

struct SolveGap {
  KOKKOS_INLINE_FUNCTION SurfaceGap operator()(const PairInput& p) const {
    return fluidize::minimum_surface_gap(p.r, fluidize::ellipsoid_frame(p.qi, p.semi_i),
                                         fluidize::ellipsoid_frame(p.qj, p.semi_j), p.warm_normal);
  }
};

std::vector<SurfaceGap> solve_on_device(const std::vector<PairInput>& pairs) {
  return map_on_device<SurfaceGap>(pairs, SolveGap{});
}

// The same solve told that nothing beyond `limit` matters.
struct SolveGapUpTo {
  double limit = 0;
  KOKKOS_INLINE_FUNCTION SurfaceGap operator()(const PairInput& p) const {
    return fluidize::minimum_surface_gap(p.r, fluidize::ellipsoid_frame(p.qi, p.semi_i),
                                         fluidize::ellipsoid_frame(p.qj, p.semi_j), p.warm_normal, limit);
  }
};

// ---- host-side conversions and pair generation ----
using fluidize::oracle::to_eigen;
using fluidize::oracle::from_eigen;
using fluidize::oracle::to_quat;
using fluidize::oracle::oracle_ellipsoid;
double angle_rad(Vec3 a, Vec3 b) { return std::atan2(fluidize::norm(fluidize::cross(a, b)), fluidize::dot(a, b)); }
Vec3 spheroid_axes(double d_p, double alpha) { return fluidize::make_spheroid(d_p, alpha, 1.0).semi_axes; }

struct PairShape {
  double alpha_i, alpha_j, d_i, d_j;
  double mean_diameter() const { return 0.5 * (d_i + d_j); }
};

std::vector<PairShape> same_and_mixed_shapes() {
  std::vector<PairShape> shapes;
  for (double a : {0.25, 0.5, 1.0, 2.0, 3.5}) shapes.push_back({a, a, 1.0, 1.0});
  shapes.push_back({0.25, 3.5, 1.0, 0.8});
  shapes.push_back({2.0, 0.5, 50e-6, 65e-6});  // physical size: nothing may depend on units
  return shapes;
}

// Random orientations and direction; centre distance = tangency distance along the direction
// (PW oracle) + gap * mean diameter. The minimum gap is then positive and of the order of gap.
PairInput random_pair(const PairShape& shape, double gap, std::mt19937_64& rng) {
  PairInput p;
  p.qi = to_quat(oracle::random_quaternion(rng));
  p.qj = to_quat(oracle::random_quaternion(rng));
  p.semi_i = spheroid_axes(shape.d_i, shape.alpha_i);
  p.semi_j = spheroid_axes(shape.d_j, shape.alpha_j);
  const oracle::Vec dir = oracle::random_direction(rng);
  const double t0 = oracle::tangency_distance(oracle_ellipsoid(p.qi, p.semi_i).Q, oracle_ellipsoid(p.qj, p.semi_j).Q, dir);
  p.r = from_eigen((t0 + gap * shape.mean_diameter()) * dir);
  return p;
}

double log_uniform(double lo, double hi, std::mt19937_64& rng) {
  return lo * std::pow(hi / lo, std::uniform_real_distribution<double>(0, 1)(rng));
}

struct IterationStats {
  double sum = 0;
  int max = 0, count = 0;
  void add(int it) {
    sum += it;
    max = std::max(max, it);
    ++count;
  }
  double mean() const { return count ? sum / count : 0; }
};

struct Worst {
  double gap = 0, point = 0, angle = 0, surface = 0, curvature = 0;
};

// Compares kernel results with the oracle; returns the worst deviations. tol_gap is relative.
Worst compare_with_oracle(const std::vector<PairInput>& pairs, const std::vector<SurfaceGap>& got,
                          const std::vector<double>& size, double tol_gap, bool check_curvature, std::mt19937_64& rng) {
  Worst w;
  for (size_t k = 0; k < pairs.size(); ++k) {
    const auto ei = oracle_ellipsoid(pairs[k].qi, pairs[k].semi_i);
    const auto ej = oracle_ellipsoid(pairs[k].qj, pairs[k].semi_j);
    const oracle::Vec r = to_eigen(pairs[k].r);
    const oracle::ClosestPoints cp = oracle::closest_points(ei, ej, r, rng);
    const SurfaceGap& g = got[k];
    EXPECT_TRUE(g.converged) << "pair " << k;
    EXPECT_LE(g.iterations, 20) << "pair " << k;
    const double e_gap = std::abs(g.gap - cp.gap) / std::abs(cp.gap);
    const double e_point =
        std::max((to_eigen(g.point_i) - cp.x_i).norm(), (to_eigen(g.point_j) - cp.x_j).norm()) / size[k];
    const double e_angle = angle_rad(g.normal, from_eigen(cp.normal));
    const oracle::Vec xi = to_eigen(g.point_i), xj = to_eigen(g.point_j) - r;
    const double e_surface = std::max(std::abs(xi.dot(ei.A * xi) - 1), std::abs(xj.dot(ej.A * xj) - 1));
    EXPECT_LT(e_gap, tol_gap) << "pair " << k << " gap " << cp.gap / size[k];
    EXPECT_LT(e_point, 1e-12) << "pair " << k;
    EXPECT_LT(e_angle, 1e-12) << "pair " << k;
    EXPECT_LT(e_surface, 1e-13) << "pair " << k;
    // The common normal: x_j - x_i parallel to n (the stopping level is 1e-10 (h_i + h_j); the
    // final polishing step takes it to round-off).
    EXPECT_LT(fluidize::norm(fluidize::cross(g.point_j - g.point_i, g.normal)), 1e-13 * size[k]) << "pair " << k;
    w.gap = std::max(w.gap, e_gap);
    w.point = std::max(w.point, e_point);
    w.angle = std::max(w.angle, e_angle);
    w.surface = std::max(w.surface, e_surface);
    if (check_curvature) {
      auto smallest_radius = [](Vec3 s) { return std::min(s.x * s.x / s.z, s.z * s.z / s.x); };  // spheroid (a, a, c)
      const double r_min = std::min(smallest_radius(pairs[k].semi_i), smallest_radius(pairs[k].semi_j));
      const double det = oracle::gap_profile_determinant(ei, ej, r, cp, 2e-3 * r_min);
      const double ecs = 2 / std::sqrt(det);
      const double e_curv = std::abs(g.curvature_factor - ecs) / ecs;
      EXPECT_LT(e_curv, 1e-6) << "pair " << k;
      w.curvature = std::max(w.curvature, e_curv);
    }
  }
  return w;
}

// ---- (a) random separated pairs against the oracles ----
TEST(SurfaceGap, MatchesClosestPointAndCurvatureOracles) {
  std::mt19937_64 rng(20240612);
  std::vector<PairInput> pairs;
  std::vector<double> size;
  for (const PairShape& shape : same_and_mixed_shapes())
    for (int k = 0; k < 24; ++k) {
      pairs.push_back(random_pair(shape, log_uniform(1e-4, 5e-2, rng), rng));
      size.push_back(shape.mean_diameter());
    }
  const auto got = solve_on_device(pairs);
  IterationStats it;
  for (const SurfaceGap& g : got) it.add(g.iterations);
  const Worst w = compare_with_oracle(pairs, got, size, 1e-9, true, rng);
  std::printf("[ gap vs oracle ] %zu pairs, gaps 1e-4..5e-2 d_p: worst rel. gap error %.2e, |x - x_o|/d_p %.2e, "
              "normal %.2e rad, surface residual %.2e, curvature factor %.2e; cold iterations mean %.2f max %d\n",
              pairs.size(), w.gap, w.point, w.angle, w.surface, w.curvature, it.mean(), it.max);
}

// ---- (b) nanometre gaps at the paper's size: the digits that relative coordinates keep ----
TEST(SurfaceGap, NanometreGapsAtFiftyMicrons) {
  std::mt19937_64 rng(31);
  const double d_p = 50e-6;
  std::vector<PairInput> pairs;
  std::vector<double> size;
  for (double alpha : {0.25, 1.0, 3.5})
    for (int k = 0; k < 12; ++k) {
      pairs.push_back(random_pair({alpha, alpha, d_p, d_p}, log_uniform(1e-9, 1e-7, rng) / d_p, rng));
      size.push_back(d_p);
    }
  const auto got = solve_on_device(pairs);
  const Worst w = compare_with_oracle(pairs, got, size, 1e-9, false, rng);
  double smallest = 1;
  for (const SurfaceGap& g : got) smallest = std::min(smallest, g.gap);
  EXPECT_LT(smallest, 3e-9);
  std::printf("[ nm gaps ] %zu pairs, d_p = 50 um, smallest gap %.2e m: worst rel. gap error %.2e, normal %.2e rad\n",
              pairs.size(), smallest, w.gap, w.angle);
}

// ---- (b2) a solve that stops once the gap is known to exceed h_max ----
// The van der Waals force needs the gap only below h_max: a solve told so stops at the first
// iterate whose phi exceeds it, a lower bound of the gap. Pairs around a 22 nm h_max at 50 um:
// every stopped solve is one whose full answer is indeed above the limit, and every other
// answer is the full solve's, bit for bit (so the forces, and the trajectories, are unchanged).
TEST(SurfaceGap, StopsOnceTheGapIsBeyondTheLimit) {
  std::mt19937_64 rng(53);
  const double d_p = 50e-6, h_max = 22e-9;
  std::vector<PairInput> pairs;
  for (double alpha : {0.25, 0.5, 1.0, 2.5, 3.5})
    for (int k = 0; k < 40; ++k) pairs.push_back(random_pair({alpha, alpha, d_p, d_p}, log_uniform(2e-9, 2e-6, rng) / d_p, rng));
  const auto full = solve_on_device(pairs);
  const auto limited = map_on_device<SurfaceGap>(pairs, SolveGapUpTo{h_max});
  int stopped = 0, below = 0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (limited[k].beyond) {
      ++stopped;
      EXPECT_GT(full[k].gap, h_max) << "pair " << k;
      EXPECT_LE(limited[k].gap, full[k].gap * (1 + 1e-12)) << "a stopped solve's gap is a lower bound";
      EXPECT_LE(limited[k].iterations, full[k].iterations);
    } else {
      below += full[k].gap < h_max;
      EXPECT_EQ(limited[k].gap, full[k].gap) << "pair " << k;
      EXPECT_EQ(limited[k].normal.x, full[k].normal.x);
      EXPECT_EQ(limited[k].curvature_factor, full[k].curvature_factor);
    }
  }
  // Most of these pairs are beyond h_max, and most of those are known so before converging.
  EXPECT_GT(stopped, static_cast<int>(pairs.size()) / 2);
  EXPECT_GT(below, 0);
  std::printf("[ stop above ] %zu pairs: %d stopped beyond h_max, %d below it solved in full\n", pairs.size(), stopped,
              below);
}

// ---- (c) small overlaps: -gap is the separating-axis (minimum translation) depth ----
TEST(SurfaceGap, SmallOverlapGivesMinimumTranslationDepth) {
  std::mt19937_64 rng(37);
  std::vector<PairInput> pairs;
  std::vector<double> size;
  for (const PairShape& shape : same_and_mixed_shapes())
    for (int k = 0; k < 10; ++k) {
      pairs.push_back(random_pair(shape, -log_uniform(1e-4, 1e-2, rng), rng));
      size.push_back(shape.mean_diameter());
    }
  const auto got = solve_on_device(pairs);
  double worst_depth = 0, worst_angle = 0;
  for (size_t k = 0; k < pairs.size(); ++k) {
    const auto ei = oracle_ellipsoid(pairs[k].qi, pairs[k].semi_i);
    const auto ej = oracle_ellipsoid(pairs[k].qj, pairs[k].semi_j);
    const oracle::ClosestPoints cp = oracle::closest_points(ei, ej, to_eigen(pairs[k].r), rng);
    ASSERT_LT(cp.gap, 0);
    EXPECT_TRUE(got[k].converged) << "pair " << k;
    const double e = std::abs(got[k].gap - cp.gap) / std::abs(cp.gap);
    const double a = angle_rad(got[k].normal, from_eigen(cp.normal));
    EXPECT_LT(e, 1e-9) << "pair " << k;
    EXPECT_LT(a, 1e-12) << "pair " << k;
    worst_depth = std::max(worst_depth, e);
    worst_angle = std::max(worst_angle, a);
  }
  std::printf("[ overlap ] %zu pairs, overlaps 1e-4..1e-2 d_p: worst rel. depth error %.2e, normal %.2e rad\n",
              pairs.size(), worst_depth, worst_angle);
}

// ---- (d) analytic configurations, each along x, y and z ----
using fluidize::testing::axis_frames;
using fluidize::testing::Frame3;
using fluidize::testing::quat_z_to;

struct Analytic {
  const char* name;
  PairInput pair;
  double gap, curvature_factor, point_i;  // point_i: distance of i's closest point from c_i along d
};

TEST(SurfaceGap, AnalyticConfigurations) {
  const double L = 25e-6, a = 1.0 * L, c = 2.0 * L, h = 1e-3 * L;
  const Vec3 semi{a, a, c};
  const double R1 = 1.0 * L, R2 = 2.5 * L;
  std::vector<Analytic> cases;
  for (const Frame3& f : axis_frames()) {
    cases.push_back({"equal spheres", {(2 * R1 + h) * f.d, quat_z_to(f.p), quat_z_to(f.q), {R1, R1, R1}, {R1, R1, R1}, {}},
                     h, R1, R1});
    cases.push_back({"unequal spheres", {(R1 + R2 + h) * f.d, {}, quat_z_to(f.p), {R1, R1, R1}, {R2, R2, R2}, {}},
                     h, 2 * R1 * R2 / (R1 + R2), R1});
    cases.push_back({"end to end", {(2 * c + h) * f.d, quat_z_to(f.d), quat_z_to(-1.0 * f.d), semi, semi, {}},
                     h, a * a / c, c});
    cases.push_back({"side by side parallel", {(2 * a + h) * f.d, quat_z_to(f.p), quat_z_to(f.p), semi, semi, {}},
                     h, c, a});
    cases.push_back({"crossed", {(2 * a + h) * f.d, quat_z_to(f.p), quat_z_to(f.q), semi, semi, {}},
                     h, 2 * a * c * c / (a * a + c * c), a});
    // Tip of i (curvature c/a^2 both ways) on the equator of j (1/M = a/c^2 along j's axis, 1/N = 1/a).
    const double det_T = (c / (a * a) + a / (c * c)) * (c / (a * a) + 1 / a);
    cases.push_back({"T-contact", {(c + a + h) * f.d, quat_z_to(f.d), quat_z_to(f.q), semi, semi, {}},
                     h, 2 / std::sqrt(det_T), c});
  }
  std::vector<PairInput> pairs;
  for (const Analytic& k : cases) pairs.push_back(k.pair);
  const auto got = solve_on_device(pairs);
  double worst_gap = 0, worst_curv = 0;
  for (size_t k = 0; k < cases.size(); ++k) {
    const Analytic& e = cases[k];
    const Vec3 d = fluidize::normalized(e.pair.r);
    EXPECT_TRUE(got[k].converged) << e.name;
    EXPECT_NEAR(got[k].gap, e.gap, 1e-9 * e.gap) << e.name;
    EXPECT_NEAR(got[k].curvature_factor, e.curvature_factor, 1e-10 * e.curvature_factor) << e.name;
    EXPECT_LT(fluidize::norm(got[k].normal - d), 1e-12) << e.name;
    EXPECT_LT(fluidize::norm(got[k].point_i - e.point_i * d), 1e-12 * L) << e.name;
    EXPECT_LT(fluidize::norm(got[k].point_j - (e.point_i + e.gap) * d), 1e-12 * L) << e.name;
    worst_gap = std::max(worst_gap, std::abs(got[k].gap - e.gap) / e.gap);
    worst_curv = std::max(worst_curv, std::abs(got[k].curvature_factor - e.curvature_factor) / e.curvature_factor);
  }
  // The values docs/contact-algorithms.md quotes for a = 1, c = 2.
  EXPECT_NEAR(got[4].curvature_factor / L, 1.6, 1e-12);
  EXPECT_NEAR(got[5].curvature_factor / L, 0.7698, 5e-5);
  std::printf("[ analytic ] spheres, end to end, side by side, crossed, T along x/y/z: worst rel. gap %.2e, "
              "curvature factor %.2e\n", worst_gap, worst_curv);
}

// ---- (e) warm starts and the choice of cold start ----
TEST(SurfaceGap, WarmStartCutsIterations) {
  std::mt19937_64 rng(41);
  std::normal_distribution<double> gauss;
  std::vector<PairInput> first;
  for (const PairShape& shape : same_and_mixed_shapes())
    for (int k = 0; k < 40; ++k) first.push_back(random_pair(shape, log_uniform(1e-4, 5e-2, rng), rng));
  const auto before = solve_on_device(first);
  // Starts: the converged normal turned by 1e-5 and 1e-3 rad about random axes; along r (a cold
  // start without the Perram-Wertheim solve); one DEM step later (centres moved by ~1e-3 d,
  // orientations turned by 1e-3 rad), cold and warm from the old normal.
  const std::vector<double> turns = {1e-5, 1e-3};
  std::vector<std::vector<PairInput>> rotated(turns.size());
  std::vector<PairInput> cold_moved, warm_moved, along_r;
  for (size_t k = 0; k < first.size(); ++k) {
    for (size_t t = 0; t < turns.size(); ++t) {
      PairInput p = first[k];
      const Quat turn = fluidize::axis_angle(from_eigen(oracle::random_direction(rng)), turns[t]);
      p.warm_normal = fluidize::rotate(turn, before[k].normal);
      rotated[t].push_back(p);
    }
    PairInput p = first[k];
    p.warm_normal = fluidize::normalized(p.r);
    along_r.push_back(p);
    p = first[k];
    const double d = fluidize::norm(p.r);
    p.r += (1e-3 * d) * Vec3{gauss(rng), gauss(rng), gauss(rng)} / std::sqrt(3.0);
    p.qi = fluidize::axis_angle(from_eigen(oracle::random_direction(rng)), 1e-3) * p.qi;
    p.qj = fluidize::axis_angle(from_eigen(oracle::random_direction(rng)), 1e-3) * p.qj;
    p.warm_normal = {};
    cold_moved.push_back(p);
    p.warm_normal = before[k].normal;
    warm_moved.push_back(p);
  }
  const auto g_small = solve_on_device(rotated[0]), g_rot = solve_on_device(rotated[1]), g_r = solve_on_device(along_r),
             g_cold = solve_on_device(cold_moved), g_warm = solve_on_device(warm_moved);
  IterationStats s_cold0, s_pw, s_small, s_rot, s_r, s_cold, s_warm;
  for (size_t k = 0; k < first.size(); ++k) {
    const double L = fluidize::norm(first[k].r);
    for (const SurfaceGap* g : {&before[k], &g_small[k], &g_rot[k], &g_r[k], &g_cold[k], &g_warm[k]})
      EXPECT_TRUE(g->converged);
    // Every start reaches the same (unique) solution.
    EXPECT_NEAR(g_rot[k].gap, before[k].gap, 1e-12 * L);
    EXPECT_NEAR(g_r[k].gap, before[k].gap, 1e-12 * L);
    EXPECT_NEAR(g_warm[k].gap, g_cold[k].gap, 1e-12 * L);
    EXPECT_LT(fluidize::norm(g_warm[k].normal - g_cold[k].normal), 1e-9);
    EXPECT_EQ(g_rot[k].start_iterations, 0);
    EXPECT_GT(before[k].start_iterations, 0);
    s_cold0.add(before[k].iterations);
    s_pw.add(before[k].start_iterations);
    s_small.add(g_small[k].iterations);
    s_rot.add(g_rot[k].iterations);
    s_r.add(g_r[k].iterations);
    s_cold.add(g_cold[k].iterations);
    s_warm.add(g_warm[k].iterations);
  }
  std::printf("[ warm start ] %d pairs, Newton iterations mean/max: cold from the PW normal %.2f/%d (+ PW solve "
              "%.2f/%d), cold along r %.2f/%d; warm from the normal turned 1e-5 rad %.2f/%d, 1e-3 rad %.2f/%d; "
              "one DEM step later cold %.2f/%d, warm %.2f/%d\n",
              s_cold0.count, s_cold0.mean(), s_cold0.max, s_pw.mean(), s_pw.max, s_r.mean(), s_r.max, s_small.mean(),
              s_small.max, s_rot.mean(), s_rot.max, s_cold.mean(), s_cold.max, s_warm.mean(), s_warm.max);
  // The PW normal is already close: a warm start saves the PW solve and, from a nearby normal,
  // Newton steps too; against the plain cold start along r it saves half of them.
  EXPECT_LT(s_small.mean(), 0.8 * s_cold0.mean());
  EXPECT_LE(s_rot.mean(), s_cold0.mean() + 0.05);
  EXPECT_LE(s_warm.mean(), s_cold.mean() + 0.05);
  EXPECT_LT(s_warm.mean(), 0.6 * s_r.mean());
  EXPECT_LE(s_warm.max, s_r.max);
}

// ---- (f) swapping i and j, and q -> -q ----
TEST(SurfaceGap, SwapAndNegatedQuaternionInvariance) {
  std::mt19937_64 rng(43);
  std::vector<PairInput> base, swapped, negated;
  for (const PairShape& shape : same_and_mixed_shapes())
    for (int k = 0; k < 10; ++k) {
      const PairInput p = random_pair(shape, log_uniform(1e-4, 5e-2, rng), rng);
      base.push_back(p);
      swapped.push_back({-1.0 * p.r, p.qj, p.qi, p.semi_j, p.semi_i, {}});
      negated.push_back({p.r, {-p.qi.w, -p.qi.x, -p.qi.y, -p.qi.z}, {-p.qj.w, -p.qj.x, -p.qj.y, -p.qj.z}, p.semi_i,
                         p.semi_j, {}});
    }
  const auto g0 = solve_on_device(base), gs = solve_on_device(swapped), gn = solve_on_device(negated);
  double worst = 0;
  for (size_t k = 0; k < base.size(); ++k) {
    const double L = fluidize::norm(base[k].r);
    const double e = std::max({std::abs(gs[k].gap - g0[k].gap) / g0[k].gap, fluidize::norm(gs[k].normal + g0[k].normal),
                               fluidize::norm(gs[k].point_j + base[k].r - g0[k].point_i) / L,
                               std::abs(gs[k].curvature_factor - g0[k].curvature_factor) / g0[k].curvature_factor});
    EXPECT_LT(e, 1e-9) << "pair " << k;
    worst = std::max(worst, e);
    EXPECT_EQ(gn[k].gap, g0[k].gap);
  }
  std::printf("[ swap ] worst relative deviation %.2e\n", worst);
}

}  // namespace
