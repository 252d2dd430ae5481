// Van der Waals cohesion (kernels/laws/van_der_waals.hpp): the sphere limits of docs/model.md section 4 (seed eq. 8),
// the curvature factor in the analytic configurations of docs/contact-algorithms.md section 8,
// third law and moment balance, torques against finite differences of an oracle gap, the two
// cut-offs, the default h_max and the flat-wall form. Device functions run on TEST_EXECSPACE.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/shape.hpp"
#include "kernels/laws/van_der_waals.hpp"
#include "tests/device_map.hpp"
#include "tests/geometry_fixtures.hpp"
#include "tests/oracles/oracle_conversions.hpp"
#include "tests/test_harness.hpp"

namespace {

using fluidize::ContactGeometry;
using fluidize::Quat;
using fluidize::VanDerWaals;
using fluidize::VdwPairResult;
using fluidize::VdwWallResult;
using fluidize::Vec3;
namespace oracle = fluidize::oracle;

using fluidize::testing::map_on_device;

// ---- device entry points ----
struct LawInput {
  VanDerWaals law;
  double h, eta_chi_sigma;
  Vec3 semi_i, semi_j;
};
struct LawOutput {
  double force = 0, unshifted = 0, wall = 0;  // wall: eta_chi_sigma/2 taken as R_wall, semi_i as the particle
};
struct EvaluateLaw {
  KOKKOS_INLINE_FUNCTION LawOutput operator()(const LawInput& in) const {
    return {in.law.force_magnitude(in.h, in.eta_chi_sigma, in.semi_i, in.semi_j),
            in.law.unshifted_force(in.h, in.eta_chi_sigma, in.semi_i, in.semi_j),
            in.law.wall_force_magnitude(in.h, 0.5 * in.eta_chi_sigma, in.semi_i)};
  }
};
std::vector<LawOutput> law_on_device(const std::vector<LawInput>& in) { return map_on_device<LawOutput>(in, EvaluateLaw{}); }

struct PairInput {
  VanDerWaals law;
  Vec3 r;  // c_j - c_i
  Quat qi, qj;
  Vec3 semi_i, semi_j;
  Vec3 warm_normal;
};
struct PairOutput {
  VdwPairResult vdw;
  ContactGeometry contact;
};
// The caller's sequence in the solver: contact detection, then van der Waals with its result.
struct EvaluatePair {
  KOKKOS_INLINE_FUNCTION PairOutput operator()(const PairInput& p) const {
    const fluidize::EllipsoidFrame ei = fluidize::ellipsoid_frame(p.qi, p.semi_i);
    const fluidize::EllipsoidFrame ej = fluidize::ellipsoid_frame(p.qj, p.semi_j);
    PairOutput out;
    out.contact = fluidize::detect_contact(p.r, ei, ej, -1);
    out.vdw = fluidize::van_der_waals_pair(p.law, p.r, ei, p.semi_i, ej, p.semi_j, out.contact, p.warm_normal);
    return out;
  }
};
std::vector<PairOutput> pairs_on_device(const std::vector<PairInput>& in) {
  return map_on_device<PairOutput>(in, EvaluatePair{});
}

struct WallInput {
  VanDerWaals law;
  Vec3 centre;
  Quat q;
  Vec3 semi, plane_point, wall_normal;
};
struct EvaluateWall {
  KOKKOS_INLINE_FUNCTION VdwWallResult operator()(const WallInput& w) const {
    return fluidize::van_der_waals_wall(w.law, w.centre, fluidize::ellipsoid_frame(w.q, w.semi), w.semi, w.plane_point,
                                        w.wall_normal);
  }
};
std::vector<VdwWallResult> walls_on_device(const std::vector<WallInput>& in) {
  return map_on_device<VdwWallResult>(in, EvaluateWall{});
}

// ---- host references ----
constexpr double hamaker_default = 2.1e-21;
const VanDerWaals law_default{hamaker_default, 1e-9, 300e-9};

// Seed eq. 5 with eta chi sigma = 2 R1 R2/(R1 + R2) and Pi for two spheres, written out.
double spheres_unshifted(double A, double R1, double R2, double h) {
  return A * R1 * R2 / (6 * (R1 + R2) * h * h) * std::pow(R1 / (R1 + h / 2), 3) * std::pow(R2 / (R2 + h / 2), 3);
}
// Seed eq. 8, equal spheres.
double seed_eq8(double A, double R, double h) { return A / 12 * R / (h * h) * std::pow(R / (R + h / 2), 6); }
// Law with the h_min clamp and the h_max shift, from an unshifted function of h.
template <class F>
double clamped_shifted(const VanDerWaals& law, double h, F unshifted) {
  if (h >= law.h_max) return 0;
  return unshifted(std::max(h, law.h_min)) - unshifted(std::max(law.h_max, law.h_min));
}

using fluidize::oracle::to_eigen;
using fluidize::oracle::from_eigen;
using fluidize::oracle::to_quat;
using fluidize::oracle::oracle_ellipsoid;
Vec3 spheroid_axes(double d_p, double alpha) { return fluidize::make_spheroid(d_p, alpha, 1.0).semi_axes; }

using fluidize::testing::axis_frames;
using fluidize::testing::Frame3;
using fluidize::testing::quat_z_to;

// Random orientations; centre distance = tangency distance along a random direction + gap.
PairInput random_pair(const VanDerWaals& law, double d_p, double alpha_i, double alpha_j, double gap,
                      std::mt19937_64& rng) {
  PairInput p;
  p.law = law;
  p.qi = to_quat(oracle::random_quaternion(rng));
  p.qj = to_quat(oracle::random_quaternion(rng));
  p.semi_i = spheroid_axes(d_p, alpha_i);
  p.semi_j = spheroid_axes(d_p, alpha_j);
  const oracle::Vec dir = oracle::random_direction(rng);
  const double t0 = oracle::tangency_distance(oracle_ellipsoid(p.qi, p.semi_i).Q, oracle_ellipsoid(p.qj, p.semi_j).Q, dir);
  p.r = from_eigen((t0 + gap) * dir);
  return p;
}

double log_uniform(double lo, double hi, std::mt19937_64& rng) {
  return lo * std::pow(hi / lo, std::uniform_real_distribution<double>(0, 1)(rng));
}

// ---- (a) sphere limits ----
TEST(VanDerWaals, SphereLimitOfTheLaw) {
  const double R = 25e-6, R1 = 25e-6, R2 = 40e-6;
  const std::vector<double> gaps = {-5e-9, 0.0, 0.5e-9, 1e-9, 2e-9, 5e-9, 1e-8, 5e-8, 2e-7, 2.9e-7};
  std::vector<LawInput> in;
  for (double h : gaps) {
    in.push_back({law_default, h, R, {R, R, R}, {R, R, R}});
    in.push_back({law_default, h, 2 * R1 * R2 / (R1 + R2), {R1, R1, R1}, {R2, R2, R2}});
  }
  const auto got = law_on_device(in);
  double worst = 0, worst_eq8 = 0;
  for (size_t k = 0; k < gaps.size(); ++k) {
    const double h = gaps[k];
    const double equal = clamped_shifted(law_default, h, [&](double x) { return spheres_unshifted(hamaker_default, R, R, x); });
    const double eq8 = clamped_shifted(law_default, h, [&](double x) { return seed_eq8(hamaker_default, R, x); });
    const double unequal =
        clamped_shifted(law_default, h, [&](double x) { return spheres_unshifted(hamaker_default, R1, R2, x); });
    const double e = std::max(std::abs(got[2 * k].force - equal) / equal, std::abs(got[2 * k + 1].force - unequal) / unequal);
    const double e8 = std::abs(got[2 * k].force - eq8) / eq8;
    EXPECT_LT(e, 1e-13) << "h " << h;
    EXPECT_LT(e8, 1e-13) << "h " << h;
    // Unshifted: exactly -A R1 R2 /(6 (R1 + R2) h^2) Pi at h_eff = max(h, h_min).
    const double he = std::max(h, law_default.h_min);
    EXPECT_NEAR(got[2 * k + 1].unshifted, spheres_unshifted(hamaker_default, R1, R2, he),
                1e-14 * spheres_unshifted(hamaker_default, R1, R2, he));
    worst = std::max(worst, e);
    worst_eq8 = std::max(worst_eq8, e8);
  }
  std::printf("[ sphere law ] worst rel. error: R1 R2/(6 (R1+R2) h^2) Pi form %.2e, seed eq. 8 %.2e\n", worst, worst_eq8);
}

TEST(VanDerWaals, SpherePairsThroughTheFullPairEvaluation) {
  std::mt19937_64 rng(3);
  const double R = 25e-6, R1 = 25e-6, R2 = 40e-6;
  const std::vector<double> gaps = {1e-9, 3e-9, 1e-8, 1e-7, 2.5e-7};
  std::vector<PairInput> in;
  std::vector<std::array<double, 3>> expect;  // R1, R2, h (as the host sees |r| - R1 - R2)
  for (double h : gaps)
    for (int equal = 0; equal < 2; ++equal) {
      const double Ra = equal ? R : R1, Rb = equal ? R : R2;
      const Vec3 dir = from_eigen(oracle::random_direction(rng));
      PairInput p{law_default, (Ra + Rb + h) * dir, to_quat(oracle::random_quaternion(rng)),
                  to_quat(oracle::random_quaternion(rng)), {Ra, Ra, Ra}, {Rb, Rb, Rb}, {}};
      in.push_back(p);
      expect.push_back({Ra, Rb, fluidize::norm(p.r) - Ra - Rb});
    }
  const auto got = pairs_on_device(in);
  double worst = 0;
  for (size_t k = 0; k < in.size(); ++k) {
    const double Ra = expect[k][0], Rb = expect[k][1], h = expect[k][2];
    const VdwPairResult& v = got[k].vdw;
    ASSERT_FALSE(got[k].contact.touching);
    ASSERT_TRUE(v.active && v.converged);
    const double f = clamped_shifted(law_default, h, [&](double x) { return spheres_unshifted(hamaker_default, Ra, Rb, x); });
    const Vec3 n = fluidize::normalized(in[k].r);
    const double e = fluidize::norm(v.force_i - f * n) / f;  // attractive: +|f| n on i
    EXPECT_LT(e, 5e-10) << "h " << h;
    EXPECT_NEAR(v.gap, h, 1e-19);
    EXPECT_LT(fluidize::norm(v.torque_i), 1e-12 * f * Ra);
    EXPECT_LT(fluidize::norm(v.torque_j), 1e-12 * f * Rb);
    worst = std::max(worst, e);
  }
  std::printf("[ sphere pairs ] gaps 1 nm..250 nm: worst rel. error of the force vector %.2e\n", worst);
}

// ---- (b) curvature factor of the analytic configurations; zero torque where symmetric ----
TEST(VanDerWaals, AnalyticConfigurationsAndSymmetricTorques) {
  const double L = 25e-6, a = 1.0 * L, c = 2.0 * L, h = 2e-8;
  const Vec3 semi{a, a, c};
  struct Case {
    const char* name;
    PairInput pair;
    double eta_chi_sigma;
  };
  std::vector<Case> cases;
  const double det_T = (c / (a * a) + a / (c * c)) * (c / (a * a) + 1 / a);
  for (const Frame3& f : axis_frames()) {
    cases.push_back({"end to end", {law_default, (2 * c + h) * f.d, quat_z_to(f.d), quat_z_to(-1.0 * f.d), semi, semi, {}},
                     a * a / c});
    cases.push_back({"side by side parallel", {law_default, (2 * a + h) * f.d, quat_z_to(f.p), quat_z_to(f.p), semi, semi, {}},
                     c});
    cases.push_back({"crossed", {law_default, (2 * a + h) * f.d, quat_z_to(f.p), quat_z_to(f.q), semi, semi, {}},
                     2 * a * c * c / (a * a + c * c)});
    cases.push_back({"T-contact", {law_default, (c + a + h) * f.d, quat_z_to(f.d), quat_z_to(f.q), semi, semi, {}},
                     2 / std::sqrt(det_T)});
  }
  std::vector<PairInput> in;
  for (const Case& k : cases) in.push_back(k.pair);
  const auto got = pairs_on_device(in);
  double worst = 0, worst_torque = 0;
  for (size_t k = 0; k < cases.size(); ++k) {
    const VdwPairResult& v = got[k].vdw;
    const double hk = fluidize::norm(cases[k].pair.r) - (k % 4 == 0 ? 2 * c : k % 4 == 3 ? c + a : 2 * a);
    const double f = clamped_shifted(law_default, hk, [&](double x) {
      return hamaker_default / 12 * cases[k].eta_chi_sigma / (x * x) * std::pow(a / (a + x / 2), 4) * std::pow(c / (c + x / 2), 2);
    });
    const Vec3 n = fluidize::normalized(cases[k].pair.r);
    const double e = fluidize::norm(v.force_i - f * n) / f;
    const double t = std::max(fluidize::norm(v.torque_i), fluidize::norm(v.torque_j)) / (f * L);
    EXPECT_LT(e, 1e-9) << cases[k].name;
    EXPECT_LT(t, 1e-12) << cases[k].name;  // closest points on the line of centres: no lever
    worst = std::max(worst, e);
    worst_torque = std::max(worst_torque, t);
  }
  std::printf("[ analytic vdW ] end to end, side by side, crossed, T along x/y/z: worst rel. force error %.2e, "
              "|T|/(|F| L) %.2e\n", worst, worst_torque);
}

// ---- (c) third law, swap symmetry and moment balance ----
TEST(VanDerWaals, ThirdLawSwapAndMomentBalance) {
  std::mt19937_64 rng(5);
  const double d_p = 50e-6;
  std::vector<PairInput> base, swapped;
  for (double alpha : {0.25, 0.5, 1.0, 2.0, 3.5})
    for (int k = 0; k < 12; ++k) {
      const double alpha_j = k % 2 ? alpha : 1.5;
      const PairInput p = random_pair(law_default, d_p, alpha, alpha_j, log_uniform(1e-9, 2e-7, rng), rng);
      base.push_back(p);
      swapped.push_back({p.law, -1.0 * p.r, p.qj, p.qi, p.semi_j, p.semi_i, {}});
    }
  const auto g = pairs_on_device(base), s = pairs_on_device(swapped);
  double worst_swap = 0, worst_moment = 0;
  for (size_t k = 0; k < base.size(); ++k) {
    const VdwPairResult& a = g[k].vdw;
    const VdwPairResult& b = s[k].vdw;
    ASSERT_TRUE(a.active && b.active) << "pair " << k;
    const double F = fluidize::norm(a.force_i), L = fluidize::norm(base[k].r);
    // Swapping the labels: the force on (new) i is the force on (old) j, -F_i; torques exchange.
    const double e_swap = std::max({fluidize::norm(b.force_i + a.force_i) / F, fluidize::norm(b.torque_i - a.torque_j) / (F * L),
                                    fluidize::norm(b.torque_j - a.torque_i) / (F * L)});
    // Total moment about c_i vanishes: T_i + T_j + r x F_j = 0 with F_j = -F_i.
    const double e_moment = fluidize::norm(a.torque_i + a.torque_j - fluidize::cross(base[k].r, a.force_i)) / (F * L);
    EXPECT_LT(e_swap, 1e-10) << "pair " << k;
    EXPECT_LT(e_moment, 1e-13) << "pair " << k;  // = |P(x_j - x_i)| / d: the common normal's residual
    worst_swap = std::max(worst_swap, e_swap);
    worst_moment = std::max(worst_moment, e_moment);
  }
  std::printf("[ third law ] %zu pairs: worst swap deviation %.2e, moment balance %.2e (relative to |F| d)\n",
              base.size(), worst_swap, worst_moment);
}

// ---- (d) torques: -|f| dh/dtheta, and their sign for tilted pairs ----
// Oracle gap of the pair with i (or j) turned by angle about axis through its own centre.
double oracle_gap(const PairInput& p, int which, Vec3 axis, double angle, std::mt19937_64& rng) {
  const Quat turn = fluidize::axis_angle(axis, angle);
  const Quat qi = which == 0 ? turn * p.qi : p.qi, qj = which == 1 ? turn * p.qj : p.qj;
  return oracle::closest_points(oracle_ellipsoid(qi, p.semi_i), oracle_ellipsoid(qj, p.semi_j), to_eigen(p.r), rng).gap;
}

// The force acts along the common normal through the closest points, so its moment about c_i is
// T_i = x_i x (|f| n) = -|f| dh/dtheta_i: by the envelope theorem, turning i by dtheta about e moves
// its support plane by x_i.(e x n) and nothing else to first order. The torque therefore turns
// each particle so as to close the gap at fixed centres: it brings the part of the surface nearest
// to the partner closer. For a tilted face-to-face oblate pair, or a side-by-side prolate pair tilted
// in the plane of the centres, that is AWAY from face-to-face alignment (the rims/ends approach);
// the aligned states are equilibria of maximal gap. The preference of real adhesion for large
// contact curvature radii (larger eta chi sigma face to face) is a different, weaker effect:
// its torque -dU/d(eta chi sigma) d(eta chi sigma)/dtheta is O(h/R) of the one above at fixed
// centres, and the seed's central-force model does not contain it.
TEST(VanDerWaals, TorqueEqualsForceTimesGapDerivativeAndOpensTiltedPairs) {
  std::mt19937_64 rng(7);
  const double d_p = 50e-6, h = 3e-8, tilt = 0.05;
  std::vector<PairInput> in;
  std::vector<Vec3> tilt_axis;
  for (const Frame3& f : axis_frames()) {
    // Oblate face to face along d, j tilted about p.
    const Vec3 ob = spheroid_axes(d_p, 0.25);
    PairInput p{law_default, {}, quat_z_to(f.d), fluidize::axis_angle(f.p, tilt) * quat_z_to(f.d), ob, ob, {}};
    const oracle::Vec dir = to_eigen(f.d);
    p.r = from_eigen((oracle::tangency_distance(oracle_ellipsoid(p.qi, ob).Q, oracle_ellipsoid(p.qj, ob).Q, dir) + h) * dir);
    in.push_back(p);
    tilt_axis.push_back(f.p);
    // Prolate side by side (axes along p, centres along d), j tilted about q: one end towards i.
    const Vec3 pr = spheroid_axes(d_p, 2.0);
    p = {law_default, {}, quat_z_to(f.p), fluidize::axis_angle(f.q, tilt) * quat_z_to(f.p), pr, pr, {}};
    p.r = from_eigen((oracle::tangency_distance(oracle_ellipsoid(p.qi, pr).Q, oracle_ellipsoid(p.qj, pr).Q, dir) + h) * dir);
    in.push_back(p);
    tilt_axis.push_back(f.q);
  }
  for (int k = 0; k < 4; ++k) {
    in.push_back(random_pair(law_default, d_p, 0.5, 3.5, h, rng));
    tilt_axis.push_back({});
  }
  const auto got = pairs_on_device(in);
  const double dtheta = 1e-5;
  double worst = 0;
  for (size_t k = 0; k < in.size(); ++k) {
    const VdwPairResult& v = got[k].vdw;
    ASSERT_TRUE(v.active && !got[k].contact.touching);
    const double F = fluidize::norm(v.force_i), L = fluidize::norm(in[k].r);
    for (int which = 0; which < 2; ++which)
      for (const Vec3& e : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}) {
        const double dh = (oracle_gap(in[k], which, e, dtheta, rng) - oracle_gap(in[k], which, e, -dtheta, rng)) / (2 * dtheta);
        const double torque = fluidize::dot(which == 0 ? v.torque_i : v.torque_j, e);
        const double err = std::abs(torque + F * dh) / (F * L);
        EXPECT_LT(err, 1e-8) << "pair " << k << " particle " << which;
        worst = std::max(worst, err);
      }
    if (k < 6) {
      // Tilted pairs: the torque on j increases its tilt, the torque on i tilts i the other way.
      const double lever = F * L * tilt;
      EXPECT_GT(fluidize::dot(v.torque_j, tilt_axis[k]), 1e-3 * lever) << "pair " << k;
      EXPECT_LT(fluidize::dot(v.torque_i, tilt_axis[k]), -1e-3 * lever) << "pair " << k;
    }
  }
  std::printf("[ torque ] T = -|f| dh/dtheta: worst deviation %.2e of |F| d (finite differences of the oracle gap)\n", worst);
}

