// Free rigid-body rotation (DLM / NO_SQUISH splitting) against the invariants of a torque-free
// top, a fine RK4 solution of Euler's equations and the analytic precession of a symmetric top.
// The splitting runs on TEST_EXECSPACE, one top per device thread.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <type_traits>
#include <vector>

#include "core/shape.hpp"
#include "core/small_angle.hpp"
#include "kernels/kick_and_drift.hpp"
#include "kernels/laws/rigid_rotation.hpp"
#include "tests/test_harness.hpp"

namespace {

using fluidize::Mat3;
using fluidize::Quat;
using fluidize::Vec3;

struct TopCase {
  Vec3 inertia;           // principal moments, body frame [kg m^2]
  Quat orientation;       // initial q
  Vec3 angular_momentum;  // L, space frame, fixed (no torque)
  double dt = 0;
  int steps = 0;
};
struct TopResult {
  Quat orientation;                    // q after all steps
  double max_energy_error = 0;         // max |T - T0| / T0
  double mean_energy_error_first = 0;  // mean (T - T0) / T0 over the first tenth of the steps
  double mean_energy_error_last = 0;   // ... and over the last tenth
  double max_norm_error = 0;           // max ||q| - 1|
  double max_momentum_error = 0;       // max ||L_body| - |L|| / |L|
};

KOKKOS_INLINE_FUNCTION double kinetic_energy(Quat q, Vec3 l, Vec3 inertia) {
  return 0.5 * dot(l, fluidize::angular_velocity_space(q, l, inertia));
}

struct FreeTop {
  Kokkos::View<const TopCase*, TestMemSpace> cases;
  Kokkos::View<TopResult*, TestMemSpace> results;

  KOKKOS_INLINE_FUNCTION void operator()(const int k) const {
    const TopCase c = cases(k);
    const double l_norm = fluidize::norm(c.angular_momentum);
    const double e0 = kinetic_energy(c.orientation, c.angular_momentum, c.inertia);
    const int window = c.steps / 10;
    TopResult r;
    Quat q = c.orientation;
    for (int step = 1; step <= c.steps; ++step) {
      q = fluidize::rotate_free(q, c.angular_momentum, c.inertia, c.dt);
      const double error = kinetic_energy(q, c.angular_momentum, c.inertia) / e0 - 1;
      r.max_energy_error = fmax_(r.max_energy_error, error < 0 ? -error : error);
      if (step <= window) r.mean_energy_error_first += error / window;
      if (step > c.steps - window) r.mean_energy_error_last += error / window;
      const double norm_error = fluidize::norm(q) - 1;
      r.max_norm_error = fmax_(r.max_norm_error, norm_error < 0 ? -norm_error : norm_error);
      const double l_error = fluidize::norm(fluidize::rotate_inverse(q, c.angular_momentum)) / l_norm - 1;
      r.max_momentum_error = fmax_(r.max_momentum_error, l_error < 0 ? -l_error : l_error);
    }
    r.orientation = q;
    results(k) = r;
  }

