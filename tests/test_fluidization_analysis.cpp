// What a fluidization experiment extracts, on synthetic curves and series with known answers: U_mf
// from a fixed-bed branch and a plateau (with noise, a quadratic branch, a plateau below the
// weight), U_mb from the onset of fluctuation, the pseudo-steady window of a decaying transient,
// the power-law fit recovering known exponents; and the correlations against values computed by
// hand (python, independently of this code).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "fluid/fluidization_correlations.hpp"
#include "kernels/analysis/fluidization_curve.hpp"

namespace {

using fluidize::CurvePoint;
namespace corr = fluidize::correlations;

constexpr double rho_p = 1349.5, g = 9.81;  // the paper's particle density [kg/m^3]
const corr::Fluid air{1.205, 1.8e-5};

// A curve with its fixed-bed branch y = a U + b U^2 up to u_mf and the plateau beyond, drop over
// weight per area W = 1000 Pa, noise of standard deviation `noise` (relative to W).
std::vector<CurvePoint> synthetic_curve(double u_mf, double plateau, double quadratic_share, double noise,
                                        const std::vector<double>& multiples, unsigned seed = 3) {
  // a u_mf + b u_mf^2 = plateau with b u_mf^2 = quadratic_share x plateau.
  const double b = quadratic_share * plateau / (u_mf * u_mf);
  const double a = (plateau - b * u_mf * u_mf) / u_mf;
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, noise);
  std::vector<CurvePoint> points;
  for (double m : multiples) {
    const double u = m * u_mf;
    const double y = u < u_mf ? a * u + b * u * u : plateau;
    points.push_back({u, 1000 * (y + n(rng)), 0});
  }
  return points;
}

const std::vector<double> multiples{0.2, 0.4, 0.6, 0.8, 0.9, 1.1, 1.3, 1.6, 2.0, 2.5};

TEST(MinimumFluidization, KinkOfANoiselessLinearBranchExactly) {
  const auto points = synthetic_curve(0.01, 0.93, 0, 0, multiples);
  const auto m = fluidize::minimum_fluidization(points, 1000);
  ASSERT_TRUE(m.found) << m.note;
  EXPECT_NEAR(m.velocity, 0.01, 1e-12);
  EXPECT_NEAR(m.plateau, 0.93, 1e-12);
  EXPECT_DOUBLE_EQ(m.bracket_low, 0.009);
  EXPECT_DOUBLE_EQ(m.bracket_high, 0.011);
  // The plateau is 0.93 of the weight (a floor carries the rest): the plain definition never holds.
  EXPECT_FALSE(m.reaches_weight);
  // At 0.9 of the weight it holds between the points at 0.9 U_mf (0.837) and 1.1 U_mf (0.93),
  // interpolated linearly between them.
  const auto level = fluidize::minimum_fluidization(points, 1000, 0.9);
  ASSERT_TRUE(level.reaches_weight);
  EXPECT_NEAR(level.weight_velocity, 0.009 + 0.002 * (0.9 - 0.837) / (0.93 - 0.837), 1e-12);
}

TEST(MinimumFluidization, QuadraticBranchAndNoiseWithinTheBracket) {
  // An Ergun-like branch (a quarter of the drop at U_mf from the U^2 term), 1 % noise, shuffled.
  auto points = synthetic_curve(0.02, 1.0, 0.25, 0.01, multiples);
  std::swap(points[0], points[7]);
  const auto m = fluidize::minimum_fluidization(points, 1000);
  ASSERT_TRUE(m.found) << m.note;
  EXPECT_GE(m.velocity, m.bracket_low);
  EXPECT_LE(m.velocity, m.bracket_high);
  EXPECT_NEAR(m.velocity, 0.02, 0.02 * 0.04);
  EXPECT_NEAR(m.plateau, 1.0, 0.01);
  EXPECT_GT(m.fixed_bed_quadratic, 0);
  // 0.97 of the weight: crossed between 0.9 U_mf (0.8775) and the plateau, near 1.05 U_mf.
  const auto level = fluidize::minimum_fluidization(points, 1000, 0.97);
  EXPECT_TRUE(level.reaches_weight);
  EXPECT_NEAR(level.weight_velocity, 0.02 * 1.05, 0.02 * 0.03);
}

