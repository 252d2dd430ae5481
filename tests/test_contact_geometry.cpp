// Ellipsoid narrow phase (kernels/laws/contact_geometry.hpp) against brute-force oracles, analytic
// configurations (docs/contact-algorithms.md section 8) and invariances. The device functions run
// in a parallel_for on TEST_EXECSPACE; oracles run on the host.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "core/shape.hpp"
#include "kernels/laws/contact_geometry.hpp"
#include "kernels/laws/contact_geometry_lanes.hpp"
#include "kernels/laws/contact_normal.hpp"
#include "tests/device_map.hpp"
#include "tests/geometry_fixtures.hpp"
#include "tests/oracles/oracle_conversions.hpp"
#include "tests/test_harness.hpp"

namespace {

using fluidize::ContactGeometry;
using fluidize::EllipsoidFrame;
using fluidize::Mat3;
using fluidize::Quat;
using fluidize::Vec3;
namespace oracle = fluidize::oracle;

constexpr double rad_to_deg = 180.0 / oracle::pi;
const std::vector<double> aspect_ratios = {0.25, 0.5, 1.0, 2.0, 3.5};

using fluidize::testing::map_on_device;

struct PairInput {
  Vec3 r;  // c_j - c_i
  Quat qi, qj;
  Vec3 semi_i, semi_j;
  double warm_s = -1;
  double warm_s_j = -1;
};

struct DetectContact {
  KOKKOS_INLINE_FUNCTION ContactGeometry operator()(const PairInput& p) const {
    return fluidize::detect_contact(p.r, fluidize::ellipsoid_frame(p.qi, p.semi_i),
                                    fluidize::ellipsoid_frame(p.qj, p.semi_j), p.warm_s, p.warm_s_j);
  }
};

// The same, with the normal and overlap refined to the minimum translation.
struct DetectContactMinimumTranslation {
  KOKKOS_INLINE_FUNCTION ContactGeometry operator()(const PairInput& p) const {
    const EllipsoidFrame ei = fluidize::ellipsoid_frame(p.qi, p.semi_i);
    const EllipsoidFrame ej = fluidize::ellipsoid_frame(p.qj, p.semi_j);
    ContactGeometry c = fluidize::detect_contact(p.r, ei, ej, p.warm_s, p.warm_s_j);
    fluidize::refine_to_minimum_translation(c, p.r, ei.Q, ej.Q);
    return c;
  }
};

std::vector<ContactGeometry> detect_on_device(const std::vector<PairInput>& pairs) {
  return map_on_device<ContactGeometry>(pairs, DetectContact{});
}
std::vector<ContactGeometry> detect_minimum_translation_on_device(const std::vector<PairInput>& pairs) {
  return map_on_device<ContactGeometry>(pairs, DetectContactMinimumTranslation{});
}

// ---- host-side conversions and pair generation ----
using fluidize::oracle::to_eigen;
using fluidize::oracle::from_eigen;
using fluidize::oracle::to_quat;
using fluidize::oracle::oracle_ellipsoid;
double angle_deg(Vec3 a, Vec3 b) {
  return rad_to_deg * std::atan2(fluidize::norm(fluidize::cross(a, b)), fluidize::dot(a, b));
}

Vec3 spheroid_axes(double d_p, double alpha) { return fluidize::make_spheroid(d_p, alpha, 1.0).semi_axes; }

struct PairShape {
  double alpha_i, alpha_j, d_i, d_j;
  double mean_diameter() const { return 0.5 * (d_i + d_j); }
};

// Random orientations and direction; centre distance = tangency distance along that direction
// (PW oracle) + gap * mean diameter, so gap < 0 overlaps and gap > 0 separates.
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

std::vector<PairShape> same_and_mixed_shapes() {
  std::vector<PairShape> shapes;
  for (double a : aspect_ratios) shapes.push_back({a, a, 1.0, 1.0});
  shapes.push_back({0.25, 3.5, 1.0, 0.8});
  shapes.push_back({2.0, 0.5, 50e-6, 65e-6});  // physical size: nothing may depend on units
  return shapes;
}

// ---- (a) deepest points against dense surface sampling ----
TEST(ContactGeometry, DeepestPointsMatchSurfaceSamplingOracle) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> overlap(0.0001, 0.02);
  std::vector<PairInput> pairs;
  std::vector<double> size;
  for (const PairShape& shape : same_and_mixed_shapes())
    for (int k = 0; k < 24; ++k) {
      pairs.push_back(random_pair(shape, -overlap(rng), rng));
      size.push_back(shape.mean_diameter());
    }
  const auto got = detect_on_device(pairs);
  double worst = 0;
  for (size_t k = 0; k < pairs.size(); ++k) {
    const auto ei = oracle_ellipsoid(pairs[k].qi, pairs[k].semi_i);
    const auto ej = oracle_ellipsoid(pairs[k].qj, pairs[k].semi_j);
    const oracle::Vec r = to_eigen(pairs[k].r);
    const oracle::Vec Pi = oracle::deepest_point(ei, ej, r);
    const oracle::Vec Pj = oracle::deepest_point(ej, ei, -r) + r;
    ASSERT_TRUE(got[k].touching) << "pair " << k;
    EXPECT_FALSE(got[k].hit_iteration_cap) << "pair " << k;
    EXPECT_FALSE(got[k].deep_overlap) << "pair " << k;
    EXPECT_LT(got[k].s_i, got[k].s_j) << "pair " << k;
    const double err = std::max((to_eigen(got[k].deepest_i) - Pi).norm(), (to_eigen(got[k].deepest_j) - Pj).norm()) / size[k];
    EXPECT_LT(err, 1e-7) << "pair " << k;
    worst = std::max(worst, err);
  }
  std::printf("[ deepest points ] %zu pairs, worst |P - P_oracle| / d_p = %.2e\n", pairs.size(), worst);
}