  KOKKOS_INLINE_FUNCTION static double fmax_(double a, double b) { return a > b ? a : b; }
};

std::vector<TopResult> run_tops(const std::vector<TopCase>& cases) {
  const int count = static_cast<int>(cases.size());
  Kokkos::View<TopCase*, TestMemSpace> cases_dev("top_cases", count);
  Kokkos::View<TopResult*, TestMemSpace> results("top_results", count);
  auto cases_host = Kokkos::create_mirror_view(cases_dev);
  for (int k = 0; k < count; ++k) cases_host(k) = cases[k];
  Kokkos::deep_copy(cases_dev, cases_host);
  Kokkos::parallel_for(Kokkos::RangePolicy<TestExecSpace>(0, count), FreeTop{cases_dev, results});
  auto results_host = Kokkos::create_mirror_view(results);
  Kokkos::deep_copy(results_host, results);
  return std::vector<TopResult>(results_host.data(), results_host.data() + count);
}

// Host reference: Euler's equations for w_body and dq/dt = q (0, w_body) / 2 (docs/model.md section 2), RK4.
struct EulerState {
  Quat q;
  Vec3 w;
};
EulerState euler_rate(const EulerState& s, Vec3 i) {
  const Vec3 w = s.w;
  const Quat dq = s.q * Quat{0, w.x, w.y, w.z};
  return {{0.5 * dq.w, 0.5 * dq.x, 0.5 * dq.y, 0.5 * dq.z},
          {(i.y - i.z) * w.y * w.z / i.x, (i.z - i.x) * w.z * w.x / i.y, (i.x - i.y) * w.x * w.y / i.z}};
}
EulerState advanced(const EulerState& s, const EulerState& d, double h) {
  return {{s.q.w + h * d.q.w, s.q.x + h * d.q.x, s.q.y + h * d.q.y, s.q.z + h * d.q.z}, s.w + h * d.w};
}
Quat euler_reference(const TopCase& c, double time, int steps) {
  const Vec3 l_body = fluidize::rotate_inverse(c.orientation, c.angular_momentum);
  EulerState s{c.orientation, {l_body.x / c.inertia.x, l_body.y / c.inertia.y, l_body.z / c.inertia.z}};
  const double h = time / steps;
  for (int n = 0; n < steps; ++n) {
    const EulerState k1 = euler_rate(s, c.inertia);
    const EulerState k2 = euler_rate(advanced(s, k1, 0.5 * h), c.inertia);
    const EulerState k3 = euler_rate(advanced(s, k2, 0.5 * h), c.inertia);
    const EulerState k4 = euler_rate(advanced(s, k3, h), c.inertia);
    EulerState sum = advanced(advanced(advanced(k1, k2, 2), k3, 2), k4, 1);
    s = advanced(s, sum, h / 6);
    s.q = fluidize::normalized(s.q);
  }
  return s.q;
}

// Largest distance between the images of the body axes: a frame-independent orientation error [rad].
double orientation_error(Quat a, Quat b) {
  const Mat3 ra = fluidize::rotation_matrix(a), rb = fluidize::rotation_matrix(b);
  double worst = 0;
  for (int k = 0; k < 3; ++k) worst = std::max(worst, fluidize::norm(ra.column(k) - rb.column(k)));
  return worst;
}

// An asymmetric top of particle scale: I = (1, 2, 3) s, a generic L, |w| ~ 90 rad/s.
TopCase asymmetric_top(double dt, int steps) {
  const double s = 1e-13;
  TopCase c;
  c.inertia = {s, 2 * s, 3 * s};
  c.orientation = fluidize::axis_angle(fluidize::normalized(Vec3{1, 2, 3}), 0.7);
  c.angular_momentum = 100 * s * Vec3{0.6, -1.7, 1.1};
  c.dt = dt;
  c.steps = steps;
  return c;
}

TEST(RigidRotation, AngularVelocitySolvesSpaceFrameInertia) {
  const TopCase c = asymmetric_top(0, 0);
  const Vec3 w = fluidize::angular_velocity_space(c.orientation, c.angular_momentum, c.inertia);
  const Mat3 r = fluidize::rotation_matrix(c.orientation);
  const Mat3 inertia_space = r * Mat3::diagonal(c.inertia) * fluidize::transpose(r);
  EXPECT_LT(fluidize::norm(inertia_space * w - c.angular_momentum),
            1e-14 * fluidize::norm(c.angular_momentum));
}

TEST(RigidRotation, AsymmetricTopConservesInvariantsWithBoundedSecondOrderEnergyError) {
  const double dt = 2e-4;  // |w| dt ~ 0.018
  const int steps = 100000;
  const auto r = run_tops({asymmetric_top(dt, steps), asymmetric_top(dt / 2, 2 * steps)});
  for (const TopResult& t : r) {
    EXPECT_LT(t.max_momentum_error, 1e-12);
    EXPECT_LT(t.max_norm_error, 1e-14);
    // No drift: the energy error oscillates about the same mean at the start and the end of the run.
    EXPECT_LT(std::abs(t.mean_energy_error_last - t.mean_energy_error_first), 0.1 * t.max_energy_error);
  }
  EXPECT_LT(r[0].max_energy_error, 1e-5);
  const double order_ratio = r[0].max_energy_error / r[1].max_energy_error;
  EXPECT_GT(order_ratio, 3.6);
  EXPECT_LT(order_ratio, 4.4);
  std::printf(
      "asymmetric top, %d steps: max |dE/E| %.3e (dt), %.3e (dt/2), ratio %.3f; window means "
      "%.2e -> %.2e; max ||L_b|/|L| - 1| %.1e, max ||q| - 1| %.1e\n",
      steps, r[0].max_energy_error, r[1].max_energy_error, order_ratio, r[0].mean_energy_error_first,
      r[0].mean_energy_error_last, std::max(r[0].max_momentum_error, r[1].max_momentum_error),
      std::max(r[0].max_norm_error, r[1].max_norm_error));
}

TEST(RigidRotation, AsymmetricTopTrajectoryConvergesAtSecondOrder) {
  const double time = 0.5;  // ~ 45 rad of rotation, several tumbling periods
  std::vector<TopCase> cases;
  for (int steps : {1000, 2000, 4000}) cases.push_back(asymmetric_top(time / steps, steps));
  const auto r = run_tops(cases);
  const Quat reference = euler_reference(cases[0], time, 200000);
  std::vector<double> error;
  for (const TopResult& t : r) error.push_back(orientation_error(t.orientation, reference));
  EXPECT_LT(error[0], 0.05);
  for (int k = 0; k < 2; ++k) {
    EXPECT_GT(error[k] / error[k + 1], 3.6) << "k = " << k;
    EXPECT_LT(error[k] / error[k + 1], 4.4) << "k = " << k;
  }
  std::printf("asymmetric top vs RK4 after %.2f s: orientation errors %.3e %.3e %.3e (ratios %.3f %.3f)\n",
              time, error[0], error[1], error[2], error[0] / error[1], error[1] / error[2]);
}

TEST(RigidRotation, SymmetricTopPrecessesAboutLAtLOverI1) {
  const fluidize::Shape prolate = fluidize::make_spheroid(1e-3, 2.0, 1349.5);
  ASSERT_DOUBLE_EQ(prolate.inertia.x, prolate.inertia.y);
  const Vec3 l = 2e-11 * Vec3{0.3, 0.5, -0.8};
  const double rate = fluidize::norm(l) / prolate.inertia.x;  // Omega = |L| / I_1
  const double time = 10 / rate;                              // 10 rad of precession
  TopCase base;
  base.inertia = prolate.inertia;
  base.orientation = fluidize::axis_angle(fluidize::normalized(Vec3{-1, 0.4, 0.2}), 1.3);
  base.angular_momentum = l;
  std::vector<TopCase> cases;
  for (int steps : {1000, 2000}) {
    base.dt = time / steps;
    base.steps = steps;
    cases.push_back(base);
  }
  const auto r = run_tops(cases);
  // Torque-free symmetric top: the symmetry axis u = R e_z turns rigidly about L at Omega.
  const Vec3 ez{0, 0, 1};
  const Vec3 u0 = fluidize::rotate(base.orientation, ez);
  const Vec3 u_exact = fluidize::rotate(fluidize::axis_angle(fluidize::normalized(l), rate * time), u0);
  std::vector<double> error;
  for (const TopResult& t : r) error.push_back(fluidize::norm(fluidize::rotate(t.orientation, ez) - u_exact));
  // A wrong rate shows as an error of ~ |dOmega| t sin(cone angle): 2e-5 rad bounds the rate
  // error to ~ 2e-6 relative.
  EXPECT_LT(error[0], 2e-5);
  EXPECT_GT(error[0] / error[1], 3.5);
  std::printf("symmetric top (alpha = 2), Omega t = 10 rad: axis error %.3e (dt), %.3e (dt/2)\n", error[0],
              error[1]);
}

// The step-angle sin/cos polynomial against libm: within 2 ulp over its range, and libm itself
// beyond 0.1 rad (where the polynomial's truncation would show).
TEST(RigidRotation, SmallAngleSinCosMatchesLibm) {
  double worst_ulp = 0;
  for (int k = -20000; k <= 20000; ++k) {
    const double x = 0.1 * k / 20000.0 * (1 - 1e-12) + 1e-9 * ((k * 7919) % 13);
    const fluidize::SinCos sc = fluidize::small_angle_sincos(x);
    const double s = std::sin(x), c = std::cos(x);
    if (s != 0) worst_ulp = std::max(worst_ulp, std::fabs(sc.sin - s) / std::fabs(std::nextafter(s, 2 * s) - s));
    worst_ulp = std::max(worst_ulp, std::fabs(sc.cos - c) / std::fabs(std::nextafter(c, 0.0) - c));
  }
  EXPECT_LE(worst_ulp, 2.0);
  for (double x : {0.1, -0.1, 0.5, 3.0, -40.0}) {
    const fluidize::SinCos sc = fluidize::small_angle_sincos(x);
    EXPECT_EQ(sc.sin, std::sin(x));
    EXPECT_EQ(sc.cos, std::cos(x));
  }
  const fluidize::SinCos zero = fluidize::small_angle_sincos(0.0);
  EXPECT_EQ(zero.sin, 0.0);
  EXPECT_EQ(zero.cos, 1.0);
  std::printf("small-angle sincos: worst %.2f ulp against libm on |x| < 0.1\n", worst_ulp);
}

}  // namespace

