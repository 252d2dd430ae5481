// The Hertz-Mindlin law against Hertz impact theory, the Mindlin loading curve and the
// invariances a contact law must have. Every evaluation runs on TEST_EXECSPACE.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "core/constants.hpp"
#include "core/quaternion.hpp"
#include "kernels/laws/contact_load_lanes.hpp"
#include "kernels/laws/hertz_mindlin.hpp"
#include "tests/test_harness.hpp"

namespace {

using fluidize::pi;

using fluidize::ContactResponse;
using fluidize::HertzMindlin;
using fluidize::Material;
using fluidize::Vec3;

constexpr double density = 1349.5;

Material test_material(double normal_damping, double tangential_damping) {
  Material m;
  m.youngs_modulus = 1e7;
  m.poisson_ratio = 0.3;
  m.friction = 0.3;
  m.rolling_friction = 2e-6;
  m.normal_damping = normal_damping;
  m.tangential_damping = tangential_damping;
  return m;
}

// docs/model.md section 3, written out here independently of the law's members.
double e_star(const Material& m) { return m.youngs_modulus / (2 * (1 - m.poisson_ratio * m.poisson_ratio)); }
double hertz_force(const Material& m, double radius, double overlap) {
  return 4.0 / 3.0 * e_star(m) * std::sqrt(radius) * std::pow(overlap, 1.5);
}
double slip_limit(const Material& m, double overlap) {
  return m.friction * (2 - m.poisson_ratio) / (2 * (1 - m.poisson_ratio)) * overlap;
}
double sphere_mass(double radius) { return density * 4.0 / 3.0 * pi * radius * radius * radius; }
double relative_error(double value, double reference) { return std::abs(value / reference - 1); }

// ---------------------------------------------------------------------------------------------
// Point evaluations: a batch of independent contact states through the law on the device.

struct ContactInput {
  double overlap = 0, radius = 0, mass = 0;
  Vec3 n, v_rel, w_rel, history;
  double dt = 0;
};

std::vector<ContactResponse> evaluate_on_device(const HertzMindlin& law,
                                                const std::vector<ContactInput>& inputs) {
  const int count = static_cast<int>(inputs.size());
  Kokkos::View<ContactInput*, TestMemSpace> in("inputs", count);
  Kokkos::View<ContactResponse*, TestMemSpace> out("responses", count);
  auto in_host = Kokkos::create_mirror_view(in);
  for (int k = 0; k < count; ++k) in_host(k) = inputs[k];
  Kokkos::deep_copy(in, in_host);
  Kokkos::parallel_for(
      Kokkos::RangePolicy<TestExecSpace>(0, count), KOKKOS_LAMBDA(const int k) {
        const ContactInput c = in(k);
        out(k) = law.evaluate(c.overlap, c.radius, c.mass, c.n, c.v_rel, c.w_rel, c.history, c.dt);
      });
  auto out_host = Kokkos::create_mirror_view(out);
  Kokkos::deep_copy(out_host, out);
  return std::vector<ContactResponse>(out_host.data(), out_host.data() + count);
}

// ---------------------------------------------------------------------------------------------
// Head-on impacts integrated with RK4 on the law's force, one impact per device thread.

struct ImpactCase {
  int axis = 0;       // the normal is +e_axis
  int wall = 0;       // 1: sphere i against a flat wall (j fixed, m_ij = m, R* = R)
  int damped = 0;     // 1: the law with c_n = 0.3, else c_n = 0
  double radius = 0;  // sphere radius [m]
  double mass = 0;    // sphere mass [kg]
  double speed = 0;   // approach speed v0 [m/s]
  double step = 0;    // RK4 step [s]
};
struct ImpactResult {
  double contact_time = 0, max_overlap = 0, restitution = 0;
  int steps = 0;
};
// For a wall, xj is the point of the wall plane on the normal through i and stays put.
struct TwoBody {
  Vec3 xi, vi, xj, vj;
};

struct HeadOnImpact {
  HertzMindlin elastic_law, damped_law;
  Kokkos::View<const ImpactCase*, TestMemSpace> cases;
  Kokkos::View<ImpactResult*, TestMemSpace> results;

  static constexpr int max_steps = 40000;

  KOKKOS_INLINE_FUNCTION double overlap(const ImpactCase& c, const TwoBody& s, Vec3& n) const {
    if (c.wall) {
      n = unit_axis_device(c.axis);
      return c.radius - dot(s.xj - s.xi, n);
    }
    const Vec3 d = s.xj - s.xi;
    const double dist = fluidize::norm(d);
    n = d / dist;
    return 2 * c.radius - dist;
  }

