// The particle-fluid force laws of docs/model.md section 6 against theory and brute-force oracles: spheroid
// shape factors against surface quadrature and silhouette sampling, the Hoelzer-Sommerfeld sphere
// curve against the standard drag curve and Stokes, terminal velocities of falling particles, the
// Di Felice voidage exponent, Ergun's packed-bed pressure drop, and the invariants of every law.
// Every function under test is evaluated on TEST_EXECSPACE; the oracles are host code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <utility>
#include <vector>

#include "core/constants.hpp"
#include "fluid/drag_laws.hpp"
#include "tests/test_harness.hpp"

namespace {

using fluidize::pi;

using fluidize::DragInput;
using fluidize::Vec3;

constexpr double rho_air = 1.205;        // [kg/m^3]
constexpr double mu_air = 1.8e-5;        // [Pa s]
constexpr double rho_particle = 1349.5;  // [kg/m^3], seed Table 2
constexpr double gravity = 9.81;         // [m/s^2]

double relative_error(double value, double reference) { return std::abs(value / reference - 1); }

// Spheroid of volume-equivalent diameter d and aspect ratio alpha (docs/model.md section 1).
struct Spheroid {
  double r_e, r_p;
};
Spheroid spheroid(double d, double alpha) {
  return {0.5 * d / std::cbrt(alpha), 0.5 * d * std::cbrt(alpha * alpha)};
}

const std::vector<double> seed_aspect_ratios = {0.25, 0.5, 0.75, 0.9, 0.99, 1.0,
                                                1.01, 1.5, 2.0,  2.5, 3.0,  3.5};

// ---------------------------------------------------------------------------------------------
// Device evaluation: a kernel is a functor from one input struct to one result struct, applied to
// a batch on TEST_EXECSPACE.

template <class Kernel>
struct ApplyKernel {
  using In = typename Kernel::input_type;
  using Out = typename Kernel::result_type;
  Kernel kernel;
  Kokkos::View<const In*, TestMemSpace> in;
  Kokkos::View<Out*, TestMemSpace> out;
  KOKKOS_INLINE_FUNCTION void operator()(const int k) const { out(k) = kernel(in(k)); }
};

template <class Kernel>
std::vector<typename Kernel::result_type> map_on_device(
    const std::vector<typename Kernel::input_type>& inputs) {
  using In = typename Kernel::input_type;
  using Out = typename Kernel::result_type;
  const int count = static_cast<int>(inputs.size());
  Kokkos::View<In*, TestMemSpace> in("inputs", count);
  Kokkos::View<Out*, TestMemSpace> out("results", count);
  auto in_host = Kokkos::create_mirror_view(in);
  for (int k = 0; k < count; ++k) in_host(k) = inputs[k];
  Kokkos::deep_copy(in, in_host);
  Kokkos::parallel_for(Kokkos::RangePolicy<TestExecSpace>(0, count), ApplyKernel<Kernel>{Kernel{}, in, out});
  auto out_host = Kokkos::create_mirror_view(out);
  Kokkos::deep_copy(out_host, out);
  return std::vector<Out>(out_host.data(), out_host.data() + count);
}

struct ShapeQuery {
  double r_e = 0, r_p = 0, cos_beta = 0;
};
struct ShapeFactors {
  double phi = 0, phi_perp = 0, phi_par = 0, surface_area = 0, projected_area = 0, longitudinal_area = 0;
};
struct ShapeKernel {
  using input_type = ShapeQuery;
  using result_type = ShapeFactors;
  KOKKOS_INLINE_FUNCTION ShapeFactors operator()(const ShapeQuery& q) const {
    ShapeFactors f;
    f.phi = fluidize::spheroid_sphericity(q.r_e, q.r_p);
    f.phi_perp = fluidize::crosswise_sphericity(q.r_e, q.r_p, q.cos_beta);
    f.phi_par = fluidize::lengthwise_sphericity(q.r_e, q.r_p, q.cos_beta);
    f.surface_area = fluidize::spheroid_surface_area(q.r_e, q.r_p);
    f.projected_area = fluidize::spheroid_projected_area(q.r_e, q.r_p, q.cos_beta);
    f.longitudinal_area = fluidize::spheroid_mean_longitudinal_projected_area(q.r_e, q.r_p, q.cos_beta);
    return f;
  }
};

struct CoefficientQuery {
  double re = 0, phi = 1, phi_perp = 1, phi_par = 1;
};
struct Coefficients {
  double hs_cd = 0, hs_re_cd = 0, schiller_naumann_cd = 0, chi = 0;
};
struct CoefficientKernel {
  using input_type = CoefficientQuery;
  using result_type = Coefficients;
  KOKKOS_INLINE_FUNCTION Coefficients operator()(const CoefficientQuery& q) const {
    Coefficients c;
    c.hs_cd = fluidize::hoelzer_sommerfeld_cd(q.re, q.phi, q.phi_perp, q.phi_par);
    c.hs_re_cd = fluidize::hoelzer_sommerfeld_re_cd(q.re, q.phi, q.phi_perp, q.phi_par);
    c.schiller_naumann_cd = fluidize::schiller_naumann_cd(q.re);
    c.chi = fluidize::di_felice_exponent(q.re);
    return c;
  }
};

struct Forces {
  Vec3 hoelzer_sommerfeld, di_felice, ergun_wen_yu;
};
struct ForceKernel {
  using input_type = DragInput;
  using result_type = Forces;
  KOKKOS_INLINE_FUNCTION Forces operator()(const DragInput& in) const {
    return {fluidize::hoelzer_sommerfeld_drag(in), fluidize::di_felice_sphere_drag(in),
            fluidize::ergun_wen_yu_drag(in)};
  }
};

struct PressureQuery {
  double volume = 0;
  Vec3 grad_p;
};
struct PressureKernel {
  using input_type = PressureQuery;
  using result_type = Vec3;
  KOKKOS_INLINE_FUNCTION Vec3 operator()(const PressureQuery& q) const {
    return fluidize::pressure_gradient_force(q.volume, q.grad_p);
  }
};

// ---------------------------------------------------------------------------------------------
// Host geometry oracles.

// An orthonormal frame whose flow direction lies along no coordinate axis, so that no test is
// helped by zeros in the components.
struct Frame {
  Vec3 flow, e1, e2;
};
Frame generic_frame() {
  const Vec3 flow = fluidize::normalized(Vec3{0.3, -0.5, 0.81});
  const Vec3 e1 = fluidize::normalized(fluidize::cross(flow, Vec3{1, 0, 0}));
  return {flow, e1, fluidize::cross(flow, e1)};
}
Vec3 axis_at(const Frame& f, double cos_beta) {
  return cos_beta * f.flow + std::sqrt(std::max(0.0, 1 - cos_beta * cos_beta)) * f.e1;
}

// S = 2 pi int_0^pi r_e sin t sqrt(r_e^2 cos^2 t + r_p^2 sin^2 t) dt (surface of revolution of
// (r_e sin t, r_p cos t)), composite Simpson with 20000 panels.
double surface_area_quadrature(double r_e, double r_p) {
  const int n = 20000;
  const double h = pi / n;
  double sum = 0;
  for (int k = 0; k <= n; ++k) {
    const double t = k * h;
    const double f = r_e * std::sin(t) *
                     std::sqrt(r_e * r_e * std::cos(t) * std::cos(t) + r_p * r_p * std::sin(t) * std::sin(t));
    sum += (k == 0 || k == n ? 1 : (k % 2 ? 4 : 2)) * f;
  }
  return 2 * pi * sum * h / 3;
}

// The textbook closed forms with asin (prolate) and atanh (oblate).
double surface_area_closed_form(double r_e, double r_p) {
  if (r_p > r_e) {
    const double e = std::sqrt(1 - (r_e * r_e) / (r_p * r_p));
    return 2 * pi * r_e * r_e * (1 + r_p / (r_e * e) * std::asin(e));
  }
  if (r_p < r_e) {
    const double e = std::sqrt(1 - (r_p * r_p) / (r_e * r_e));
    return 2 * pi * r_e * r_e * (1 + (1 - e * e) / e * std::atanh(e));
  }
  return 4 * pi * r_e * r_e;
}

// Shadow of the spheroid (symmetry axis u) cast along the unit view direction n, by sampling its
// silhouette: a ray from the centre in the direction w (w normal to n) leaves the shadow at
// rho(w) with 1/rho^2 = min_s (w + s n)^T A (w + s n) = w.Aw - (w.An)^2 / (n.An), and the area is
// 1/2 int rho^2 dtheta (trapezoid: the integrand is smooth and periodic).
double shadow_area_sampled(double r_e, double r_p, Vec3 u, Vec3 n) {
  using fluidize::dot;
  auto shape_matrix_times = [&](Vec3 x) {
    return x / (r_e * r_e) + (1 / (r_p * r_p) - 1 / (r_e * r_e)) * dot(u, x) * u;
  };
  const Vec3 helper = std::abs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 p = fluidize::normalized(fluidize::cross(n, helper));
  const Vec3 q = fluidize::cross(n, p);
  const Vec3 an = shape_matrix_times(n);
  const double nan_ = dot(n, an);
  const int samples = 256;
  double area = 0;
  for (int k = 0; k < samples; ++k) {
    const double theta = 2 * pi * k / samples;
    const Vec3 w = std::cos(theta) * p + std::sin(theta) * q;
    const double wan = dot(w, an);
    const double inv_rho2 = dot(w, shape_matrix_times(w)) - wan * wan / nan_;
    area += 0.5 / inv_rho2;
  }
  return area * 2 * pi / samples;
}

// Mean of the sampled shadow over view directions normal to the flow.
double longitudinal_area_sampled(double r_e, double r_p, const Frame& f, Vec3 u) {
  const int views = 128;
  double sum = 0;
  for (int j = 0; j < views; ++j) {
    const double t = 2 * pi * j / views;
    sum += shadow_area_sampled(r_e, r_p, u, std::cos(t) * f.e1 + std::sin(t) * f.e2);
  }
  return sum / views;
}

struct ShapeOracle {
  double phi, phi_perp, phi_par;
};
ShapeOracle shape_oracle(double r_e, double r_p, double cos_beta) {
  const Frame f = generic_frame();
  const Vec3 u = axis_at(f, cos_beta);
  // (-log10 phi)^0.2 in Hoelzer-Sommerfeld has an infinite slope at phi = 1: a sphere's phi off by
  // one ulp moves C_d by 4e-4. So the sphere's diameter is not taken through a cube root here.
  const double d = r_e == r_p ? 2 * r_e : 2 * std::cbrt(r_e * r_e * r_p);
  const double cross_section = pi * d * d / 4;
  const double area = surface_area_closed_form(r_e, r_p);
  return {4 * cross_section / area, cross_section / shadow_area_sampled(r_e, r_p, u, f.flow),
          cross_section / (0.5 * area - longitudinal_area_sampled(r_e, r_p, f, u))};
}

// ---------------------------------------------------------------------------------------------
// Host drag oracles, written from the papers, independently of fluid/drag_laws.hpp.

double chi_oracle(double re) { return 3.7 - 0.65 * std::exp(-std::pow(1.5 - std::log10(re), 2) / 2); }

double hs_cd_oracle(double re, const ShapeOracle& s) {
  // A sphere's phi may come out 1 + 1 ulp; (-log10 phi)^0.2 needs the clamp.
  const double minus_log_phi = std::max(0.0, -std::log10(s.phi));
  return 8 / (re * std::sqrt(s.phi_par)) + 16 / (re * std::sqrt(s.phi)) +
         3 / (std::sqrt(re) * std::pow(s.phi, 0.75)) +
         0.42 * std::pow(10.0, 0.4 * std::pow(minus_log_phi, 0.2)) / s.phi_perp;
}

// Standard drag curve of a sphere (Clift, Grace & Weber, Bubbles, Drops and Particles, 1978, Table 5.2).
double standard_drag_curve(double re) {
  const double w = std::log10(re);
  if (re <= 0.01) return 3.0 / 16 + 24 / re;
  if (re <= 20) return 24 / re * (1 + 0.1315 * std::pow(re, 0.82 - 0.05 * w));
  if (re <= 260) return 24 / re * (1 + 0.1935 * std::pow(re, 0.6305));
  return std::pow(10.0, 1.6435 - 1.1242 * w + 0.1558 * w * w);  // up to Re = 1500
}

DragInput drag_input(Vec3 slip, double porosity, double d, const Spheroid& s, Vec3 axis, double mu = mu_air) {
  DragInput in;
  in.slip = slip;
  in.porosity = porosity;
  in.d_p = d;
  in.rho_f = rho_air;
  in.mu_f = mu;
  in.r_e = s.r_e;
  in.r_p = s.r_p;
  in.axis = axis;
  return in;
}

// =============================================================================================
// Shape factors

TEST(Sphericity, SphereGivesOneForEverySizeAndOrientation) {
  std::vector<ShapeQuery> queries;
  for (double d : {25e-6, 1e-4, 1e-3, 1e-2})
    for (double c : {-1.0, -0.7, 0.0, 0.1, 0.5, 0.9, 1.0}) queries.push_back({0.5 * d, 0.5 * d, c});
  const auto out = map_on_device<ShapeKernel>(queries);
  double worst = 0;
  for (const auto& f : out)
    worst = std::max({worst, std::abs(f.phi - 1), std::abs(f.phi_perp - 1), std::abs(f.phi_par - 1)});
  std::printf("sphere: worst |phi - 1|, |phi_perp - 1|, |phi_par - 1| = %.2e\n", worst);
  EXPECT_LE(worst, 1e-14);
}

TEST(Sphericity, SurfaceAreaMatchesQuadratureAndClosedForms) {
  std::vector<ShapeQuery> queries;
  for (double alpha : seed_aspect_ratios) {
    const Spheroid s = spheroid(1e-3, alpha);
    queries.push_back({s.r_e, s.r_p, 1.0});
  }
  const auto out = map_on_device<ShapeKernel>(queries);
  double worst_quadrature = 0, worst_closed = 0, worst_phi = 0;
  for (std::size_t k = 0; k < queries.size(); ++k) {
    const double r_e = queries[k].r_e, r_p = queries[k].r_p;
    const double quadrature = surface_area_quadrature(r_e, r_p);
    worst_quadrature = std::max(worst_quadrature, relative_error(out[k].surface_area, quadrature));
    worst_closed =
        std::max(worst_closed, relative_error(out[k].surface_area, surface_area_closed_form(r_e, r_p)));
    const double d = 2 * std::cbrt(r_e * r_e * r_p);
    worst_phi = std::max(worst_phi, relative_error(out[k].phi, pi * d * d / quadrature));
    EXPECT_LE(out[k].phi, 1.0) << "alpha " << seed_aspect_ratios[k];
  }
  std::printf("surface area vs quadrature %.2e, vs asin/atanh closed forms %.2e; phi vs quadrature %.2e\n",
              worst_quadrature, worst_closed, worst_phi);
  EXPECT_LE(worst_quadrature, 1e-10);
  EXPECT_LE(worst_closed, 1e-12);
  EXPECT_LE(worst_phi, 1e-10);
}

TEST(Sphericity, ProjectedAreasMatchSampledSilhouettes) {
  const Frame f = generic_frame();
  std::vector<ShapeQuery> queries;
  for (double alpha : seed_aspect_ratios)
    for (double c : {1.0, 0.95, 0.7, 0.3, 0.0, -0.5}) {
      const Spheroid s = spheroid(1e-4, alpha);
      queries.push_back({s.r_e, s.r_p, c});
    }
  const auto out = map_on_device<ShapeKernel>(queries);
  double worst_shadow = 0, worst_longitudinal = 0, worst_perp = 0, worst_par = 0;
  for (std::size_t k = 0; k < queries.size(); ++k) {
    const auto& q = queries[k];
    const Vec3 u = axis_at(f, q.cos_beta);
    worst_shadow = std::max(
        worst_shadow, relative_error(out[k].projected_area, shadow_area_sampled(q.r_e, q.r_p, u, f.flow)));
    worst_longitudinal =
        std::max(worst_longitudinal,
                 relative_error(out[k].longitudinal_area, longitudinal_area_sampled(q.r_e, q.r_p, f, u)));
    const ShapeOracle o = shape_oracle(q.r_e, q.r_p, q.cos_beta);
    worst_perp = std::max(worst_perp, relative_error(out[k].phi_perp, o.phi_perp));
    worst_par = std::max(worst_par, relative_error(out[k].phi_par, o.phi_par));
    EXPECT_GT(out[k].phi_par, 0);
  }
  std::printf("shadow normal to flow %.2e, mean longitudinal shadow %.2e, phi_perp %.2e, phi_par %.2e\n",
              worst_shadow, worst_longitudinal, worst_perp, worst_par);
  EXPECT_LE(worst_shadow, 1e-10);
  EXPECT_LE(worst_longitudinal, 1e-10);
  EXPECT_LE(worst_perp, 1e-10);
  EXPECT_LE(worst_par, 1e-10);
}

TEST(Sphericity, CrosswiseSphericityFollowsTheShadow) {
  // Prolate: the smallest shadow (largest phi_perp) with the axis along the flow; oblate: across.
  std::vector<ShapeQuery> queries;
  const std::vector<double> cosines = {1.0, 0.9, 0.6, 0.3, 0.0};
  const std::vector<double> alphas = {0.25, 0.5, 1.5, 2.5, 3.5};
  for (double alpha : alphas)
    for (double c : cosines) {
      const Spheroid s = spheroid(1e-3, alpha);
      queries.push_back({s.r_e, s.r_p, c});
    }
  const auto out = map_on_device<ShapeKernel>(queries);
  for (std::size_t a = 0; a < alphas.size(); ++a) {
    const double alpha = alphas[a];
    const ShapeFactors* row = &out[a * cosines.size()];
    // axis along flow: shadow pi r_e^2, so phi_perp = alpha^(2/3); across: pi r_e r_p, alpha^(-1/3).
    EXPECT_NEAR(row[0].phi_perp, std::cbrt(alpha * alpha), 1e-14);
    EXPECT_NEAR(row[cosines.size() - 1].phi_perp, 1 / std::cbrt(alpha), 1e-14);
    for (std::size_t j = 1; j < cosines.size(); ++j) {
      if (alpha > 1)
        EXPECT_LT(row[j].phi_perp, row[j - 1].phi_perp) << "alpha " << alpha;
      else
        EXPECT_GT(row[j].phi_perp, row[j - 1].phi_perp) << "alpha " << alpha;
    }
  }
}

// =============================================================================================
// Coefficients

TEST(HoelzerSommerfeld, SphereCurveAgainstStandardDragCurve) {
  const std::vector<double> re = {0.1, 1, 10, 100, 1000};
  std::vector<CoefficientQuery> queries;
  for (double r : re) queries.push_back({r, 1, 1, 1});
  const auto out = map_on_device<CoefficientKernel>(queries);
  // Hoelzer-Sommerfeld fits all shapes at once; for spheres it is 24/Re + 3/sqrt(Re) + 0.42, which
  // lies within 2.5 % of the standard curve up to Re = 1, 12 % low at Re 10..100 and 14 % high at
  // 1000 (bounds below: these deviations plus a margin of about 1 %).
  const std::vector<double> bound = {0.03, 0.02, 0.13, 0.13, 0.16};
  std::printf("   Re      C_d HS   standard  Schiller-N  HS/std-1  HS/SN-1\n");
  for (std::size_t k = 0; k < re.size(); ++k) {
    const double exact = 24 / re[k] + 3 / std::sqrt(re[k]) + 0.42;
    const double standard = standard_drag_curve(re[k]);
    const double sn = re[k] < 1000 ? 24 / re[k] * (1 + 0.15 * std::pow(re[k], 0.687)) : 0.44;
    std::printf("%6g %10.4f %10.4f %10.4f %+9.3f%% %+8.3f%%\n", re[k], out[k].hs_cd, standard,
                out[k].schiller_naumann_cd, 100 * (out[k].hs_cd / standard - 1),
                100 * (out[k].hs_cd / sn - 1));
    EXPECT_LE(relative_error(out[k].hs_cd, exact), 1e-14) << "Re " << re[k];
    EXPECT_LE(relative_error(out[k].schiller_naumann_cd, sn), 1e-14) << "Re " << re[k];
    EXPECT_LE(relative_error(out[k].hs_cd, standard), bound[k]) << "Re " << re[k];
  }
}

TEST(HoelzerSommerfeld, StokesLimitIsTwentyFourOverRe) {
  std::vector<CoefficientQuery> queries;
  for (double re : {0.0, 1e-300, 1e-12, 1e-8, 1e-4}) queries.push_back({re, 1, 1, 1});
  const ShapeOracle prolate = shape_oracle(spheroid(1e-3, 2.5).r_e, spheroid(1e-3, 2.5).r_p, 0.4);
  queries.push_back({0.0, prolate.phi, prolate.phi_perp, prolate.phi_par});
  const auto out = map_on_device<CoefficientKernel>(queries);
  // Re C_d = 8 + 16 + 3 sqrt(Re) + 0.42 Re for a sphere: the 1/Re terms add to Stokes' 24 exactly.
  EXPECT_EQ(out[0].hs_re_cd, 24.0);
  EXPECT_EQ(out[1].hs_re_cd, 24.0);
  for (int k = 2; k < 5; ++k) {
    const double re = queries[k].re;
    EXPECT_NEAR(out[k].hs_re_cd - 24, 3 * std::sqrt(re) + 0.42 * re, 1e-13) << "Re " << re;
    EXPECT_LE(relative_error(out[k].hs_cd * re, 24), 3 * std::sqrt(re)) << "Re " << re;
  }
  EXPECT_NEAR(out[5].hs_re_cd, 8 / std::sqrt(prolate.phi_par) + 16 / std::sqrt(prolate.phi), 1e-9);
  EXPECT_EQ(out[0].chi, 3.7);
  EXPECT_NEAR(out[2].chi, 3.7, 1e-12);
}

// =============================================================================================
// Forces

TEST(DragForce, TinySlipReachesTheStokesLimitSmoothly) {
  const double d = 1e-4;
  const Spheroid sphere{0.5 * d, 0.5 * d};
  const Vec3 direction = generic_frame().flow;
  std::vector<DragInput> inputs;
  const std::vector<double> speeds = {1e-100, 1e-12, 1e-8, 1e-5};
  for (double v : speeds) inputs.push_back(drag_input(v * direction, 1.0, d, sphere, generic_frame().e1));
  const auto out = map_on_device<ForceKernel>(inputs);
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    const double stokes = 3 * pi * mu_air * d * speeds[k];
    const double re = rho_air * d * speeds[k] / mu_air;
    const double hs = fluidize::norm(out[k].hoelzer_sommerfeld) / stokes;
    const double df = fluidize::norm(out[k].di_felice) / stokes;
    const double wy = fluidize::norm(out[k].ergun_wen_yu) / stokes;
    ASSERT_TRUE(std::isfinite(hs) && std::isfinite(df) && std::isfinite(wy)) << "speed " << speeds[k];
    // F / F_Stokes = Re C_d / 24: HS 1 + sqrt(Re)/8 + ..., Di Felice (4.8 + 0.63 sqrt(Re))^2 / 24.
    EXPECT_NEAR(hs, 1 + std::sqrt(re) / 8 + 0.42 * re / 24, 1e-12) << "speed " << speeds[k];
    EXPECT_NEAR(df, std::pow(4.8 + 0.63 * std::sqrt(re), 2) / 24, 1e-12) << "speed " << speeds[k];
    EXPECT_NEAR(wy, 1 + 0.15 * std::pow(re, 0.687), 1e-12) << "speed " << speeds[k];
  }
}