TEST(MinimumFluidization, RefusesACurveWithoutAKink) {
  std::vector<CurvePoint> rising;
  for (double u : {0.001, 0.002, 0.003, 0.004}) rising.push_back({u, 1e5 * u, 0});  // all fixed bed
  EXPECT_FALSE(fluidize::minimum_fluidization(rising, 1000).found);
  EXPECT_FALSE(fluidize::minimum_fluidization({{0.01, 900, 0}}, 1000).found);
}

TEST(MinimumBubbling, OnsetOfFluctuationInterpolated) {
  // Relative fluctuation 0.5 % up to 12 mm/s, 6 % from 16 mm/s: the 2 % threshold is crossed at
  // 12 + 4 (0.02 - 0.005) / (0.06 - 0.005) mm/s.
  std::vector<CurvePoint> points;
  for (double u : {0.004, 0.008, 0.012, 0.016, 0.020})
    points.push_back({u, 1000, u < 0.014 ? 5.0 : 60.0});
  const auto b = fluidize::minimum_bubbling(points, 0.02);
  ASSERT_TRUE(b.found) << b.note;
  EXPECT_NEAR(b.velocity, 0.012 + 0.004 * 0.015 / 0.055, 1e-15);
  EXPECT_DOUBLE_EQ(b.bracket_low, 0.012);
  EXPECT_DOUBLE_EQ(b.bracket_high, 0.016);
  EXPECT_FALSE(fluidize::minimum_bubbling(points, 0.1).found);
}

TEST(ThresholdOnset, TakesTheOnsetThatHoldsNotALoneNoisyPoint) {
  // A fixed-bed point at 0.004 m/s crosses the threshold by noise; the onset that holds is
  // between 0.012 and 0.016 m/s, where the measure rises from 0.01 to 0.05.
  const std::vector<fluidize::OnsetSample> s{
      {0.016, 0.05}, {0.004, 0.03}, {0.008, 0.0}, {0.012, 0.01}, {0.020, 0.08}};
  const auto b = fluidize::threshold_onset(s, 0.02);
  ASSERT_TRUE(b.found);
  EXPECT_NEAR(b.velocity, 0.012 + 0.004 * 0.25, 1e-15);
  EXPECT_DOUBLE_EQ(b.bracket_low, 0.012);
  EXPECT_DOUBLE_EQ(b.bracket_high, 0.016);
  EXPECT_NE(b.note.find("lone point at 0.004"), std::string::npos) << b.note;
  // The highest point below it: no onset; every point above it: the lowest, bracketed by itself.
  EXPECT_FALSE(fluidize::threshold_onset(s, 0.09).found);
  const auto all = fluidize::threshold_onset({{0.01, 0.5}, {0.02, 0.6}}, 0.1);
  ASSERT_TRUE(all.found);
  EXPECT_DOUBLE_EQ(all.velocity, 0.01);
  EXPECT_FALSE(fluidize::threshold_onset({}, 0.1).found);
}

TEST(SteadyWindow, TransientIsNotSteadyItsTailIs) {
  // x = 1 + 0.5 exp(-t / 0.2) + noise 0.01, sampled every 1 ms.
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0, 0.01);
  std::vector<double> t, x;
  for (int i = 0; i <= 3000; ++i) {
    t.push_back(1e-3 * i);
    x.push_back(1 + 0.5 * std::exp(-t.back() / 0.2) + noise(rng));
  }
  const fluidize::SteadyCriterion c{0.1, 5, 2, 0};
  const std::vector<double> early_t(t.begin(), t.begin() + 401), early_x(x.begin(), x.begin() + 401);
  const auto early = fluidize::steady_window(early_t, early_x, c);
  EXPECT_FALSE(early.steady) << "means " << early.earlier_mean << " " << early.mean;
  const auto late = fluidize::steady_window(t, x, c);
  EXPECT_TRUE(late.steady) << "means " << late.earlier_mean << " " << late.mean << " bound " << late.difference_bound;
  EXPECT_NEAR(late.mean, 1.0, 0.005);
  EXPECT_NEAR(late.standard_deviation, 0.01, 0.002);
  EXPECT_DOUBLE_EQ(late.begin, 2.9);
  EXPECT_EQ(late.samples, 101);
  const std::vector<double> short_t(t.begin(), t.begin() + 150), short_x(x.begin(), x.begin() + 150);
  const auto too_short = fluidize::steady_window(short_t, short_x, c);
  EXPECT_FALSE(too_short.steady);
  EXPECT_EQ(too_short.note, "the series is shorter than two windows");
  // Not judged, but its statistics are still those of its last window (t 0.049 .. 0.149 s).
  EXPECT_EQ(too_short.samples, 101);
  EXPECT_NEAR(too_short.mean, 1 + 0.5 * 0.2 / 0.1 * (std::exp(-0.049 / 0.2) - std::exp(-0.149 / 0.2)), 0.003);
}