  // Time derivative of the state: (v, a) packed into the same struct.
  KOKKOS_INLINE_FUNCTION TwoBody rate(const ImpactCase& c, const TwoBody& s) const {
    const double m = c.mass;
    Vec3 n;
    const double delta = overlap(c, s, n);
    Vec3 f;
    if (delta > 0) {
      const HertzMindlin& law = c.damped ? damped_law : elastic_law;
      const double r_star = c.wall ? c.radius : 0.5 * c.radius;
      const double m_star = c.wall ? m : 0.5 * m;
      f = law.evaluate(delta, r_star, m_star, n, s.vj - s.vi, Vec3{}, Vec3{}, 0.0).force_i;
    }
    TwoBody d;
    d.xi = s.vi;
    d.vi = f / m;
    if (!c.wall) {
      d.xj = s.vj;
      d.vj = -f / m;
    }
    return d;
  }

  KOKKOS_INLINE_FUNCTION static TwoBody advanced(const TwoBody& s, const TwoBody& d, double h) {
    return {s.xi + h * d.xi, s.vi + h * d.vi, s.xj + h * d.xj, s.vj + h * d.vj};
  }

  KOKKOS_INLINE_FUNCTION static Vec3 unit_axis_device(int k) {
    Vec3 e;
    e[k] = 1;
    return e;
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int k) const {
    const ImpactCase c = cases(k);
    const Vec3 e = unit_axis_device(c.axis);
    TwoBody s;  // touching at t = 0, closing at v0
    if (c.wall) {
      s.xj = c.radius * e;
      s.vi = c.speed * e;
    } else {
      s.xj = 2 * c.radius * e;
      s.vi = 0.5 * c.speed * e;
      s.vj = -0.5 * c.speed * e;
    }
    const double h = c.step;
    ImpactResult r;
    Vec3 n;
    double delta_old = 0;
    double vn_old = -c.speed;
    for (int step = 1; step <= max_steps; ++step) {
      const TwoBody k1 = rate(c, s);
      const TwoBody k2 = rate(c, advanced(s, k1, 0.5 * h));
      const TwoBody k3 = rate(c, advanced(s, k2, 0.5 * h));
      const TwoBody k4 = rate(c, advanced(s, k3, h));
      s.xi += h / 6 * (k1.xi + 2 * k2.xi + 2 * k3.xi + k4.xi);
      s.vi += h / 6 * (k1.vi + 2 * k2.vi + 2 * k3.vi + k4.vi);
      s.xj += h / 6 * (k1.xj + 2 * k2.xj + 2 * k3.xj + k4.xj);
      s.vj += h / 6 * (k1.vj + 2 * k2.vj + 2 * k3.vj + k4.vj);
      const double delta = overlap(c, s, n);
      const double vn = dot(s.vj - s.vi, n);
      r.max_overlap = kx_max(r.max_overlap, delta);
      r.steps = step;
      if (delta <= 0) {  // left the contact during this step: interpolate to delta = 0
        const double frac = delta_old / (delta_old - delta);
        r.contact_time = (step - 1 + frac) * h;
        r.restitution = (vn_old + frac * (vn - vn_old)) / c.speed;
        break;
      }
      delta_old = delta;
      vn_old = vn;
    }
    results(k) = r;
  }