// ---- (b) normal and overlap against the exact minimum translation ----
struct Bin {
  double max_depth, max_angle_deg, max_rel_error;
};
// Error bounds in two depth bins (units of d_p): below `small.max_depth`, and up to
// `large.max_depth`; the oblate pair (alpha 0.25 involved) has its own pair of bins.
struct Envelope {
  Bin small, large, small_oblate, large_oblate;
};

using Detector = std::vector<ContactGeometry> (*)(const std::vector<PairInput>&);
struct DetectorUnderTest {
  Detector detect;
  Envelope envelope;
  const char* label;
};

// One set of random overlapping pairs per shape pair and one oracle solve per pair (the costly
// part), checked against every detector.
void expect_within_envelopes_of_minimum_translation(const std::vector<DetectorUnderTest>& detectors) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> overlap(0.0002, 0.022);
  const double small_depth = detectors.front().envelope.small.max_depth;
  const double large_depth = detectors.front().envelope.large.max_depth;
  for (const PairShape& shape : same_and_mixed_shapes()) {
    const bool oblate = std::min(shape.alpha_i, shape.alpha_j) < 0.3;
    std::vector<PairInput> pairs;
    for (int k = 0; k < 100; ++k) pairs.push_back(random_pair(shape, -overlap(rng), rng));
    std::vector<oracle::Translation> exact;
    for (const PairInput& pair : pairs)
      exact.push_back(oracle::minimum_translation(oracle_ellipsoid(pair.qi, pair.semi_i).Q,
                                                  oracle_ellipsoid(pair.qj, pair.semi_j).Q, to_eigen(pair.r), rng));
    for (const DetectorUnderTest& d : detectors) {
      const Envelope& env = d.envelope;
      const auto got = d.detect(pairs);
      double worst_angle[2] = {0, 0}, worst_rel[2] = {0, 0};
      int count[2] = {0, 0};
      for (size_t k = 0; k < pairs.size(); ++k) {
        const double depth = exact[k].depth / shape.mean_diameter();
        ASSERT_GT(depth, 0);
        ASSERT_TRUE(got[k].touching) << d.label << " pair " << k;
        if (depth > large_depth) continue;
        const int b = depth < small_depth ? 0 : 1;
        const Bin& bin = b == 0 ? (oblate ? env.small_oblate : env.small) : (oblate ? env.large_oblate : env.large);
        const double angle = angle_deg(got[k].normal, from_eigen(exact[k].normal));
        const double rel = std::abs(got[k].overlap - exact[k].depth) / exact[k].depth;
        EXPECT_LT(angle, bin.max_angle_deg) << d.label << " alpha " << shape.alpha_i << " pair " << k << " depth/d_p " << depth;
        EXPECT_LT(rel, bin.max_rel_error) << d.label << " alpha " << shape.alpha_i << " pair " << k << " depth/d_p " << depth;
        worst_angle[b] = std::max(worst_angle[b], angle);
        worst_rel[b] = std::max(worst_rel[b], rel);
        ++count[b];
      }
      EXPECT_GT(count[0], 10);
      EXPECT_GT(count[1], 10);
      std::printf("[ %s vs exact ] alpha %.2f/%.2f: depth<0.5%% (n=%d) %.3g deg %.3g %%; 0.5-2%% (n=%d) %.3g deg %.3g %%\n",
                  d.label, shape.alpha_i, shape.alpha_j, count[0], worst_angle[0], 100 * worst_rel[0], count[1],
                  worst_angle[1], 100 * worst_rel[1]);
    }
  }
}