TEST(DragForce, ZeroSlipGivesExactlyZeroAndForceIsAlongSlip) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> unit(-1, 1), porosity(0.36, 1.0), alpha(0.25, 3.5),
      log_speed(-6, 1.5);
  std::vector<DragInput> inputs;
  const int zero_cases = 32;
  for (int k = 0; k < 400; ++k) {
    const Spheroid s = spheroid(k % 2 ? 1e-3 : 1e-4, k % 5 ? alpha(rng) : 1.0);
    const Vec3 axis = fluidize::normalized(Vec3{unit(rng), unit(rng), unit(rng)});
    const Vec3 slip = k < zero_cases ? Vec3{}
                                     : std::pow(10.0, log_speed(rng)) *
                                           fluidize::normalized(Vec3{unit(rng), unit(rng), unit(rng)});
    inputs.push_back(drag_input(slip, porosity(rng), 2 * std::cbrt(s.r_e * s.r_e * s.r_p), s, axis));
  }
  const auto out = map_on_device<ForceKernel>(inputs);
  double worst_sideways = 0;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    for (const Vec3& f : {out[k].hoelzer_sommerfeld, out[k].di_felice, out[k].ergun_wen_yu}) {
      if (static_cast<int>(k) < zero_cases) {
        EXPECT_TRUE(f.x == 0.0 && f.y == 0.0 && f.z == 0.0)
            << "case " << k << ": " << f.x << " " << f.y << " " << f.z;
        continue;
      }
      const Vec3 w = inputs[k].slip;
      const double along = fluidize::dot(f, w);
      EXPECT_GT(along, 0) << "case " << k;
      worst_sideways = std::max(
          worst_sideways, fluidize::norm(fluidize::cross(f, w)) / (fluidize::norm(f) * fluidize::norm(w)));
    }
  }
  std::printf("worst |F x w| / (|F| |w|) = %.2e\n", worst_sideways);
  EXPECT_LE(worst_sideways, 1e-14);
}