// ---- (e) continuity at h_min: from above, and across contact into the overlapping branch ----
TEST(VanDerWaals, ContinuousAtContact) {
  const double R = 25e-6, hm = law_default.h_min;
  std::vector<LawInput> in;
  for (double h : {hm * (1 + 1e-6), hm * (1 + 1e-12), hm, hm * (1 - 1e-12), 0.0, -1e-8})
    in.push_back({law_default, h, R, {R, R, R}, {R, R, R}});
  const auto law = law_on_device(in);
  const double f_min = law[2].force;
  // Approach from above: f(h_min (1 + e)) = f(h_min)(1 - 2e - 3e h_min/(2 R) ...) -> f(h_min).
  EXPECT_NEAR(law[0].force, f_min * (1 - 2e-6), 1e-9 * f_min);
  for (size_t k = 1; k < in.size(); ++k) EXPECT_NEAR(law[k].force, f_min, 1e-11 * f_min) << "h " << in[k].h;

  // The same pairs just separated (0.5 nm, below h_min: clamped) and just overlapping (0.5 nm):
  // the separated branch uses the exact gap geometry, the overlapping one the contact detection's
  // normal, point and Hertz radius; they agree up to O(delta/R).
  std::mt19937_64 rng(11);
  const double d_p = 50e-6, step = 0.5e-9;
  std::vector<PairInput> pairs;
  for (double alpha : {0.25, 0.5, 1.0, 2.0, 3.5})
    for (int k = 0; k < 6; ++k) {
      std::mt19937_64 twin = rng;  // same orientations and direction, distance differing by 2 step
      pairs.push_back(random_pair(law_default, d_p, alpha, alpha, step, rng));
      pairs.push_back(random_pair(law_default, d_p, alpha, alpha, -step, twin));
    }
  const auto got = pairs_on_device(pairs);
  double worst_f = 0, worst_t = 0;
  for (size_t k = 0; k < pairs.size(); k += 2) {
    const PairOutput& above = got[k];
    const PairOutput& below = got[k + 1];
    ASSERT_FALSE(above.contact.touching);
    ASSERT_TRUE(below.contact.touching);
    ASSERT_TRUE(above.vdw.active && below.vdw.active);
    EXPECT_GT(above.vdw.gap, 0);
    EXPECT_LT(below.vdw.gap, 0);
    const double F = fluidize::norm(above.vdw.force_i);
    const double ef = fluidize::norm(above.vdw.force_i - below.vdw.force_i) / F;
    const double et = std::max(fluidize::norm(above.vdw.torque_i - below.vdw.torque_i),
                               fluidize::norm(above.vdw.torque_j - below.vdw.torque_j)) / (F * d_p);
    EXPECT_LT(ef, 1e-3) << "pair " << k;
    EXPECT_LT(et, 1e-3) << "pair " << k;
    worst_f = std::max(worst_f, ef);
    worst_t = std::max(worst_t, et);
  }
  std::printf("[ h_min ] law continuous to round-off; separated (+0.5 nm) vs overlapping (-0.5 nm) branch: "
              "force %.2e, torque %.2e (relative)\n", worst_f, worst_t);
}