  KOKKOS_INLINE_FUNCTION static double kx_max(double a, double b) { return a > b ? a : b; }
};

struct ImpactTheory {
  double contact_time, max_overlap;
};
// Hertz impact of two elastic bodies (Johnson, Contact Mechanics, 11.2).
ImpactTheory hertz_impact(double m_star, double r_star, double estar, double v0) {
  const double max_overlap = std::pow(15 * m_star * v0 * v0 / (16 * estar * std::sqrt(r_star)), 0.4);
  return {2.868 * std::pow(m_star * m_star / (r_star * estar * estar * v0), 0.2), max_overlap};
}
// The same contact time from the exact integral: t_c = 2 (delta_max / v0) int_0^1 dx / sqrt(1 - x^(5/2))
// = (delta_max / v0) (4/5) B(2/5, 1/2).
double hertz_contact_time_exact(double max_overlap, double v0) {
  const double beta = std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  return 0.8 * beta * max_overlap / v0;
}

// Restitution of the normal law made dimensionless (delta in units of (m_ij v0^2 / k)^(2/5),
// k = (4/3) E* sqrt(R*), time in that length over v0): x'' = -(x^(3/2) + sqrt(6) c_n x^(1/4) x'),
// x(0) = 0, x'(0) = 1. No v0, m or R is left, which is why e depends on c_n alone. Host RK4.
double restitution_oracle(double c_n, bool clipped, double h) {
  const double c = std::sqrt(6.0) * c_n;
  auto accel = [&](double x, double v) {
    const double xp = x > 0 ? x : 0;
    const double f = std::pow(xp, 1.5) + c * std::pow(xp, 0.25) * v;
    return -(clipped && f < 0 ? 0 : f);
  };
  double x = 0, v = 1;
  for (int step = 0; step < 100000000; ++step) {
    const double k1x = v, k1v = accel(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
    const double x_new = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double v_new = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (step > 0 && x_new <= 0) {
      const double frac = x / (x - x_new);
      return -(v + frac * (v_new - v));
    }
    x = x_new;
    v = v_new;
  }
  return -1;
}

struct ImpactRun {
  std::vector<ImpactCase> cases;
  std::vector<ImpactResult> results;
};

ImpactRun run_impacts(int damped) {
  const Material elastic_material = test_material(0, 0);
  const double estar = e_star(elastic_material);
  ImpactRun run;
  for (int axis = 0; axis < 3; ++axis)
    for (int wall = 0; wall < 2; ++wall)
      for (double radius : {0.5e-3, 25e-6})
        for (double speed : {0.01, 0.1, 1.0}) {
          const double m = sphere_mass(radius);
          ImpactCase c{axis, wall, damped, radius, m, speed, 0};
          const auto theory = hertz_impact(wall ? m : m / 2, wall ? radius : radius / 2, estar, speed);
          c.step = 1e-4 * theory.contact_time;
          run.cases.push_back(c);
        }
  const int count = static_cast<int>(run.cases.size());
  Kokkos::View<ImpactCase*, TestMemSpace> cases("impact_cases", count);
  Kokkos::View<ImpactResult*, TestMemSpace> results("impact_results", count);
  auto cases_host = Kokkos::create_mirror_view(cases);
  for (int k = 0; k < count; ++k) cases_host(k) = run.cases[k];
  Kokkos::deep_copy(cases, cases_host);
  const HeadOnImpact impact{HertzMindlin(elastic_material), HertzMindlin(test_material(0.3, 0)), cases,
                            results};
  Kokkos::parallel_for(Kokkos::RangePolicy<TestExecSpace>(0, count), impact);
  auto results_host = Kokkos::create_mirror_view(results);
  Kokkos::deep_copy(results_host, results);
  run.results.assign(results_host.data(), results_host.data() + count);
  return run;
}

TEST(HertzMindlinImpact, ElasticMatchesHertzTheoryAlongEachAxis) {
  const double estar = e_star(test_material(0, 0));
  const ImpactRun run = run_impacts(0);
  double worst_time = 0, worst_time_exact = 0, worst_overlap = 0, worst_restitution = 0;
  for (std::size_t k = 0; k < run.cases.size(); ++k) {
    const ImpactCase& c = run.cases[k];
    const ImpactResult& r = run.results[k];
    const double m = sphere_mass(c.radius);
    const auto theory = hertz_impact(c.wall ? m : m / 2, c.wall ? c.radius : c.radius / 2, estar, c.speed);
    ASSERT_GT(r.contact_time, 0) << "no rebound, case " << k;
    worst_time = std::max(worst_time, relative_error(r.contact_time, theory.contact_time));
    worst_time_exact =
        std::max(worst_time_exact,
                 relative_error(r.contact_time, hertz_contact_time_exact(theory.max_overlap, c.speed)));
    worst_overlap = std::max(worst_overlap, relative_error(r.max_overlap, theory.max_overlap));
    worst_restitution = std::max(worst_restitution, std::abs(r.restitution - 1));
  }
  EXPECT_LT(worst_time, 5e-3);
  EXPECT_LT(worst_time_exact, 1e-8);
  EXPECT_LT(worst_overlap, 1e-6);
  EXPECT_LT(worst_restitution, 1e-8);
  std::printf(
      "elastic impacts (%zu): worst rel. error t_c %.2e (2.868 formula) %.2e (exact integral), "
      "delta_max %.2e, |e - 1| %.2e\n",
      run.cases.size(), worst_time, worst_time_exact, worst_overlap, worst_restitution);
}

TEST(HertzMindlinImpact, DampedRestitutionDependsOnDampingAlone) {
  const double e_clipped = restitution_oracle(0.3, true, 2e-5);
  const double e_unclipped = restitution_oracle(0.3, false, 2e-5);
  // The oracle's own step error: halving h must not move it.
  EXPECT_NEAR(restitution_oracle(0.3, true, 1e-5), e_clipped, 1e-7);
  EXPECT_NEAR(restitution_oracle(0.3, false, 1e-5), e_unclipped, 1e-7);
  EXPECT_NEAR(e_clipped, 0.42, 0.005);
  EXPECT_NEAR(e_unclipped, 0.34, 0.005);
  const ImpactRun run = run_impacts(1);
  double e_min = 1, e_max = 0, worst = 0;
  for (std::size_t k = 0; k < run.cases.size(); ++k) {
    const double e = run.results[k].restitution;
    ASSERT_GT(run.results[k].contact_time, 0) << "no rebound, case " << k;
    e_min = std::min(e_min, e);
    e_max = std::max(e_max, e);
    worst = std::max(worst, relative_error(e, e_clipped));
  }
  EXPECT_LT((e_max - e_min) / e_min, 1e-6) << "restitution varies with speed, size, axis or wall";
  EXPECT_LT(worst, 1e-5);
  std::printf(
      "c_n = 0.3: e in [%.8f, %.8f] over %zu impacts; oracle e = %.8f clipped, %.8f unclipped; "
      "worst rel. deviation from the oracle %.2e\n",
      e_min, e_max, run.cases.size(), e_clipped, e_unclipped, worst);
  std::printf("c_n = 0.3: relative spread of e over speed, size, axis and wall %.2e\n",
              (e_max - e_min) / e_min);
}

// ---------------------------------------------------------------------------------------------
// Tangential loading at a fixed overlap: a constant slip rate, the history fed back every step.

struct LoadingCase {
  Vec3 n, v_t;
};

struct TangentialLoading {
  HertzMindlin law;
  double overlap, radius, mass, dt;
  Kokkos::View<const LoadingCase*, TestMemSpace> cases;
  Kokkos::View<ContactResponse**, TestMemSpace> responses;  // (case, step)

  KOKKOS_INLINE_FUNCTION void operator()(const int k) const {
    Vec3 history;
    for (int step = 0; step < static_cast<int>(responses.extent(1)); ++step) {
      const ContactResponse r =
          law.evaluate(overlap, radius, mass, cases(k).n, cases(k).v_t, Vec3{}, history, dt);
      history = r.tangential_displacement;
      responses(k, step) = r;
    }
  }
};

TEST(HertzMindlinTangential, LoadingFollowsMindlinCurveThenSlides) {
  const Material material = test_material(0, 0);
  const double radius = 0.5e-3, overlap = 1e-6, mass = sphere_mass(radius), dt = 1e-6;
  const double f_cn = hertz_force(material, radius, overlap);
  const double limit = slip_limit(material, overlap);
  constexpr int stick_steps = 100;  // |delta_t| reaches delta_t,max after this many steps
  constexpr int steps = 160;
  const double speed = limit / (stick_steps * dt);

  const std::vector<LoadingCase> cases = {
      {{1, 0, 0}, {0, speed, 0}},
      {{0, 1, 0}, {0, 0, -speed}},
      {{0, 0, 1}, {speed, 0, 0}},
      {fluidize::normalized(Vec3{1, 2, 2}), speed * fluidize::normalized(Vec3{2, -1, 0})},
  };
  const int count = static_cast<int>(cases.size());
  Kokkos::View<LoadingCase*, TestMemSpace> cases_dev("loading_cases", count);
  Kokkos::View<ContactResponse**, TestMemSpace> responses("loading_responses", count, steps);
  auto cases_host = Kokkos::create_mirror_view(cases_dev);
  for (int k = 0; k < count; ++k) cases_host(k) = cases[k];
  Kokkos::deep_copy(cases_dev, cases_host);
  Kokkos::parallel_for(
      Kokkos::RangePolicy<TestExecSpace>(0, count),
      TangentialLoading{HertzMindlin(material), overlap, radius, mass, dt, cases_dev, responses});
  auto r = Kokkos::create_mirror_view(responses);
  Kokkos::deep_copy(r, responses);

  double worst_curve = 0, worst_limit = 0;
  for (int k = 0; k < count; ++k) {
    const Vec3 n = cases[k].n;
    for (int step = 0; step < steps; ++step) {
      const ContactResponse& c = r(k, step);
      const Vec3 f_t = c.force_i - dot(c.force_i, n) * n;
      const double f = fluidize::norm(f_t);
      EXPECT_NEAR(fluidize::norm(f_t - c.tangential_force_i), 0, 1e-12 * f_cn);
      EXPECT_NEAR(dot(c.tangential_displacement, n), 0, 1e-12 * limit);
      EXPECT_NEAR(c.normal_force, f_cn, 1e-12 * f_cn);
      // j's material point slips along v_t; friction on j opposes it, so i is dragged along v_t.
      EXPECT_GT(dot(c.force_i, cases[k].v_t), 0) << "case " << k << " step " << step;
      const int loaded = step + 1;
      if (loaded < stick_steps) {
        const double ratio = static_cast<double>(loaded) / stick_steps;
        const double mindlin = material.friction * f_cn * (1 - std::pow(1 - ratio, 1.5));
        worst_curve = std::max(worst_curve, relative_error(f, mindlin));
        EXPECT_FALSE(c.sliding) << "case " << k << " step " << step;
        EXPECT_NEAR(fluidize::norm(c.tangential_displacement), ratio * limit, 1e-12 * limit);
      } else {
        worst_limit = std::max(worst_limit, relative_error(f, material.friction * f_cn));
        EXPECT_NEAR(fluidize::norm(c.tangential_displacement), limit, 1e-12 * limit);
        if (loaded > stick_steps) {
          EXPECT_TRUE(c.sliding) << "case " << k << " step " << step;
        }
      }
    }
  }
  EXPECT_LT(worst_curve, 1e-12);
  EXPECT_LT(worst_limit, 1e-12);
  std::printf("Mindlin loading: worst rel. error %.2e on the curve, %.2e at the Coulomb limit\n", worst_curve,
              worst_limit);
}

// A spheroid-like rotation of the whole configuration, used to turn normals and to test invariance.
Vec3 turned(Vec3 v, Vec3 axis, double angle) {
  return fluidize::rotate(fluidize::axis_angle(fluidize::normalized(axis), angle), v);
}

TEST(HertzMindlinTangential, HistoryTurnsIntoNewTangentPlaneKeepingItsLength) {
  const Material material = test_material(0.3, 0.3);
  const double radius = 0.5e-3, overlap = 1e-6, mass = sphere_mass(radius);
  const double limit = slip_limit(material, overlap);
  const Vec3 n_old = fluidize::normalized(Vec3{0.3, -0.4, 0.87});
  const Vec3 in_plane = fluidize::normalized(cross(n_old, Vec3{1, 0, 0}));
  std::vector<ContactInput> inputs;
  std::vector<Vec3> normals;
  for (double angle_deg : {5.0, 30.0, 60.0, 85.0})
    for (Vec3 axis : {in_plane, cross(n_old, in_plane), Vec3{1, 1, 0}}) {
      const Vec3 n_new = turned(n_old, axis, angle_deg * pi / 180);
      normals.push_back(n_new);
      // dt = 0: no new slip, so the output is the turned history alone.
      inputs.push_back({overlap, radius, mass, n_new, Vec3{}, Vec3{}, 0.6 * limit * in_plane, 0.0});
    }
  const auto out = evaluate_on_device(HertzMindlin(material), inputs);
  const double f_expected =
      material.friction * hertz_force(material, radius, overlap) * (1 - std::pow(0.4, 1.5));
  double worst_length = 0, worst_plane = 0, worst_force = 0;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const Vec3 d = out[k].tangential_displacement;
    const Vec3 h = inputs[k].history;
    const Vec3 projected = h - dot(h, normals[k]) * normals[k];
    worst_length = std::max(worst_length, relative_error(fluidize::norm(d), fluidize::norm(h)));
    worst_plane = std::max(worst_plane, std::abs(dot(d, normals[k])) / fluidize::norm(h));
    EXPECT_GT(dot(d, projected), 0.999999999 * fluidize::norm(d) * fluidize::norm(projected)) << "k = " << k;
    worst_force =
        std::max(worst_force, relative_error(fluidize::norm(out[k].tangential_force_i), f_expected));
    EXPECT_FALSE(out[k].sliding);
  }
  EXPECT_LT(worst_length, 1e-14);
  EXPECT_LT(worst_plane, 1e-14);
  EXPECT_LT(worst_force, 1e-12);
}

TEST(HertzMindlinTangential, HistoryBeyondTheLimitIsCapped) {
  const Material material = test_material(0.3, 0.3);
  const double radius = 0.5e-3, overlap = 1e-6, mass = sphere_mass(radius);
  const double limit = slip_limit(material, overlap);
  const Vec3 n{0, 0, 1};
  const Vec3 history{3 * limit, -4 * limit, 0};  // the overlap has shrunk since it was stored
  const auto out =
      evaluate_on_device(HertzMindlin(material), {{overlap, radius, mass, n, {}, {}, history, 0.0}});
  EXPECT_TRUE(out[0].sliding);
  EXPECT_NEAR(fluidize::norm(out[0].tangential_displacement), limit, 1e-14 * limit);
  EXPECT_NEAR(out[0].tangential_displacement.x, 0.6 * limit, 1e-14 * limit);
  const double coulomb = material.friction * hertz_force(material, radius, overlap);
  EXPECT_NEAR(fluidize::norm(out[0].tangential_force_i), coulomb, 1e-12 * coulomb);
}

TEST(HertzMindlinDamping, DashpotsOpposeRelativeMotionAndNeverPull) {
  const Material material = test_material(0.3, 0.3);
  const double radius = 0.3e-3, overlap = 2e-6, mass = 0.5 * sphere_mass(radius), u = 0.05;
  const double estar = e_star(material);
  const double f_cn = hertz_force(material, radius, overlap);
  const double gamma_n = 0.3 * std::sqrt(8 * mass * estar * std::sqrt(radius * overlap));
  const double gamma_t = 0.3 * std::sqrt(6 * 0.3 * mass * f_cn / slip_limit(material, overlap));
  const Vec3 n = fluidize::normalized(Vec3{-1, 2, 0.5});
  const Vec3 t = fluidize::normalized(cross(n, Vec3{0, 0, 1}));
  const double fast = 2 * f_cn / gamma_n;  // separation speed at which the dashpot exceeds the spring
  const std::vector<ContactInput> inputs = {
      {overlap, radius, mass, n, -u * n, {}, {}, 0.0},    // approaching
      {overlap, radius, mass, n, u * n, {}, {}, 0.0},     // separating slowly
      {overlap, radius, mass, n, fast * n, {}, {}, 0.0},  // separating fast: clipped
      {overlap, radius, mass, n, u * t, {}, {}, 0.0},     // pure slip at zero spring length
  };
  const auto out = evaluate_on_device(HertzMindlin(material), inputs);
  ASSERT_LT(u * gamma_n, f_cn);
  EXPECT_NEAR(out[0].normal_force, f_cn + gamma_n * u, 1e-12 * f_cn);
  EXPECT_NEAR(out[1].normal_force, f_cn - gamma_n * u, 1e-12 * f_cn);
  EXPECT_EQ(out[2].normal_force, 0.0);
  // Only round-off of v_t (which should be zero) may remain: no pull along n.
  EXPECT_LT(fluidize::norm(out[2].force_i), 1e-12 * f_cn) << "a contact must not pull the spheres together";
  for (int k = 0; k < 4; ++k) {
    // Power of the pair force on the relative motion: -f_i . v_rel (j gets -f_i).
    const double power = -dot(out[k].force_i, inputs[k].v_rel);
    if (k == 0) {
      EXPECT_LT(power, 0) << "approach: the contact must decelerate the spheres";
    }
    if (k == 3) {
      EXPECT_LT(power, 0) << "slip at zero displacement: only the dashpot acts and dissipates";
      EXPECT_NEAR(fluidize::norm(out[k].tangential_force_i), gamma_t * u, 1e-12 * gamma_t * u);
    }
  }
}

TEST(HertzMindlinRolling, TorqueOpposesRelativeRotationWithMagnitudeMuRFn) {
  const HertzMindlin law(test_material(0.3, 0.3));
  const Material material = test_material(0.3, 0.3);
  const double radius = 0.5e-3, overlap = 1e-6, mass = sphere_mass(radius), dt = 1e-5;
  const double f_cn = hertz_force(material, radius, overlap);
  const Vec3 n = fluidize::normalized(Vec3{0.2, 0.1, -1});
  std::vector<ContactInput> inputs;
  // Relative rotations of >= 1e4 rest angles per step (full torque), then near and at rest.
  for (Vec3 w : {Vec3{30, 0, 0}, Vec3{0, -2, 0}, Vec3{0, 0, 1e3}, Vec3{1, -2, 3}, Vec3{1e-4, 0, 0},
                 Vec3{0, 3e-4, -4e-4}, Vec3{}})
    inputs.push_back({overlap, radius, mass, n, {}, w, {}, dt});
  inputs.push_back({overlap, radius, mass, n, {}, Vec3{1e-3, 0, 0}, {}, 0.0});  // dt = 0
  const auto out = evaluate_on_device(law, inputs);
  const double full = material.rolling_friction * f_cn;
  for (int k = 0; k < 6; ++k) {
    const Vec3 m = out[k].rolling_torque_i;
    const Vec3 w = inputs[k].w_rel;
    const double turn = fluidize::norm(w) * dt;
    const double expected =
        full * turn / std::sqrt(turn * turn + law.rolling_rest_angle * law.rolling_rest_angle);
    if (k < 4) {
      EXPECT_NEAR(fluidize::norm(m), full, 1e-8 * full) << "k = " << k;
    }
    EXPECT_NEAR(fluidize::norm(m), expected, 1e-12 * full) << "k = " << k;
    EXPECT_NEAR(dot(m, w), -fluidize::norm(m) * fluidize::norm(w), 1e-12 * full * fluidize::norm(w));
  }
  EXPECT_NEAR(fluidize::norm(out[4].rolling_torque_i), full / std::sqrt(2.0), 1e-12 * full);
  EXPECT_EQ(fluidize::norm(out[6].rolling_torque_i), 0.0);
  EXPECT_EQ(fluidize::norm(out[7].rolling_torque_i), 0.0);
}

TEST(HertzMindlinRobustness, TinyOverlapsAndZeroHistoryStayFinite) {
  const HertzMindlin law(test_material(0.3, 0.3));
  const double radius = 0.5e-3, mass = sphere_mass(radius);
  const Vec3 n{0, 1, 0};
  std::vector<ContactInput> inputs;
  for (double overlap : {1e-12, 1e-30, 1e-300, 1e-310, 5e-324})
    for (Vec3 history : {Vec3{}, Vec3{1e-7, 0, 0}, Vec3{0, 1e-7, 0}})
      for (Vec3 v : {Vec3{}, Vec3{0.1, -0.2, 0.3}})
        for (Vec3 w : {Vec3{}, Vec3{0, 0, 5}})
          inputs.push_back({overlap, radius, mass, n, v, w, history, 1e-6});
  const auto out = evaluate_on_device(law, inputs);
  for (std::size_t k = 0; k < out.size(); ++k) {
    const ContactResponse& r = out[k];
    for (double x : {r.force_i.x, r.force_i.y, r.force_i.z, r.rolling_torque_i.x, r.rolling_torque_i.y,
                     r.rolling_torque_i.z, r.tangential_displacement.x, r.tangential_displacement.y,
                     r.tangential_displacement.z, r.normal_force})
      ASSERT_TRUE(std::isfinite(x)) << "input " << k;
    EXPECT_LE(fluidize::norm(r.tangential_displacement), law.slip_ratio * inputs[k].overlap * (1 + 1e-14));
    EXPECT_GE(r.normal_force, 0.0);
  }
}

// Newton's third law and frame independence: the law is a function of the relative state.
TEST(HertzMindlinInvariance, SwappingBodiesAndRotatingTheFrame) {
  const HertzMindlin law(test_material(0.3, 0.3));
  const double radius = 0.4e-3, overlap = 1.5e-6, mass = 0.5 * sphere_mass(radius), dt = 2e-6;
  const double limit = law.slip_ratio * overlap;
  const Vec3 n = fluidize::normalized(Vec3{0.6, -0.3, 0.74});
  const Vec3 v{0.02, -0.01, -0.015}, w{3, 1, -2};
  const Vec3 h = 0.3 * limit * fluidize::normalized(cross(n, Vec3{0, 1, 0})) + 0.05 * limit * n;
  const Vec3 axis{1, -2, 0.5};
  const double angle = 1.1;
  const std::vector<ContactInput> inputs = {
      {overlap, radius, mass, n, v, w, h, dt},
      {overlap, radius, mass, -n, -v, -w, -h, dt},
      {overlap, radius, mass, turned(n, axis, angle), turned(v, axis, angle), turned(w, axis, angle),
       turned(h, axis, angle), dt},
  };
  const auto out = evaluate_on_device(law, inputs);
  const double f = fluidize::norm(out[0].force_i);
  const double m = fluidize::norm(out[0].rolling_torque_i);
  ASSERT_GT(fluidize::norm(out[0].tangential_force_i), 0.1 * law.friction * out[0].normal_force);
  EXPECT_LT(fluidize::norm(out[1].force_i + out[0].force_i), 1e-14 * f);
  EXPECT_LT(fluidize::norm(out[1].rolling_torque_i + out[0].rolling_torque_i), 1e-14 * m);
  EXPECT_LT(fluidize::norm(out[1].tangential_displacement + out[0].tangential_displacement), 1e-14 * limit);
  EXPECT_LT(fluidize::norm(out[2].force_i - turned(out[0].force_i, axis, angle)), 1e-13 * f);
  EXPECT_LT(fluidize::norm(out[2].rolling_torque_i - turned(out[0].rolling_torque_i, axis, angle)),
            1e-13 * m);
  EXPECT_LT(
      fluidize::norm(out[2].tangential_displacement - turned(out[0].tangential_displacement, axis, angle)),
      1e-13 * limit);
}

}  // namespace