// ---- the first half step for groups of particles in SIMD lanes (host) ----
#if FLUIDIZE_HOST_LANES
namespace {

using HostKick = fluidize::KickAndDrift<Kokkos::HostSpace>;

template <class View>
bool same_bits(const View& a, const View& b) {
  return a.span() == b.span() && (a.span() == 0 || std::memcmp(a.data(), b.data(), a.span() * sizeof(double)) == 0);
}

// n particles: spheres and spheroids of two sizes in runs of 1 to 6, so that groups are all
// spheres, all spheroids or mixed; random forces, torques and spins, a few fast enough that a
// turn leaves the sin/cos polynomial's range; some outside the periodic box.
HostKick random_particles(int n, bool shape_matrices, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(-1, 1);
  const std::vector<fluidize::Shape> shapes = {fluidize::make_spheroid(1e-3, 1.0, 1350), fluidize::make_spheroid(1e-3, 2.5, 1350),
                                               fluidize::make_spheroid(6e-4, 1.0, 2500), fluidize::make_spheroid(6e-4, 0.4, 2500)};
  HostKick k;
  k.dt = 3e-6, k.half_dt = 1.5e-6;
  k.box.lo = {0, 0, 0}, k.box.hi = {0.02, 0.006, 0.2}, k.box.periodic_y = true;
  k.num_particles = n;
  k.x = HostKick::View<double* [3]>("x", n), k.v = HostKick::View<double* [3]>("v", n);
  k.L = HostKick::View<double* [3]>("L", n), k.f = HostKick::View<double* [3]>("f", n);
  k.torque = HostKick::View<double* [3]>("t", n), k.q = HostKick::View<double* [4]>("q", n);
  k.shape = HostKick::View<int*>("shape", n);
  k.table = HostKick::View<fluidize::Shape*>("table", shapes.size());
  for (size_t s = 0; s < shapes.size(); ++s) k.table(s) = shapes[s];
  k.frames = {HostKick::View<double* [6]>("A", n), HostKick::View<double* [6]>("Q", n), HostKick::View<double* [3]>("w", n),
              shape_matrices};
  int kind = 0, run = 0;
  for (int i = 0; i < n; ++i) {
    if (run-- <= 0) kind = static_cast<int>(rng() % 4), run = static_cast<int>(rng() % 6);
    const fluidize::Shape& s = shapes[kind];
    k.shape(i) = kind;
    const double spin = i % 37 == 0 ? 3e5 : 100;  // rad/s: 3e5 turns 0.9 rad per step
    for (int c = 0; c < 3; ++c) {
      k.x(i, c) = k.box.hi[c] * (0.5 + 0.6 * unit(rng));
      k.v(i, c) = unit(rng);
      k.f(i, c) = s.mass * 100 * unit(rng);
      k.L(i, c) = s.inertia[c] * spin * unit(rng);
      k.torque(i, c) = s.inertia[c] * 1e5 * unit(rng);
    }
    const Quat q = fluidize::normalized(Quat{unit(rng), unit(rng), unit(rng), unit(rng)});
    k.q(i, 0) = q.w, k.q(i, 1) = q.x, k.q(i, 2) = q.y, k.q(i, 3) = q.z;
    if (i % 11 == 0) k.L(i, 0) = k.L(i, 1) = k.L(i, 2) = 0;  // at rest: no turn
  }
  return k;
}

HostKick deep_copy_of(const HostKick& a) {
  HostKick b = a;
  auto copy = [](auto& view) {
    std::decay_t<decltype(view)> c(view.label(), view.extent(0));
    Kokkos::deep_copy(c, view);
    view = c;
  };
  copy(b.x), copy(b.v), copy(b.L), copy(b.f), copy(b.torque), copy(b.q);
  copy(b.frames.A), copy(b.frames.Q), copy(b.frames.angular_velocity);
  return b;
}

}  // namespace

TEST(RigidRotation, KickAndDriftLanesEqualTheScalarStepBitwise) {
  std::mt19937_64 rng(29);
  for (bool shape_matrices : {true, false}) {
    const int n = 203;  // not a multiple of the width: a partial last group
    HostKick scalar = random_particles(n, shape_matrices, rng);
    HostKick grouped = deep_copy_of(scalar);
    for (int step = 0; step < 3; ++step) {
      for (int i = 0; i < n; ++i) scalar(i);
      for (int g = 0; g < grouped.num_groups(); ++g) grouped(HostKick::Grouped{}, g);
    }
    EXPECT_TRUE(same_bits(scalar.x, grouped.x));
    EXPECT_TRUE(same_bits(scalar.v, grouped.v));
    EXPECT_TRUE(same_bits(scalar.L, grouped.L));
    EXPECT_TRUE(same_bits(scalar.q, grouped.q));
    EXPECT_TRUE(same_bits(scalar.frames.angular_velocity, grouped.frames.angular_velocity));
    EXPECT_TRUE(same_bits(scalar.frames.A, grouped.frames.A));
    EXPECT_TRUE(same_bits(scalar.frames.Q, grouped.frames.Q));
  }
}
#endif