// ---- (f) the upper cut-off, and A_H = 0 ----
TEST(VanDerWaals, VanishesContinuouslyAtCutoffAndWithoutHamaker) {
  const double R = 25e-6, hc = law_default.h_max;
  const std::vector<double> eps = {1e-3, 1e-5, 1e-7};
  std::vector<LawInput> in;
  for (double e : eps) in.push_back({law_default, hc * (1 - e), R, {R, R, R}, {R, R, R}});
  for (double h : {hc, hc * (1 + 1e-12), 2 * hc, 1.0}) in.push_back({law_default, h, R, {R, R, R}, {R, R, R}});
  VanDerWaals no_vdw = law_default;
  no_vdw.hamaker = 0;
  for (double h : {-1e-9, 1e-9, 1e-8}) in.push_back({no_vdw, h, R, {R, R, R}, {R, R, R}});
  std::vector<double> grid;
  for (int k = 0; k <= 400; ++k) grid.push_back(law_default.h_min * std::pow(hc / law_default.h_min, k / 400.0) * (1 - 1e-9));
  for (double h : grid) in.push_back({law_default, h, R, {R, R, R}, {R, R, R}});
  const auto got = law_on_device(in);
  // Approach: f(h_max (1 - e)) = -f'(h_max) h_max e + O(e^2), f' of the unshifted law.
  const double slope = -(seed_eq8(hamaker_default, R, hc * (1 + 1e-6)) - seed_eq8(hamaker_default, R, hc * (1 - 1e-6))) /
                       (2e-6 * hc);
  for (size_t k = 0; k < eps.size(); ++k)
    EXPECT_NEAR(got[k].force, slope * hc * eps[k], 2 * eps[k] * slope * hc * eps[k]) << "eps " << eps[k];
  for (size_t k = eps.size(); k < eps.size() + 4; ++k) {
    EXPECT_EQ(got[k].force, 0.0);
    EXPECT_EQ(got[k].wall, 0.0);
  }
  for (size_t k = eps.size() + 4; k < eps.size() + 7; ++k) {
    EXPECT_EQ(got[k].force, 0.0);
    EXPECT_EQ(got[k].wall, 0.0);
  }
  // Monotone and attractive over the whole range.
  for (size_t k = eps.size() + 8; k < got.size(); ++k) {
    EXPECT_GT(got[k - 1].force, got[k].force);
    EXPECT_GT(got[k].force, 0);
  }
  // Pairs: beyond h_max nothing acts (Newton path and the bounding-sphere early exit), and no
  // Hamaker constant means no force even in contact.
  std::mt19937_64 rng(13);
  std::vector<PairInput> pairs = {random_pair(law_default, 50e-6, 2.0, 0.5, 1.5 * hc, rng),
                                  random_pair(law_default, 50e-6, 2.0, 0.5, 100e-6, rng)};
  PairInput p = random_pair(no_vdw, 50e-6, 2.0, 0.5, -1e-8, rng);
  pairs.push_back(p);
  p.law.hamaker = hamaker_default;
  pairs.push_back(p);
  const auto pg = pairs_on_device(pairs);
  for (int k = 0; k < 3; ++k) {
    EXPECT_FALSE(pg[k].vdw.active) << "pair " << k;
    EXPECT_EQ(fluidize::norm(pg[k].vdw.force_i), 0.0);
    EXPECT_EQ(fluidize::norm(pg[k].vdw.torque_i) + fluidize::norm(pg[k].vdw.torque_j), 0.0);
  }
  EXPECT_GT(pg[0].vdw.gap, hc);
  EXPECT_TRUE(pg[3].contact.touching && pg[3].vdw.active);
  std::printf("[ h_max ] f(h_max (1 - e)) / (-f'(h_max) h_max e) at e = 1e-3, 1e-5, 1e-7: %.6f %.6f %.6f\n",
              got[0].force / (slope * hc * eps[0]), got[1].force / (slope * hc * eps[1]), got[2].force / (slope * hc * eps[2]));
}