// ---- the law for several contacts in SIMD lanes (host) ----
#if FLUIDIZE_HOST_LANES
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(Vec3 a, Vec3 b) { return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z); }

struct LawInput {
  double overlap, radius, mass;
  Vec3 normal, point, r, v_i, v_j, w_i, w_j, tangential;
};

}  // namespace

// Each lane must give contact_load's bits whatever shares its register: sticking and sliding
// contacts, no history and no slip (|delta_t| = 0), history along the normal, a fast separation
// that the clip at zero force decides, no relative rotation.
TEST(HertzMindlinLanes, LanesEqualTheScalarLawBitwise) {
  namespace lanes = fluidize::lanes;
  const HertzMindlin law(test_material(0.3, 0.3));
  const double dt = 2e-6, R = 5e-4;
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> unit(-1, 1), fraction(0, 1);
  auto random_vec = [&](double scale) { return scale * Vec3{unit(rng), unit(rng), unit(rng)}; };
  std::vector<LawInput> contacts;
  int kinds[5] = {0, 0, 0, 0, 0};
  for (int c = 0; c < 400; ++c) {
    LawInput in;
    in.overlap = R * std::pow(10.0, -5 + 3 * fraction(rng));
    in.radius = R * (0.3 + fraction(rng));
    in.mass = 1e-7 * (0.5 + fraction(rng));
    in.normal = fluidize::normalized(random_vec(1));
    in.r = (2 * R - in.overlap) * in.normal;
    in.point = 0.5 * in.r + random_vec(1e-3 * R);
    in.v_i = random_vec(0.1), in.v_j = random_vec(0.1);
    in.w_i = random_vec(50), in.w_j = random_vec(50);
    const double limit = slip_limit(test_material(0.3, 0.3), in.overlap);
    const int kind = c % 5;
    ++kinds[kind];
    if (kind == 0) in.tangential = random_vec(0.3 * limit);  // sticking
    if (kind == 1) in.tangential = random_vec(3 * limit);    // sliding
    if (kind == 2) in.v_i = in.v_j, in.w_i = in.w_j = Vec3{}, in.tangential = Vec3{};  // no slip, no history
    if (kind == 3) in.tangential = 0.5 * limit * in.normal;  // along n: no tangent direction survives
    if (kind == 4) in.v_j = in.v_i + 10.0 * in.normal, in.w_j = in.w_i;  // separating fast: clipped to 0
    contacts.push_back(in);
  }
  std::shuffle(contacts.begin(), contacts.end(), rng);
  int compared = 0, sliding = 0, clipped = 0;
  for (size_t first = 0; first + lanes::width <= contacts.size(); first += lanes::width) {
    fluidize::contact_lanes::ContactInput c;
    for (int k = 0; k < lanes::width; ++k) {
      const LawInput& in = contacts[first + k];
      c.overlap[k] = in.overlap, c.radius[k] = in.radius, c.effective_mass[k] = in.mass;
      lanes::set_lane(c.normal, k, in.normal), lanes::set_lane(c.point, k, in.point), lanes::set_lane(c.r, k, in.r);
      lanes::set_lane(c.v_i, k, in.v_i), lanes::set_lane(c.v_j, k, in.v_j);
      lanes::set_lane(c.w_i, k, in.w_i), lanes::set_lane(c.w_j, k, in.w_j);
      lanes::set_lane(c.tangential, k, in.tangential);
    }
    const fluidize::contact_lanes::LoadLanes got = fluidize::contact_loads(law, c, dt);
    for (int k = 0; k < lanes::width; ++k) {
      const LawInput& in = contacts[first + k];
      Vec3 spring = in.tangential;
      const fluidize::PairLoad want = fluidize::contact_load(law, in.overlap, in.radius, in.normal, in.point, in.r,
                                                             in.mass, in.v_i, in.v_j, in.w_i, in.w_j, spring, dt);
      const ContactResponse full = law.evaluate(in.overlap, in.radius, in.mass, in.normal,
                                                in.v_j + fluidize::cross(in.w_j, in.point - in.r) - in.v_i -
                                                    fluidize::cross(in.w_i, in.point),
                                                in.w_i - in.w_j, in.tangential, dt);
      EXPECT_TRUE(same_bits(lanes::lane(got.force_i, k), want.force_i)) << "contact " << first + k;
      EXPECT_TRUE(same_bits(lanes::lane(got.torque_i, k), want.torque_i)) << "contact " << first + k;
      EXPECT_TRUE(same_bits(lanes::lane(got.torque_j, k), want.torque_j)) << "contact " << first + k;
      EXPECT_TRUE(same_bits(lanes::lane(c.tangential, k), spring)) << "contact " << first + k;
      sliding += full.sliding;
      clipped += full.normal_force == 0;
      ++compared;
    }
  }
  std::printf("[ lanes ] width %d: %d contacts compared bitwise, %d sliding, %d clipped\n", lanes::width, compared,
              sliding, clipped);
  EXPECT_GT(sliding, compared / 10);
  EXPECT_GT(clipped, compared / 10);
  EXPECT_GT(compared - sliding, compared / 3);
}
#endif