// GP's own deviation from the exact minimum translation (PW's normal deviates alike) grows with
// depth and asphericity. For alpha = 0.25 it exceeds the 0.5 deg / 0.7 % and 2 deg / 3 % of the
// notes: over 1500 pairs it reached 0.75 deg / 0.73 % below 0.5 % d_p and 3.0 deg / 3.1 % at
// 1.5-2 % d_p, so that shape gets its own envelope. contact.normal: minimum_translation removes
// that drift for every shape; what is left is the oracle's own tolerance.
TEST(ContactGeometry, NormalAndOverlapMatchMinimumTranslationOracle) {
  const Envelope gp{{0.005, 0.5, 0.007}, {0.02, 2.0, 0.03}, {0.005, 1.0, 0.01}, {0.02, 3.5, 0.036}};
  // Measured: 8.5e-4 deg and 1.1e-9 at worst (alpha 0.25, 1.5-2 % of d_p).
  const Bin tight_small{0.005, 3e-3, 1e-7}, tight_large{0.02, 3e-3, 1e-7};
  const Envelope refined{tight_small, tight_large, tight_small, tight_large};
  expect_within_envelopes_of_minimum_translation(
      {{detect_on_device, gp, "GP"}, {detect_minimum_translation_on_device, refined, "refined"}});
}

// ---- (c) analytic configurations, each along x, y and z ----
using fluidize::testing::axis_frames;
using fluidize::testing::Frame3;
using fluidize::testing::quat_z_to;

struct Expected {
  double overlap;
  double radius;
  double deepest_i, deepest_j;  // positions along d, relative to c_i
};

void expect_axial_contact(const ContactGeometry& c, const Frame3& f, const Expected& e, double scale, double tol,
                          const char* what) {
  ASSERT_TRUE(c.touching) << what;
  EXPECT_FALSE(c.deep_overlap) << what;
  EXPECT_FALSE(c.hit_iteration_cap) << what;
  EXPECT_NEAR(c.overlap, e.overlap, tol * scale) << what;
  EXPECT_NEAR(c.radius, e.radius, tol * e.radius) << what;
  EXPECT_LT(fluidize::norm(c.normal - f.d), tol) << what;
  EXPECT_LT(fluidize::norm(c.deepest_i - e.deepest_i * f.d), tol * scale) << what;
  EXPECT_LT(fluidize::norm(c.deepest_j - e.deepest_j * f.d), tol * scale) << what;
  EXPECT_LT(fluidize::norm(c.point - 0.5 * (e.deepest_i + e.deepest_j) * f.d), tol * scale) << what;
}

TEST(ContactGeometry, SpheresOfDifferentRadii) {
  const double L = 25e-6, R1 = 1.0 * L, R2 = 2.5 * L, d = 3.4 * L;
  std::vector<PairInput> pairs;
  std::vector<Frame3> frames = axis_frames();
  frames.push_back({fluidize::normalized(Vec3{1, -2, 0.5}), {}, {}});
  std::mt19937_64 rng(3);
  for (const Frame3& f : frames)
    pairs.push_back({d * f.d, to_quat(oracle::random_quaternion(rng)), to_quat(oracle::random_quaternion(rng)),
                     {R1, R1, R1}, {R2, R2, R2}});
  const auto got = detect_on_device(pairs);
  for (size_t k = 0; k < frames.size(); ++k)
    expect_axial_contact(got[k], frames[k], {R1 + R2 - d, R1 * R2 / (R1 + R2), R1, d - R2}, L, 1e-12, "spheres");
}