// The pair kernel keeps Pi_i Pi_j at h_max per pair of shapes: the force from it is the law's,
// unshifted(h) - unshifted(h_max), bit for bit (the build contracts no multiply-adds).
TEST(VanDerWaals, KeptCutoffFactorGivesTheSameBits) {
  const Vec3 prolate = fluidize::make_spheroid(50e-6, 2.5, 1349.5).semi_axes;
  const Vec3 oblate = fluidize::make_spheroid(65e-6, 0.5, 1349.5).semi_axes;
  const double kept = law_default.cutoff_factor(prolate, oblate);
  int compared = 0;
  for (double h = 0.3 * law_default.h_min; h < law_default.h_max; h *= 1.07)
    for (double ecs : {3e-6, 2.5e-5, 4e-4}) {
      const double direct = std::fmax(law_default.unshifted_force(h, ecs, prolate, oblate) -
                                          law_default.unshifted_force(law_default.h_max, ecs, prolate, oblate),
                                      0.0);
      const double got = law_default.force_magnitude(h, ecs, prolate, oblate, kept);
      EXPECT_EQ(std::memcmp(&direct, &got, sizeof got), 0) << "h " << h << " ecs " << ecs;
      ++compared;
    }
  EXPECT_GT(compared, 100);
}

// ---- (g) default h_max ----
TEST(VanDerWaals, DefaultCutoffMeetsTheWeightFraction) {
  const double rho = 1349.5, g = 9.81;
  struct Case {
    double A, d_p, fraction;
  };
  const std::vector<Case> cases = {{2.1e-21, 50e-6, 0.01}, {4.2e-21, 25e-6, 0.01}, {2.1e-21, 100e-6, 0.05},
                                   {1e-19, 50e-6, 0.01},   {2.1e-21, 1e-3, 0.01}};
  std::vector<LawInput> in;
  std::vector<double> target;
  for (const Case& c : cases) {
    const double R = c.d_p / 2, weight = rho * 4.0 / 3.0 * oracle::pi * R * R * R * g;
    const double h = fluidize::default_vdw_cutoff(c.A, R, weight, c.fraction, 1e-9);
    EXPECT_GT(h, 1e-9);
    in.push_back({{c.A, 1e-9, 1.0}, h, R, {R, R, R}, {R, R, R}});
    target.push_back(c.fraction * weight);
    std::printf("[ default h_max ] A %.1e J, d_p %.0f um, fraction %.2f: h_max = %.3e m\n", c.A, c.d_p * 1e6, c.fraction, h);
  }
  const auto got = law_on_device(in);
  double worst = 0;
  for (size_t k = 0; k < cases.size(); ++k) {
    const double e = std::abs(got[k].unshifted - target[k]) / target[k];
    EXPECT_LT(e, 1e-12) << "case " << k;
    worst = std::max(worst, e);
  }
  // Force below the fraction already at contact: h_min (no range); and no Hamaker constant.
  const double R = 5e-3, weight = rho * 4.0 / 3.0 * oracle::pi * R * R * R * g;
  EXPECT_EQ(fluidize::default_vdw_cutoff(2.1e-21, R, weight, 0.01, 1e-9), 1e-9);
  EXPECT_EQ(fluidize::default_vdw_cutoff(0.0, 25e-6, 1e-9, 0.01, 1e-9), 1e-9);
  EXPECT_THROW(fluidize::default_vdw_cutoff(2.1e-21, -1.0, 1e-9, 0.01, 1e-9), std::invalid_argument);
  EXPECT_THROW(fluidize::default_vdw_cutoff(2.1e-21, 25e-6, 1e-9, 0.0, 1e-9), std::invalid_argument);
  std::printf("[ default h_max ] worst rel. deviation of the force there from fraction * m g: %.2e\n", worst);
}