TEST(DragForce, PressureGradientForceIsMinusVolumeTimesGradient) {
  const std::vector<PressureQuery> queries = {
      {1e-9, {0, 0, 11.8}}, {5.2e-13, {-3e4, 2.5, 1e-3}}, {2.0, {0, 0, 0}}};
  const auto out = map_on_device<PressureKernel>(queries);
  for (std::size_t k = 0; k < queries.size(); ++k) {
    EXPECT_EQ(out[k].x, -(queries[k].volume * queries[k].grad_p.x));
    EXPECT_EQ(out[k].y, -(queries[k].volume * queries[k].grad_p.y));
    EXPECT_EQ(out[k].z, -(queries[k].volume * queries[k].grad_p.z));
  }
}

// ---------------------------------------------------------------------------------------------
// Voidage: f = 0.125 C_d(Re) rho pi d^2 |w| w eps^(2 - chi(Re)), Re = rho d eps |w| / mu. At fixed
// slip, d, rho and Re (mu scaled with eps) the only eps left is eps^(2 - chi); at fixed mu the
// slope picks up C_d's and chi's dependence on Re through Re ~ eps.

TEST(DragForce, VoidageExponentIsTwoMinusChiAtFixedRe) {
  const double d = 1e-3, h = 1e-4, speed = 0.7;
  const Frame f = generic_frame();
  const Spheroid prolate = spheroid(d, 2.5);
  const Vec3 axis = axis_at(f, 0.4);
  const ShapeOracle shape = shape_oracle(prolate.r_e, prolate.r_p, 0.4);
  struct Case {
    double re, eps;
  };
  std::vector<Case> cases;
  std::vector<DragInput> inputs;  // per case: fixed Re at eps e^-h, eps e^h, then fixed mu at the same
  for (double re : {0.1, 1.0, 10.0, 31.6, 100.0, 1000.0})
    for (double eps : {0.4, 0.6, 0.9}) {
      cases.push_back({re, eps});
      const double mu = rho_air * d * eps * speed / re;
      for (double sign : {-1.0, 1.0}) {
        const double e = eps * std::exp(sign * h);
        inputs.push_back(drag_input(speed * f.flow, e, d, prolate, axis, mu * e / eps));
      }
      for (double sign : {-1.0, 1.0})
        inputs.push_back(drag_input(speed * f.flow, eps * std::exp(sign * h), d, prolate, axis, mu));
    }
  const auto out = map_on_device<ForceKernel>(inputs);
  auto slope = [&](std::size_t first, Vec3 Forces::*law) {
    return (std::log(fluidize::norm(out[first + 1].*law)) - std::log(fluidize::norm(out[first].*law))) /
           (2 * h);
  };
  double worst_fixed_re = 0, worst_fixed_mu = 0;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const double re = cases[k].re, eps = cases[k].eps;
    const double chi = chi_oracle(re);
    const double t = 1.5 - std::log10(re);
    const double dchi = -0.65 * std::exp(-t * t / 2) * t / std::log(10.0);  // d chi / d ln Re
    // d ln(Re C_d) / d ln Re for each law, from its formula.
    const double hs_b = 3 * std::sqrt(re) / std::pow(shape.phi, 0.75);
    const double hs_c =
        0.42 * std::pow(10.0, 0.4 * std::pow(-std::log10(shape.phi), 0.2)) / shape.phi_perp * re;
    const double hs_re_cd = 8 / std::sqrt(shape.phi_par) + 16 / std::sqrt(shape.phi) + hs_b + hs_c;
    const double hs_dlog = (0.5 * hs_b + hs_c) / hs_re_cd;
    const double df_dlog = 0.63 * std::sqrt(re) / (0.63 * std::sqrt(re) + 4.8);
    const std::size_t at = 4 * k;
    for (auto law : {&Forces::hoelzer_sommerfeld, &Forces::di_felice}) {
      worst_fixed_re = std::max(worst_fixed_re, std::abs(slope(at, law) - (2 - chi)));
      const double dlog_re_cd = law == &Forces::hoelzer_sommerfeld ? hs_dlog : df_dlog;
      // ln f = ln(Re C_d) + (1 - chi) ln eps + const, and d ln Re / d ln eps = 1.
      const double expected = dlog_re_cd + 1 - chi - std::log(eps) * dchi;
      worst_fixed_mu = std::max(worst_fixed_mu, std::abs(slope(at + 2, law) - expected));
    }
  }
  std::printf("d ln f / d ln eps: fixed Re vs 2 - chi %.2e, fixed mu vs analytic %.2e\n", worst_fixed_re,
              worst_fixed_mu);
  EXPECT_LE(worst_fixed_re, 1e-8);
  EXPECT_LE(worst_fixed_mu, 1e-6);
}