TEST(ContactGeometry, ProlateEndToEndSideBySideCrossedAndT) {
  const double L = 25e-6, a = 1.0 * L, c = 2.0 * L, delta = 0.01 * L;
  const Vec3 semi{a, a, c};
  std::vector<PairInput> pairs;
  std::vector<Expected> expected;
  std::vector<const char*> names;
  for (const Frame3& f : axis_frames()) {
    pairs.push_back({(2 * c - delta) * f.d, quat_z_to(f.d), quat_z_to(-1.0 * f.d), semi, semi});
    expected.push_back({delta, a * a / (2 * c), c, c - delta});
    names.push_back("end-to-end coaxial");
    pairs.push_back({(2 * a - delta) * f.d, quat_z_to(f.p), quat_z_to(f.p), semi, semi});
    expected.push_back({delta, c / 2, a, a - delta});  // det K = (2a/c^2)(2/a)
    names.push_back("side by side parallel");
    pairs.push_back({(2 * a - delta) * f.d, quat_z_to(f.p), quat_z_to(f.q), semi, semi});
    expected.push_back({delta, a * c * c / (a * a + c * c), a, a - delta});
    names.push_back("crossed");
    const double det_T = (c / (a * a) + a / (c * c)) * (c / (a * a) + 1 / a);  // tip c/a^2 on 1/M, 1/N
    pairs.push_back({(c + a - delta) * f.d, quat_z_to(f.d), quat_z_to(f.q), semi, semi});
    expected.push_back({delta, 1 / std::sqrt(det_T), c, c - delta});
    names.push_back("T-contact");
  }
  const auto got = detect_on_device(pairs);
  for (size_t k = 0; k < pairs.size(); ++k)
    expect_axial_contact(got[k], axis_frames()[k / 4], expected[k], L, 1e-10, names[k]);
  // The notes quote the van der Waals factor 2 R* = 1.6 (crossed) and 0.7698 (T) for a = 1, c = 2.
  EXPECT_NEAR(2 * got[2].radius / L, 1.6, 1e-10);
  EXPECT_NEAR(2 * got[3].radius / L, 0.7698, 5e-5);
}

TEST(ContactGeometry, OblateFaceToFaceAndTilt) {
  const double L = 25e-6, a = L, c = 0.25 * L, delta = 0.002 * L, tilt = 1e-3;
  const double tilt_delta = 1e-5 * L;  // GP's level sets of F_j are not the osculating spheres: O(delta/c)
  const Vec3 semi{a, a, c};
  const double pole_radius = a * a / c;
  std::vector<PairInput> pairs;
  for (const Frame3& f : axis_frames()) {
    pairs.push_back({(2 * c - delta) * f.d, quat_z_to(f.d), quat_z_to(f.d), semi, semi});
    pairs.push_back({(2 * c - tilt_delta) * f.d, quat_z_to(f.d), fluidize::axis_angle(f.p, tilt) * quat_z_to(f.d), semi, semi});
  }
  const auto got = detect_on_device(pairs);
  for (size_t k = 0; k < 3; ++k) {
    const Frame3 f = axis_frames()[k];
    expect_axial_contact(got[2 * k], f, {delta, pole_radius / 2, c, c - delta}, L, 1e-10, "oblate face to face");
    // Tilting j by epsilon about p: near the poles both surfaces are their osculating spheres
    // (radius rho = a^2/c, centres (c - rho) d and r + (rho - c) u_j), whose GP contact point is the
    // centres' midpoint: lateral shift (rho - c) sin(epsilon)/2 = 1.875 a epsilon, and whose normal
    // is the line of those centres. The level sets of F_j that GP minimises are scaled copies of j
    // about c_j, whose osculating centres shift by O(delta/c): keep delta tiny here.
    const ContactGeometry& t = got[2 * k + 1];
    ASSERT_TRUE(t.touching);
    const Vec3 lateral = t.point - fluidize::dot(t.point, f.d) * f.d;
    const double expected_shift = 0.5 * (pole_radius - c) * std::sin(tilt);
    const double expected_angle = std::atan2((pole_radius - c) * std::sin(tilt),
                                             (2 * c - tilt_delta) + (pole_radius - c) * (1 + std::cos(tilt)));
    EXPECT_NEAR(fluidize::norm(lateral), expected_shift, 1e-3 * expected_shift);
    EXPECT_NEAR(angle_deg(t.normal, f.d), expected_angle * rad_to_deg, 1e-3 * expected_angle * rad_to_deg);
    EXPECT_NEAR(t.radius, pole_radius / 2, 1e-3 * pole_radius);
  }
}

