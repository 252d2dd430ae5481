// The tables behind `fluidize vdw` (apps/vdw_figures.hpp), against closed forms: the sphere limit
// of seed eq. 8 and its potential integrated by partial fractions; the curvature factors of the
// coaxial and the side-by-side placements (docs/contact-algorithms.md section 8, rows 2 and 3);
// force over weight falling as 1/d_p^2; the ordering of the contact modes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "apps/vdw_figures.hpp"
#include "core/constants.hpp"
#include "tests/test_harness.hpp"

namespace {

using fluidize::pi;

using fluidize::ContactMode;
using fluidize::ForceWeightRow;
using fluidize::PotentialRow;
using fluidize::VdwFigureSettings;


double relative(double got, double expected) { return std::abs(got - expected) / std::abs(expected); }

struct Axes {
  double r_e, r_p;
};
Axes spheroid(double d_p, double alpha) { return {0.5 * d_p * std::pow(alpha, -1.0 / 3), 0.5 * d_p * std::pow(alpha, 2.0 / 3)}; }

// Seed eq. 7 for two equal spheroids with a given eta chi sigma.
double eq7(double A, double eta_chi_sigma, Axes a, double h) {
  return A / 12 * eta_chi_sigma / (h * h) * std::pow(a.r_e / (a.r_e + h / 2), 4) * std::pow(a.r_p / (a.r_p + h / 2), 2);
}

// The placements: coaxial gives the pole radii a^2/c on both sides, eta chi sigma = r_e^2 / r_p;
// side by side with parallel axes gives M = c^2/a and N = a at both rims, eta chi sigma = r_p.
double expected_eta_chi_sigma(const std::string& mode, double alpha, Axes a) {
  const bool coaxial = (alpha < 1) == (mode == "face_to_face");
  return coaxial ? a.r_e * a.r_e / a.r_p : a.r_p;
}

TEST(VdwFigures, ForceOverWeightIsSeedEq8ForSpheresAndTheAnalyticFactorsOtherwise) {
  const VdwFigureSettings s;
  const std::vector<ForceWeightRow> rows = fluidize::force_weight_table(s);
  ASSERT_EQ(rows.size(), std::size_t(9 * s.size_points));  // 4 shapes x 2 modes + the sphere
  double worst_sphere = 0, worst_factor = 0, worst_force = 0, worst_gap = 0;
  int spheres = 0;
  for (const ForceWeightRow& r : rows) {
    const double R = 0.5 * r.d_p, h = r.h;
    const double weight = s.density * pi / 6 * r.d_p * r.d_p * r.d_p * s.gravity;
    EXPECT_LT(relative(r.weight, weight), 1e-14);
    if (r.mode == "sphere") {
      ++spheres;
      const double seed_eq8 = s.hamaker / 12 * R / (h * h) * std::pow(R / (R + h / 2), 6);
      worst_sphere = std::max(worst_sphere, relative(r.ratio, seed_eq8 / weight));
      continue;
    }
    const Axes a = spheroid(r.d_p, r.aspect_ratio);
    const double factor = expected_eta_chi_sigma(r.mode, r.aspect_ratio, a);
    worst_factor = std::max(worst_factor, relative(r.eta_chi_sigma, factor));
    worst_force = std::max(worst_force, relative(r.ratio, eq7(s.hamaker, factor, a, h) / weight));
    const auto p = fluidize::spheroid_pair_at_gap(s.hamaker, r.d_p, r.aspect_ratio,
                                                  r.mode == "face_to_face" ? ContactMode::face_to_face
                                                                           : ContactMode::head_to_head,
                                                  h);
    worst_gap = std::max(worst_gap, relative(p.gap, h));
  }
  std::printf("worst relative errors: sphere %.2e, eta chi sigma %.2e, force %.2e, measured gap %.2e\n",
              worst_sphere, worst_factor, worst_force, worst_gap);
  EXPECT_EQ(spheres, s.size_points);
  EXPECT_LT(worst_sphere, 1e-9);
  EXPECT_LT(worst_factor, 1e-9);
  EXPECT_LT(worst_force, 1e-9);
  EXPECT_LT(worst_gap, 1e-5) << "the kernel sees the placement at the intended gap";
}

TEST(VdwFigures, ForceOverWeightFallsAsInverseSquareOfSizeAndModesAreOrdered) {
  VdwFigureSettings s;
  s.size_points = 13;
  const std::vector<ForceWeightRow> rows = fluidize::force_weight_table(s);
  std::map<std::pair<std::string, double>, std::vector<ForceWeightRow>> curves;
  for (const ForceWeightRow& r : rows) curves[{r.mode, r.aspect_ratio}].push_back(r);
  for (const auto& [key, curve] : curves) {
    SCOPED_TRACE(key.first + " alpha " + std::to_string(key.second));
    // f ~ eta chi sigma ~ d_p, m g ~ d_p^3; only Pi(h_min) (1 - O(h/d)) bends the line.
    const double scaled0 = curve.front().ratio * curve.front().d_p * curve.front().d_p;
    for (const ForceWeightRow& r : curve) EXPECT_LT(relative(r.ratio * r.d_p * r.d_p, scaled0), 1e-3);
    EXPECT_NEAR(std::log(curve.front().ratio / curve.back().ratio) / std::log(curve.back().d_p / curve.front().d_p),
                2.0, 1e-4);
  }
  const auto& sphere = curves[{"sphere", 1.0}];
  ASSERT_FALSE(sphere.empty());
  // The scale: at 25 um the seed's material is held by about 20 times its weight.
  EXPECT_GT(sphere.front().ratio, 1.0);
  EXPECT_LT(sphere.front().ratio, 30.0);
  std::printf("F/W at 25 um: sphere %.3g; alpha 0.25 face %.3g head %.3g; alpha 3.5 face %.3g head %.3g\n",
              sphere.front().ratio, curves[{"face_to_face", 0.25}].front().ratio,
              curves[{"head_to_head", 0.25}].front().ratio, curves[{"face_to_face", 3.5}].front().ratio,
              curves[{"head_to_head", 3.5}].front().ratio);
  for (double alpha : {0.25, 0.5, 2.0, 3.5}) {
    const auto& face = curves[{"face_to_face", alpha}];
    const auto& head = curves[{"head_to_head", alpha}];
    ASSERT_EQ(face.size(), sphere.size());
    ASSERT_EQ(head.size(), sphere.size());
    for (std::size_t k = 0; k < sphere.size(); ++k) {
      EXPECT_GT(face[k].ratio, sphere[k].ratio) << "alpha " << alpha << ": flat sides hold more than a sphere";
      EXPECT_LT(head[k].ratio, sphere[k].ratio) << "alpha " << alpha << ": tips and rims hold less";
      // Face over head is alpha^-2 (oblate) or alpha^2 (prolate), up to Pi.
      EXPECT_LT(relative(face[k].ratio / head[k].ratio, std::pow(std::max(alpha, 1 / alpha), 2)), 1e-12);
    }
  }
}

// Seed eq. 8 integrated from h to infinity: with u = h/(2R),
//   U = -(A/24) [1/u - 6 ln(1 + 1/u) + sum_{k=2..6} (7-k) / ((k-1)(1+u)^(k-1))]
// (partial fractions of u^-2 (1+u)^-6).
double sphere_potential(double A, double R, double h) {
  const double u = h / (2 * R);
  double sum = 1 / u - 6 * std::log1p(1 / u);
  for (int k = 2; k <= 6; ++k) sum += (7.0 - k) / ((k - 1) * std::pow(1 + u, k - 1));
  return -A / 24 * sum;
}

TEST(VdwFigures, PotentialIsTheIntegralOfTheForce) {
  const VdwFigureSettings s;
  const std::vector<PotentialRow> rows = fluidize::potential_table(s);
  ASSERT_EQ(rows.size(), s.potential_aspect_ratios.size() * s.potential_points);
  std::map<double, std::vector<PotentialRow>> curves;
  for (const PotentialRow& r : rows) curves[r.aspect_ratio].push_back(r);
  double worst_sphere = 0, worst_derivative = 0, worst_single = 0, worst_limit = 0;
  for (const auto& [alpha, curve] : curves) {
    const Axes a = spheroid(s.potential_diameter, alpha);
    const double factor = expected_eta_chi_sigma("face_to_face", alpha, a);
    for (std::size_t k = 0; k < curve.size(); ++k) {
      const PotentialRow& r = curve[k];
      EXPECT_LT(r.potential, 0) << "attraction";
      if (k > 0) {
        EXPECT_GT(r.potential, curve[k - 1].potential) << "deeper at smaller gaps";
      }
      EXPECT_LT(relative(r.eta_chi_sigma, factor), 1e-9);
      EXPECT_LT(relative(r.force, eq7(s.hamaker, factor, a, r.h)), 1e-9);
      if (alpha == 1.0) worst_sphere = std::max(worst_sphere, relative(r.potential, sphere_potential(s.hamaker, a.r_e, r.h)));
    }
    // dU/dh = |f| (the force along increasing h, -dU/dh, is the attraction), by central
    // differences of the one-value form at three gaps.
    for (std::size_t k : {std::size_t(0), curve.size() / 2, curve.size() - 1}) {
      const double h = curve[k].h, eps = 1e-4;
      const double aspect_ratio = alpha;  // a structured binding: C++17 lambdas cannot capture it
      const auto U = [&](double x) {
        return fluidize::interaction_potential(s.hamaker, s.potential_diameter, aspect_ratio,
                                               ContactMode::face_to_face, x);
      };
      worst_single = std::max(worst_single, relative(U(h), curve[k].potential));
      const double slope = (U(h * (1 + eps)) - U(h * (1 - eps))) / (2 * eps * h);
      worst_derivative = std::max(worst_derivative, relative(slope, curve[k].force));
    }
    // Near contact U -> -(A/12) eta chi sigma / h, the integral of A eta chi sigma / (12 h^2).
    const PotentialRow& first = curve.front();
    worst_limit = std::max(worst_limit, relative(first.potential, -s.hamaker / 12 * factor / first.h));
  }
  std::printf("worst relative errors: sphere closed form %.2e, one-value vs table %.2e, dU/dh vs |f| %.2e, "
              "near-contact limit %.2e\n",
              worst_sphere, worst_single, worst_derivative, worst_limit);
  EXPECT_LT(worst_sphere, 1e-9);
  EXPECT_LT(worst_single, 1e-11);
  EXPECT_LT(worst_derivative, 1e-6);
  EXPECT_LT(worst_limit, 1e-3);
  // The seed's Fig. 1c reading: face to face, every non-sphere lies deeper than the sphere.
  for (double alpha : s.potential_aspect_ratios) {
    if (alpha == 1.0) continue;
    for (std::size_t k = 0; k < curves[alpha].size(); ++k) {
      EXPECT_LT(curves[alpha][k].potential, curves[1.0][k].potential) << "alpha " << alpha << " h " << curves[1.0][k].h;
    }
  }
}

}  // namespace