TEST(PowerLawFit, RecoversKnownExponents) {
  const corr::PowerLawUmf law{60.0, 2.8, 0.35, 1.9};
  std::vector<fluidize::UmfSample> samples;
  for (double eps : {0.38, 0.45, 0.52})
    for (double alpha : {0.5, 1.0, 2.5})
      for (double d : {25e-6, 100e-6}) {
        const corr::Powder p{d, rho_p};
        samples.push_back({corr::power_law_umf(p, air, g, eps, alpha, law), eps, alpha, d, rho_p - air.density,
                           air.viscosity, g});
      }
  const auto fit = fluidize::fit_power_law_umf(samples);
  ASSERT_TRUE(fit.found) << fit.note;
  EXPECT_NEAR(fit.constant, 60.0, 60.0 * 1e-9);
  EXPECT_NEAR(fit.porosity_exponent, 2.8, 1e-9);
  EXPECT_NEAR(fit.aspect_exponent, 0.35, 1e-9);
  EXPECT_NEAR(fit.diameter_exponent, 1.9, 1e-9);
  EXPECT_LT(fit.rms_log_residual, 1e-10);
  // One aspect ratio only: its exponent cannot be fitted.
  std::vector<fluidize::UmfSample> spheres;
  for (const auto& s : samples)
    if (s.aspect_ratio == 1.0) spheres.push_back(s);
  const auto none = fluidize::fit_power_law_umf(spheres);
  EXPECT_FALSE(none.found);
  EXPECT_NE(none.note.find("spread"), std::string::npos);
}

TEST(Correlations, AgreeWithHandComputedValues) {
  // python: Ar = rho_g (rho_p - rho_g) g d^3 / mu^2 and the formulas of the references, rho_p 1349.5,
  // air 1.205 kg/m^3 and 1.8e-5 Pa s; Ergun at eps 0.42, phi 1; eq. 11 at eps 0.42, alpha 2.5.
  const corr::Powder fine{50e-6, rho_p}, coarse{1e-3, rho_p};
  EXPECT_NEAR(corr::archimedes_number(fine, air, g), 6.149021068576391, 1e-12);
  EXPECT_NEAR(corr::wen_yu_umf(fine, air, g), 0.001111981902034478, 1e-15);
  EXPECT_NEAR(corr::baeyens_geldart_umf(fine, air, g), 0.0015304839387909439, 1e-15);
  EXPECT_NEAR(corr::abrahamsen_geldart_umb(fine, air), 0.004636817611616471, 1e-15);
  EXPECT_NEAR(corr::ergun_umf(fine, air, g, 0.42, 1.0), 0.0015642433464286075, 1e-15);
  EXPECT_NEAR(corr::power_law_umf(fine, air, g, 0.42, 2.5), 0.0020820775445202595, 1e-15);
  EXPECT_NEAR(corr::wen_yu_umf(coarse, air, g), 0.3340092149492489, 1e-12);
  EXPECT_NEAR(corr::baeyens_geldart_umf(coarse, air, g), 0.3362658534638933, 1e-12);
  EXPECT_NEAR(corr::ergun_umf(coarse, air, g, 0.42, 1.0), 0.40494731472639706, 1e-12);
  EXPECT_EQ(corr::geldart_group(fine, air, g), "A");
  EXPECT_EQ(corr::geldart_group(coarse, air, g), "B");
}

TEST(Correlations, ErgunUmfCarriesTheBedWeight) {
  // At Ergun's U_mf the Ergun pressure gradient equals (1 - eps)(rho_p - rho_g) g.
  const corr::Powder p{200e-6, 2500};
  const double eps = 0.45, phi = 0.8;
  const double u = corr::ergun_umf(p, air, g, eps, phi);
  const double d = phi * p.diameter;
  const double gradient = 150 * air.viscosity * (1 - eps) * (1 - eps) * u / (eps * eps * eps * d * d) +
                          1.75 * air.density * (1 - eps) * u * u / (eps * eps * eps * d);
  EXPECT_NEAR(gradient / ((1 - eps) * (p.density - air.density) * g), 1.0, 1e-12);
}

}  // namespace