// ---- (d) invariances ----
Vec3 rotate_eigen(const oracle::Mat& R, Vec3 v) { return from_eigen(R * to_eigen(v)); }

TEST(ContactGeometry, SwapNegatedQuaternionAndRigidMotionInvariance) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> overlap(0.0001, 0.02);
  const Quat rot = to_quat(oracle::random_quaternion(rng));
  const oracle::Mat R = oracle::make_ellipsoid(rot.w, rot.x, rot.y, rot.z, oracle::Vec(1, 1, 1)).R;
  const Vec3 shift{3.7e-3, -1.2e-3, 0.9e-3};
  std::vector<PairInput> base;
  for (const PairShape& shape : same_and_mixed_shapes())
    for (int k = 0; k < 20; ++k) base.push_back(random_pair(shape, -overlap(rng), rng));
  std::vector<PairInput> swapped, negated, moved;
  for (const PairInput& p : base) {
    swapped.push_back({-1.0 * p.r, p.qj, p.qi, p.semi_j, p.semi_i});
    negated.push_back({p.r, {-p.qi.w, -p.qi.x, -p.qi.y, -p.qi.z}, {-p.qj.w, -p.qj.x, -p.qj.y, -p.qj.z}, p.semi_i, p.semi_j});
    // Rotate the pair about the origin and translate it; r is then formed from the moved centres.
    const Vec3 ci = shift + rotate_eigen(R, Vec3{1e-4, 2e-4, -3e-4});
    const Vec3 cj = shift + rotate_eigen(R, Vec3{1e-4, 2e-4, -3e-4} + p.r);
    moved.push_back({cj - ci, rot * p.qi, rot * p.qj, p.semi_i, p.semi_j});
  }
  const auto g0 = detect_on_device(base), gs = detect_on_device(swapped), gn = detect_on_device(negated),
             gm = detect_on_device(moved);
  double worst_swap = 0, worst_move = 0;
  for (size_t k = 0; k < base.size(); ++k) {
    const double L = fluidize::norm(base[k].r);
    ASSERT_TRUE(g0[k].touching && gs[k].touching && gm[k].touching);
    // Swap: n flips, delta and the contact point (as a position) stay; P_i <-> P_j.
    const double e_swap = std::max({fluidize::norm(gs[k].normal + g0[k].normal), std::abs(gs[k].overlap - g0[k].overlap) / g0[k].overlap,
                                    fluidize::norm(gs[k].point + base[k].r - g0[k].point) / L,
                                    fluidize::norm(gs[k].deepest_j + base[k].r - g0[k].deepest_i) / L,
                                    std::abs(gs[k].radius - g0[k].radius) / g0[k].radius});
    EXPECT_LT(e_swap, 1e-9) << "pair " << k;
    worst_swap = std::max(worst_swap, e_swap);
    // q -> -q is the same rotation: identical results.
    EXPECT_EQ(gn[k].overlap, g0[k].overlap);
    EXPECT_EQ(gn[k].iterations, g0[k].iterations);
    // Rigid motion: vectors rotate, scalars stay.
    const double e_move = std::max({fluidize::norm(gm[k].normal - rotate_eigen(R, g0[k].normal)),
                                    std::abs(gm[k].overlap - g0[k].overlap) / g0[k].overlap,
                                    fluidize::norm(gm[k].point - rotate_eigen(R, g0[k].point)) / L,
                                    std::abs(gm[k].radius - g0[k].radius) / g0[k].radius});
    EXPECT_LT(e_move, 1e-8) << "pair " << k;
    worst_move = std::max(worst_move, e_move);
  }
  std::printf("[ invariance ] worst relative deviation: swap %.2e, rigid motion %.2e\n", worst_swap, worst_move);
}

// ---- (e) separation sign and the cost of separated pairs; warm starts ----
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