// ---------------------------------------------------------------------------------------------
// Gidaspow: in a packed bed the drag of the particles in a unit volume is eps times Ergun's
// pressure gradient, and drag plus the pressure-gradient force (-V_p grad p, grad p from Ergun)
// is the whole of it: the seed's formulation (docs/model.md section 5), see drag_laws.hpp.

TEST(ErgunWenYu, PackedBedReproducesErgunPressureGradient) {
  const Frame f = generic_frame();
  struct Case {
    double eps, d, superficial;
  };
  std::vector<Case> cases;
  std::vector<DragInput> inputs;
  for (double eps : {0.4, 0.5, 0.7})
    for (double d : {1e-4, 1e-3})
      for (double u : {1e-4, 1e-3, 1e-2, 0.1, 1.0}) {
        cases.push_back({eps, d, u});
        inputs.push_back(drag_input((u / eps) * f.flow, eps, d, {0.5 * d, 0.5 * d}, f.e2));
      }
  const auto out = map_on_device<ForceKernel>(inputs);
  std::vector<PressureQuery> pressure;
  std::vector<double> ergun(cases.size()), number_density(cases.size());
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const auto [eps, d, u] = cases[k];
    ergun[k] = 150 * mu_air * u * (1 - eps) * (1 - eps) / (eps * eps * eps * d * d) +
               1.75 * rho_air * u * u * (1 - eps) / (eps * eps * eps * d);
    const double volume = pi * d * d * d / 6;
    number_density[k] = (1 - eps) / volume;
    pressure.push_back({volume, -ergun[k] * f.flow});
  }
  const auto buoyancy = map_on_device<PressureKernel>(pressure);
  double worst_drag = 0, worst_total = 0;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const Vec3 drag = number_density[k] * out[k].ergun_wen_yu;
    const Vec3 total = drag + number_density[k] * buoyancy[k];
    worst_drag = std::max(
        worst_drag, fluidize::norm(drag - cases[k].eps * ergun[k] * f.flow) / (cases[k].eps * ergun[k]));
    worst_total = std::max(worst_total, fluidize::norm(total - ergun[k] * f.flow) / ergun[k]);
  }
  std::printf("packed bed: |n f_d - eps Ergun| %.2e, |n (f_d + f_gradp) - Ergun| %.2e (relative)\n",
              worst_drag, worst_total);
  EXPECT_LE(worst_drag, 1e-10);
  EXPECT_LE(worst_total, 1e-10);
}