// ---- (h) flat walls ----
TEST(VanDerWaals, FlatWallSphereSpheroidsAndPairLimit) {
  const double R = 25e-6, h = 2e-8;
  const double d_p = 50e-6;
  const Vec3 pro = spheroid_axes(d_p, 2.0), obl = spheroid_axes(d_p, 0.25);
  struct Case {
    WallInput in;
    double wall_radius;
    Vec3 semi;
  };
  std::vector<Case> cases;
  const Vec3 e[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const Vec3 plane{0.3e-3, -0.2e-3, 0.1e-3};
  for (int k = 0; k < 3; ++k)
    for (double sign : {1.0, -1.0}) {
      const Vec3 n = sign * e[k], along = e[(k + 1) % 3];
      // Centre at distance (reach + h) from the plane, on its inner side.
      auto at = [&](double reach) { return plane + (reach + h) * n + 1e-5 * along; };
      cases.push_back({{law_default, at(R), {}, {R, R, R}, plane, n}, R, {R, R, R}});
      cases.push_back({{law_default, at(pro.z), quat_z_to(n), pro, plane, n}, pro.x * pro.x / pro.z, pro});    // tip down
      cases.push_back({{law_default, at(pro.x), quat_z_to(along), pro, plane, n}, pro.z, pro});              // lying
      cases.push_back({{law_default, at(obl.z), quat_z_to(n), obl, plane, n}, obl.x * obl.x / obl.z, obl});    // face down
    }
  std::vector<WallInput> in;
  for (const Case& c : cases) in.push_back(c.in);
  const auto got = walls_on_device(in);
  double worst = 0;
  for (size_t k = 0; k < cases.size(); ++k) {
    const Vec3 s = cases[k].semi;
    const double f = clamped_shifted(law_default, h, [&](double x) {
      return hamaker_default / 6 * cases[k].wall_radius / (x * x) * (s.x / (s.x + x / 2)) * (s.y / (s.y + x / 2)) *
             (s.z / (s.z + x / 2));
    });
    const double err = fluidize::norm(got[k].force + f * cases[k].in.wall_normal) / f;  // towards the wall
    EXPECT_LT(err, 1e-9) << "case " << k;
    EXPECT_NEAR(got[k].gap, h, 1e-9 * h) << "case " << k;
    EXPECT_LT(fluidize::norm(got[k].torque), 1e-12 * f * d_p) << "case " << k;
    worst = std::max(worst, err);
  }
  // A sphere: the sphere-plane -A R/(6 h^2) with (R/(R + h/2))^3; the exact Hamaker
  // sphere-half-space force has the square instead.
  const double exact_hamaker = hamaker_default * R / (6 * h * h) * std::pow(R / (R + h / 2), 2);
  const double shift = hamaker_default * R / (6 * law_default.h_max * law_default.h_max) *
                       std::pow(R / (R + law_default.h_max / 2), 3);
  EXPECT_NEAR((fluidize::norm(got[0].force) + shift) / exact_hamaker, R / (R + h / 2), 1e-12);

  // The wall is the limit of a partner sphere of growing radius: pair / wall -> 1 - R/R2 + O(h/R2).
  const double R2 = 1e4 * R;
  std::vector<PairInput> pair = {{law_default, (R + R2 + h) * Vec3{0, 0, 1}, {}, {}, {R, R, R}, {R2, R2, R2}, {}}};
  const auto pg = pairs_on_device(pair);
  const double ratio = fluidize::norm(pg[0].vdw.force_i) / fluidize::norm(got[0].force);
  EXPECT_NEAR(ratio, 1 - R / R2, 1e-6);

  // A tilted prolate below a wall at z = d_p/2: the torque is -|f| dh/dtheta here too (closed-form
  // wall gap), i.e. at a fixed centre it turns the long axis towards the wall normal.
  const Vec3 up{0, 0, 1};
  const Quat q = fluidize::axis_angle({0, 1, 0}, 1.2);
  auto reach_up = [&](Quat qq) { return std::sqrt(to_eigen(up).dot(oracle_ellipsoid(qq, pro).Q * to_eigen(up))); };
  const double plane_z = 0.5 * d_p;
  const std::vector<WallInput> tilted = {
      {law_default, {0, 0, plane_z - reach_up(q) - h}, q, pro, {0, 0, plane_z}, -1.0 * up}};
  auto wall_gap = [&](Quat qq) { return plane_z - tilted[0].centre.z - reach_up(qq); };
  const auto gt = walls_on_device(tilted);
  const double F = fluidize::norm(gt[0].force), dtheta = 1e-6;
  double worst_t = 0;
  for (const Vec3& axis : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}) {
    const double dh = ((wall_gap(fluidize::axis_angle(axis, dtheta) * q) - wall_gap(fluidize::axis_angle(axis, -dtheta) * q)) /
                       (2 * dtheta));
    const double e_t = std::abs(fluidize::dot(gt[0].torque, axis) + F * dh) / (F * d_p);
    EXPECT_LT(e_t, 1e-8);
    worst_t = std::max(worst_t, e_t);
  }
  EXPECT_TRUE(gt[0].active);
  std::printf("[ wall ] sphere/spheroids on walls along x/y/z: worst rel. force error %.2e; pair with R2 = 1e4 R "
              "/ wall = %.8f (expect %.8f); tilted torque vs -|f| dh/dtheta %.2e\n",
              worst, ratio, 1 - R / R2, worst_t);
}

}  // namespace