TEST(ContactGeometry, SeparatedPairsReportNoContactAndExitEarly) {
  std::mt19937_64 rng(5);
  const std::vector<double> gaps = {1e-7, 1e-5, 1e-3, 1e-2, 0.1, 0.3};
  std::vector<PairInput> pairs;
  std::vector<double> gap_of;
  for (const PairShape& shape : same_and_mixed_shapes())
    for (double gap : gaps)
      for (int sign : {-1, 1})
        for (int k = 0; k < 10; ++k) {
          pairs.push_back(random_pair(shape, sign * gap, rng));
          gap_of.push_back(sign * gap);
        }
  const auto got = detect_on_device(pairs);
  IterationStats near_tangent, candidates, touching;
  for (size_t k = 0; k < pairs.size(); ++k) {
    const auto ei = oracle_ellipsoid(pairs[k].qi, pairs[k].semi_i);
    const auto ej = oracle_ellipsoid(pairs[k].qj, pairs[k].semi_j);
    const bool separated = oracle::pw_contact_function(ei.Q, ej.Q, to_eigen(pairs[k].r)) > 1;
    ASSERT_EQ(separated, gap_of[k] > 0) << "oracle sign, pair " << k;
    EXPECT_EQ(got[k].touching, !separated) << "pair " << k << " gap " << gap_of[k];
    EXPECT_FALSE(got[k].hit_iteration_cap);
    if (!separated)
      touching.add(got[k].iterations);
    else if (gap_of[k] >= 1e-2)
      candidates.add(got[k].iterations);
    else
      near_tangent.add(got[k].iterations);
  }
  std::printf("[ separated ] gap >= 1%% d_p: mean %.2f max %d iterations; gap < 1%%: mean %.2f max %d; touching: mean %.2f max %d\n",
              candidates.mean(), candidates.max, near_tangent.mean(), near_tangent.max, touching.mean(), touching.max);
  EXPECT_LE(candidates.mean(), 2.0);
  EXPECT_LE(near_tangent.max, 12);
}

TEST(ContactGeometry, WarmStartCutsIterations) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> overlap(0.0001, 0.02);
  std::normal_distribution<double> gauss;
  std::vector<PairInput> first;
  for (const PairShape& shape : same_and_mixed_shapes())
    for (int k = 0; k < 40; ++k) first.push_back(random_pair(shape, -overlap(rng), rng));
  const auto before = detect_on_device(first);
  // One DEM step later: centres moved by ~1e-3 d_p, orientations turned by ~1e-3 rad.
  std::vector<PairInput> cold, warm;
  for (size_t k = 0; k < first.size(); ++k) {
    PairInput p = first[k];
    const double d = fluidize::norm(p.r);
    p.r += (1e-3 * d) * Vec3{gauss(rng), gauss(rng), gauss(rng)} / std::sqrt(3.0);
    p.qi = fluidize::axis_angle(from_eigen(oracle::random_direction(rng)), 1e-3) * p.qi;
    p.qj = fluidize::axis_angle(from_eigen(oracle::random_direction(rng)), 1e-3) * p.qj;
    cold.push_back(p);
    p.warm_s = before[k].s_i;
    p.warm_s_j = before[k].s_j;
    warm.push_back(p);
  }
  const auto gc = detect_on_device(cold), gw = detect_on_device(warm);
  IterationStats sc, sw;
  for (size_t k = 0; k < first.size(); ++k) {
    ASSERT_EQ(gc[k].touching, gw[k].touching);
    if (!gc[k].touching) continue;
    sc.add(gc[k].iterations);
    sw.add(gw[k].iterations);
    const double L = fluidize::norm(cold[k].r);
    EXPECT_LT(fluidize::norm(gc[k].point - gw[k].point), 1e-10 * L);
    EXPECT_NEAR(gc[k].overlap, gw[k].overlap, 1e-10 * L);
  }
  std::printf("[ warm start ] %d contacts: cold mean %.2f max %d, warm mean %.2f max %d iterations (both roots)\n",
              sc.count, sc.mean(), sc.max, sw.mean(), sw.max);
  EXPECT_GT(sc.count, 200);
  EXPECT_LT(sw.mean(), 0.9 * sc.mean());
}