TEST(ErgunWenYu, DiluteBranchIsWenYu) {
  const Frame f = generic_frame();
  const double d = 2e-4;
  std::vector<DragInput> inputs;
  std::vector<double> expected;
  for (double eps : {0.8, 0.9, 1.0})
    for (double speed : {1e-3, 0.05, 1.0, 20.0, 80.0}) {
      inputs.push_back(drag_input(speed * f.e1, eps, d, {0.5 * d, 0.5 * d}, f.flow));
      // Gidaspow's Wen-Yu: beta = 3/4 C_d eps (1 - eps) rho |w| eps^-2.65 / d, C_d of eps Re_s;
      // one particle's share is beta V_p / (1 - eps); at eps = 1 that is 1/8 C_d rho pi d^2 |w|^2.
      const double re = eps * rho_air * d * speed / mu_air;
      const double cd = re < 1000 ? 24 / re * (1 + 0.15 * std::pow(re, 0.687)) : 0.44;
      expected.push_back(0.75 * cd * eps * rho_air * speed * std::pow(eps, -2.65) / d * (pi * d * d * d / 6) *
                         speed);
    }
  const auto out = map_on_device<ForceKernel>(inputs);
  double worst = 0;
  for (std::size_t k = 0; k < inputs.size(); ++k)
    worst = std::max(worst, relative_error(fluidize::norm(out[k].ergun_wen_yu), expected[k]));
  std::printf("Wen-Yu branch vs Gidaspow's formula: %.2e\n", worst);
  EXPECT_LE(worst, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Terminal velocity: a particle released from rest in still air under gravity, buoyancy
// (-V grad p with the hydrostatic grad p = rho_f g) and Hoelzer-Sommerfeld drag at eps = 1,
// integrated with RK4; its orientation stays fixed (no fluid torque in the model).

struct FallCase {
  double d_p = 0, r_e = 0, r_p = 0;
  Vec3 axis;
};
struct FallResult {
  double balance_speed = 0;  // force balance solved by bisection with the device drag function
  double reached_speed = 0;  // |v| at the end of the integration
  double sideways = 0;       // |v| normal to gravity at the end
};

struct FallFromRest {
  using input_type = FallCase;
  using result_type = FallResult;

  KOKKOS_INLINE_FUNCTION static Vec3 drag(const FallCase& c, Vec3 v) {
    DragInput in;
    in.slip = -v;  // still air
    in.porosity = 1;
    in.d_p = c.d_p;
    in.rho_f = rho_air;
    in.mu_f = mu_air;
    in.r_e = c.r_e;
    in.r_p = c.r_p;
    in.axis = c.axis;
    return fluidize::hoelzer_sommerfeld_drag(in);
  }

  KOKKOS_INLINE_FUNCTION FallResult operator()(const FallCase& c) const {
    const Vec3 g{0, 0, -gravity};
    const double volume = 4.0 / 3.0 * pi * c.r_e * c.r_e * c.r_p;
    const double mass = rho_particle * volume;
    const Vec3 weight = mass * g + fluidize::pressure_gradient_force(volume, rho_air * g);
    FallResult r;
    // Bisection on the fall speed s for drag(s) = |weight - buoyancy|.
    const double net = -weight.z;
    double lo = 0, hi = 1;
    while (drag(c, Vec3{0, 0, -hi}).z < net) hi *= 2;
    for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      (drag(c, Vec3{0, 0, -mid}).z < net ? lo : hi) = mid;
    }
    r.balance_speed = 0.5 * (lo + hi);
    // RK4 from rest over 16 relaxation times tau = v_t / g, 1000 steps per tau.
    const double tau = r.balance_speed / gravity;
    const double dt = tau / 1000;
    Vec3 v;
    for (int step = 0; step < 16000; ++step) {
      const Vec3 k1 = (weight + drag(c, v)) / mass;
      const Vec3 k2 = (weight + drag(c, v + 0.5 * dt * k1)) / mass;
      const Vec3 k3 = (weight + drag(c, v + 0.5 * dt * k2)) / mass;
      const Vec3 k4 = (weight + drag(c, v + dt * k3)) / mass;
      v += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    r.reached_speed = fluidize::norm(v);
    r.sideways = kx_hypot(v.x, v.y);
    return r;
  }

  KOKKOS_INLINE_FUNCTION static double kx_hypot(double a, double b) {
    return fluidize::kx::sqrt(a * a + b * b);
  }
};

// Force balance (rho_p - rho_f) V g = 1/2 C_d rho_f (pi d^2/4) v^2 with the host oracles.
double terminal_speed_oracle(double d, double r_e, double r_p, double cos_beta) {
  const ShapeOracle shape = shape_oracle(r_e, r_p, cos_beta);
  const double net = (rho_particle - rho_air) * 4.0 / 3.0 * pi * r_e * r_e * r_p * gravity;
  auto drag = [&](double v) {
    const double re = rho_air * d * v / mu_air;
    return 0.5 * hs_cd_oracle(re, shape) * rho_air * pi * d * d / 4 * v * v;
  };
  double lo = 0, hi = 100;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (drag(mid) < net ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(TerminalVelocity, FallFromRestReachesTheForceBalance) {
  struct Label {
    double d, alpha, cos_beta;
  };
  std::vector<Label> labels;
  std::vector<FallCase> cases;
  for (double d : {1e-3, 1e-4})
    for (auto [alpha, cos_beta] :
         std::vector<std::pair<double, double>>{{1.0, 1.0}, {2.5, 1.0}, {2.5, 0.0}, {0.5, 1.0}, {0.5, 0.0}}) {
      const Spheroid s = spheroid(d, alpha);
      // cos_beta = 1: symmetry axis along gravity; 0: across it (tilted off the x axis).
      const Vec3 axis = cos_beta == 1.0 ? Vec3{0, 0, 1} : fluidize::normalized(Vec3{0.6, 0.8, 0});
      labels.push_back({d, alpha, cos_beta});
      cases.push_back({d, s.r_e, s.r_p, axis});
    }
  const auto out = map_on_device<FallFromRest>(cases);
  std::printf("   d_p    alpha  axis     v_t [m/s]   Re_t     reached/v_t-1  v_t/oracle-1\n");
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const auto& c = cases[k];
    const double oracle = terminal_speed_oracle(c.d_p, c.r_e, c.r_p, labels[k].cos_beta);
    const double reached = out[k].reached_speed / out[k].balance_speed - 1;
    std::printf("%7.0e %5.2f  %-7s %11.6f %8.3f %+14.2e %+13.2e\n", c.d_p, labels[k].alpha,
                labels[k].cos_beta == 1.0 ? "along" : "across", out[k].balance_speed,
                rho_air * c.d_p * out[k].balance_speed / mu_air, reached, out[k].balance_speed / oracle - 1);
    EXPECT_LE(std::abs(reached), 5e-3) << "case " << k;
    EXPECT_LE(relative_error(out[k].balance_speed, oracle), 1e-8) << "case " << k;
    EXPECT_LE(out[k].sideways, 1e-12 * out[k].reached_speed) << "case " << k;
  }
  // Per size: [sphere, prolate along, prolate across, oblate along, oblate across]. A prolate
  // falls fastest nose-first, an oblate slowest face-first.
  for (std::size_t base : {std::size_t{0}, std::size_t{5}}) {
    EXPECT_GT(out[base + 1].balance_speed, out[base + 2].balance_speed);
    EXPECT_LT(out[base + 3].balance_speed, out[base + 4].balance_speed);
  }
}

// The fixed-bed curve a sweep's summary compares against: for Ergun/Wen-Yu below eps = 0.8 it is
// Ergun's equation itself; for Hoelzer-Sommerfeld it is the number density times the drag over
// eps, and an oblate bed (more drag at any orientation but edge-on) lies above the sphere bed.
TEST(FixedBed, PressureGradientIsTheLawsOwnCurve) {
  const double d = 1e-3, rho = 1.205, mu = 1.8e-5;
  for (double eps : {0.38, 0.45, 0.6})
    for (double U : {0.01, 0.3, 1.5}) {
      const double ergun = 150 * mu * U * (1 - eps) * (1 - eps) / (eps * eps * eps * d * d) +
                           1.75 * rho * U * U * (1 - eps) / (eps * eps * eps * d);
      const double got =
          fluidize::fixed_bed_pressure_gradient(fluidize::DragLaw::ergun_wen_yu, d / 2, d / 2, eps, U, rho, mu);
      EXPECT_LE(relative_error(got, ergun), 1e-12) << eps << " " << U;
      fluidize::DragInput in;
      in.porosity = eps;
      in.d_p = d;
      in.rho_f = rho;
      in.mu_f = mu;
      in.r_e = in.r_p = d / 2;
      in.slip = {0, 0, U / eps};
      const double n = (1 - eps) / (pi * d * d * d / 6);
      const double hs = n * norm(fluidize::hoelzer_sommerfeld_drag(in)) / eps;
      EXPECT_LE(relative_error(fluidize::fixed_bed_pressure_gradient(fluidize::DragLaw::hoelzer_sommerfeld, d / 2,
                                                                     d / 2, eps, U, rho, mu),
                               hs),
                1e-12);
      const double oblate_r_e = 0.5 * d * std::cbrt(1 / 0.5), oblate_r_p = 0.5 * oblate_r_e;  // alpha 0.5, same volume
      EXPECT_GT(fluidize::fixed_bed_pressure_gradient(fluidize::DragLaw::hoelzer_sommerfeld, oblate_r_e, oblate_r_p,
                                                      eps, U, rho, mu),
                hs);
    }
}

}  // namespace