// ---- deep overlap: a centre inside the other ellipsoid ----
TEST(ContactGeometry, DeepOverlapIsFlaggedAndBounded) {
  std::mt19937_64 rng(13);
  const double R1 = 1.0, R2 = 0.5, d = 0.2;
  std::vector<PairInput> pairs = {{d * fluidize::normalized(Vec3{1, 2, 3}), {}, {}, {R1, R1, R1}, {R2, R2, R2}}};
  for (double alpha : aspect_ratios)
    for (int k = 0; k < 10; ++k) {
      PairInput p = random_pair({alpha, alpha, 1.0, 1.0}, 0, rng);
      p.r = 0.1 * p.r;  // centre of j now well inside i
      pairs.push_back(p);
    }
  const auto got = detect_on_device(pairs);
  // Spheres: the clamped geometry is exact.
  EXPECT_TRUE(got[0].deep_overlap);
  EXPECT_NEAR(got[0].overlap, R1 + R2 - d, 1e-14);
  EXPECT_LT(fluidize::norm(got[0].normal - fluidize::normalized(pairs[0].r)), 1e-14);
  EXPECT_NEAR(got[0].radius, R1 * R2 / (R1 + R2), 1e-14);
  for (size_t k = 1; k < pairs.size(); ++k) {
    const auto ei = oracle_ellipsoid(pairs[k].qi, pairs[k].semi_i);
    const auto ej = oracle_ellipsoid(pairs[k].qj, pairs[k].semi_j);
    const auto exact = oracle::minimum_translation(ei.Q, ej.Q, to_eigen(pairs[k].r), rng);
    EXPECT_TRUE(got[k].touching && got[k].deep_overlap);
    EXPECT_NEAR(fluidize::norm(got[k].normal), 1.0, 1e-14);
    // A separating-axis depth along any normal bounds the minimum translation from above.
    EXPECT_GE(got[k].overlap, exact.depth * (1 - 1e-12));
    EXPECT_TRUE(std::isfinite(got[k].radius) && got[k].radius > 0);
  }
}

// ---- the lock-step solve of several pairs (host SIMD lanes) ----
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(Vec3 a, Vec3 b) { return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z); }
::testing::AssertionResult same_geometry(const ContactGeometry& a, const ContactGeometry& b) {
  const bool same = a.touching == b.touching && a.hit_iteration_cap == b.hit_iteration_cap &&
                    a.deep_overlap == b.deep_overlap && a.iterations == b.iterations && same_bits(a.overlap, b.overlap) &&
                    same_bits(a.normal, b.normal) && same_bits(a.point, b.point) && same_bits(a.deepest_i, b.deepest_i) &&
                    same_bits(a.deepest_j, b.deepest_j) && same_bits(a.s_i, b.s_i) && same_bits(a.s_j, b.s_j) &&
                    same_bits(a.radius, b.radius);
  if (same) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "lanes: touching " << a.touching << " iterations " << a.iterations
                                       << " s_i " << a.s_i << " s_j " << a.s_j << " overlap " << a.overlap
                                       << "; scalar: touching " << b.touching << " iterations " << b.iterations
                                       << " s_i " << b.s_i << " s_j " << b.s_j << " overlap " << b.overlap;
}

// Each lane must be the scalar solve bit for bit, whatever shares its register: touching pairs
// cold and warm-started, separated ones, near-tangent ones and deep overlaps, in groups of every
// size up to the width, so a lane that converges, separates or hits the deep path early must
// not disturb the others.
TEST(ContactGeometry, LockStepLanesEqualTheScalarSolveBitwise) {
#if FLUIDIZE_HOST_LANES
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> overlap(1e-5, 0.03), gap(1e-6, 0.05), tangent(-1e-9, 1e-9);
  std::vector<PairInput> pairs;
  for (const PairShape& shape : same_and_mixed_shapes())
    for (int k = 0; k < 40; ++k) {
      pairs.push_back(random_pair(shape, -overlap(rng), rng));
      pairs.push_back(random_pair(shape, gap(rng), rng));
      if (k % 4 == 0) pairs.push_back(random_pair(shape, tangent(rng), rng));
      if (k % 10 == 0) {
        PairInput deep = random_pair(shape, 0, rng);
        deep.r = 0.1 * deep.r;
        pairs.push_back(deep);
      }
    }
  std::shuffle(pairs.begin(), pairs.end(), rng);
  // Half the pairs warm-started from their own solve one small move earlier.
  std::vector<EllipsoidFrame> fi, fj;
  for (size_t k = 0; k < pairs.size(); ++k) {
    PairInput& p = pairs[k];
    fi.push_back(fluidize::ellipsoid_frame(p.qi, p.semi_i));
    fj.push_back(fluidize::ellipsoid_frame(p.qj, p.semi_j));
    if (k % 2) continue;
    const ContactGeometry before = fluidize::detect_contact(p.r, fi.back(), fj.back(), -1, -1);
    p.warm_s = before.s_i;
    p.warm_s_j = before.touching ? before.s_j : -1;
    p.r += 1e-4 * fluidize::norm(p.r) * from_eigen(oracle::random_direction(rng));
  }
  int touching = 0, deep = 0, compared = 0;
  for (int group = 1; group <= fluidize::lanes::width; ++group)
    for (size_t first = 0; first + group <= pairs.size(); first += group) {
      Vec3 r[fluidize::lanes::width];
      double warm_s[fluidize::lanes::width], warm_s_j[fluidize::lanes::width];
      fluidize::lanes::Symmetric Ai, Aj;
      for (int k = 0; k < fluidize::lanes::width; ++k) {
        const size_t from = first + (k < group ? k : 0);
        const PairInput& p = pairs[from];
        r[k] = p.r, warm_s[k] = p.warm_s, warm_s_j[k] = p.warm_s_j;
        fluidize::lanes::set_lane(Ai, k, fi[from].A);
        fluidize::lanes::set_lane(Aj, k, fj[from].A);
      }
      ContactGeometry got[fluidize::lanes::width];
      const int deep_lanes = fluidize::detect_contacts(group, fluidize::load_lanes(r, group), Ai, Aj,
                                                       fluidize::load_lanes(warm_s, group),
                                                       fluidize::load_lanes(warm_s_j, group), got);
      for (int k = 0; k < group; ++k) {
        const ContactGeometry want = fluidize::detect_contact(r[k], fi[first + k], fj[first + k], warm_s[k], warm_s_j[k]);
        ASSERT_EQ((deep_lanes >> k) & 1, want.deep_overlap ? 1 : 0) << "pair " << first + k;
        if (want.deep_overlap) {
          ++deep;
          continue;
        }
        ASSERT_TRUE(same_geometry(got[k], want)) << "pair " << first + k << " in a group of " << group;
        touching += want.touching;
        ++compared;
      }
    }
  std::printf("[ lanes ] width %d: %d solves compared bitwise, %d touching, %d deep\n", fluidize::lanes::width,
              compared, touching, deep);
  EXPECT_GT(touching, compared / 3);
  EXPECT_LT(touching, compared * 3 / 4);
  EXPECT_GT(deep, 0);
#else
  GTEST_SKIP() << "no host SIMD lanes in this build";
#endif
}

// ---- curvature tensor against the implicit-surface formulas ----
struct CurvatureInput {
  Quat q;
  Vec3 semi, x, n;
};
struct CurvatureOutput {
  Mat3 W;
  double det = 0;
};
struct EvaluateCurvature {
  KOKKOS_INLINE_FUNCTION CurvatureOutput operator()(const CurvatureInput& in) const {
    const EllipsoidFrame e = fluidize::ellipsoid_frame(in.q, in.semi);
    CurvatureOutput out;
    out.W = fluidize::surface_curvature_tensor(e.A, in.x, in.n);
    out.det = fluidize::gap_hessian_determinant(out.W, Mat3{}, in.n);
    return out;
  }
};

TEST(Curvature, TensorGivesGaussianAndMeanCurvature) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> axis(0.3, 2.0), angle(0, oracle::pi);
  std::vector<CurvatureInput> inputs;
  std::vector<oracle::Vec> body_points;
  for (int k = 0; k < 400; ++k) {
    const Vec3 semi{axis(rng), axis(rng), axis(rng)};
    const Quat q = to_quat(oracle::random_quaternion(rng));
    const auto e = oracle_ellipsoid(q, semi);
    const oracle::Vec x = oracle::surface_point(e, angle(rng), 2 * angle(rng));
    inputs.push_back({q, semi, from_eigen(x), from_eigen((e.A * x).normalized())});
    body_points.push_back(e.R.transpose() * x);
  }
  const auto got = map_on_device<CurvatureOutput>(inputs, EvaluateCurvature{});
  double worst = 0;
  for (size_t k = 0; k < inputs.size(); ++k) {
    const oracle::Vec semi = to_eigen(inputs[k].semi);
    const double K = oracle::gaussian_curvature(semi, body_points[k]);
    const double H = oracle::mean_curvature(semi, body_points[k]);
    const double trace = got[k].W(0, 0) + got[k].W(1, 1) + got[k].W(2, 2);
    const double e = std::max(std::abs(got[k].det - K) / K, std::abs(0.5 * trace - H) / H);
    EXPECT_LT(e, 1e-12) << "point " << k;
    worst = std::max(worst, e);
  }
  std::printf("[ curvature ] worst relative error of det K and H: %.2e\n", worst);
}

}  // namespace
