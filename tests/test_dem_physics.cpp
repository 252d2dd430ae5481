// The DEM solver against theory: Hertz impacts, restitution, settling orientation, rolling
// friction, sliding on an incline, free rotation. Each directional case runs along x, y, z.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <utility>
#include <vector>

#include "core/constants.hpp"
#include "core/time_step.hpp"
#include "kernels/laws/contact_geometry.hpp"
#include "tests/dem_test_setup.hpp"
#include "tests/oracles/oracle_conversions.hpp"

namespace {

using namespace fluidize;
using fluidize::testing::PlacedParticle;
using Solver = DemSolver<TestExecSpace>;

constexpr double density = 1349.5;

Material elastic_material(double c_n) {
  Material m;
  m.youngs_modulus = 1e7;
  m.poisson_ratio = 0.3;
  m.friction = 0.3;
  m.normal_damping = c_n;
  m.tangential_damping = c_n;
  return m;
}

Vec3 axis(int k) { return k == 0 ? Vec3{1, 0, 0} : (k == 1 ? Vec3{0, 1, 0} : Vec3{0, 0, 1}); }

// An open box of 20 x 20 x 20 d without gravity, the elastic material with c_n = 0.3: a few
// particles in empty space.
DemParameters gravity_free_box(double d, double dt) {
  DemParameters p;
  p.box = fluidize::testing::open_box({0, 0, 0}, {20 * d, 20 * d, 20 * d});
  p.material = elastic_material(0.3);
  p.gravity = {0, 0, 0};
  p.dt = dt;
  p.skin = 0.1 * d;
  return p;
}

struct ImpactRecord {
  double contact_time = 0;
  double max_overlap = 0;
  double speed_after = 0;  // relative normal speed after separation
};

// Two spheres (or a sphere and the wall below it along `k`) approaching at relative speed v0.
ImpactRecord run_impact(int k, double diameter, double v0, double c_n, bool wall, double dt) {
  const Shape s = make_spheroid(diameter, 1.0, density);
  const double R = 0.5 * diameter;
  const double L = 40 * diameter;
  DemParameters p;
  p.box = fluidize::testing::open_box({0, 0, 0}, {L, L, L});
  p.material = elastic_material(c_n);
  p.gravity = {0, 0, 0};
  p.dt = dt;
  p.skin = 0.1 * diameter;
  const Vec3 e = axis(k);
  const Vec3 centre{0.5 * L, 0.5 * L, 0.5 * L};
  std::vector<PlacedParticle> placed;
  const double gap = 1e-4 * diameter;
  if (wall) {
    // Wall at coordinate 0 along axis k.
    Vec3 c = centre;
    c[k] = R + gap;
    placed.push_back({0, c, Quat{}, -v0 * e, {}});
  } else {
    placed.push_back({0, centre - (R + 0.5 * gap) * e, Quat{}, 0.5 * v0 * e, {}});
    placed.push_back({0, centre + (R + 0.5 * gap) * e, Quat{}, -0.5 * v0 * e, {}});
  }
  Solver solver(p, {s}, fluidize::testing::make_particles(placed));
  solver.initialize();
  ImpactRecord r;
  long long touching_steps = 0;
  bool started = false;
  for (int step = 0; step < 2000000; ++step) {
    solver.step();
    const DemDiagnostics d = solver.diagnostics();
    const bool touching = (d.contacts + d.wall_contacts) > 0;
    if (touching) {
      started = true;
      ++touching_steps;
      r.max_overlap = std::max(r.max_overlap, d.max_overlap_ratio * diameter);
    } else if (started) {
      break;
    }
  }
  r.contact_time = touching_steps * dt;
  const auto h = fluidize::testing::read_back(solver.particles());
  r.speed_after = wall ? dot(h.velocity[0], e) : dot(h.velocity[1] - h.velocity[0], e);
  return r;
}

double hertz_max_overlap(double m_eff, double r_eff, double v0, const Material& m) {
  return std::pow(15 * m_eff * v0 * v0 / (16 * m.effective_modulus() * std::sqrt(r_eff)), 0.4);
}

// The same normal force law integrated in 1-D with RK4 at a tiny step: the reference
// restitution coefficient (total normal force clipped at zero, as the solver does).
double reference_restitution(double m_eff, double r_eff, double v0, const Material& m) {
  const double e_star = m.effective_modulus();
  auto accel = [&](double delta, double rate) {
    if (delta <= 0) return 0.0;
    const double elastic = 4.0 / 3.0 * e_star * std::sqrt(r_eff) * std::pow(delta, 1.5);
    const double damping = m.normal_damping * std::sqrt(8 * m_eff * e_star * std::sqrt(r_eff * delta)) * rate;
    return -std::max(elastic + damping, 0.0) / m_eff;
  };
  const double tc = hertz_contact_time(m_eff, r_eff, v0, m);
  const double h = tc / 2e5;
  double delta = 0, rate = v0;
  for (int i = 0; i < 10000000; ++i) {
    const double k1x = rate, k1v = accel(delta, rate);
    const double k2x = rate + 0.5 * h * k1v, k2v = accel(delta + 0.5 * h * k1x, rate + 0.5 * h * k1v);
    const double k3x = rate + 0.5 * h * k2v, k3v = accel(delta + 0.5 * h * k2x, rate + 0.5 * h * k2v);
    const double k4x = rate + h * k3v, k4v = accel(delta + h * k3x, rate + h * k3v);
    delta += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    rate += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (delta < 0 && rate < 0) break;
  }
  return -rate / v0;
}

TEST(DemPhysics, HertzHeadOnImpactMatchesTheory) {
  const double d = 1e-3, v0 = 0.5;
  const Shape s = make_spheroid(d, 1.0, density);
  const Material m = elastic_material(0.0);
  for (bool wall : {false, true}) {
    const double m_eff = wall ? s.mass : 0.5 * s.mass;
    const double r_eff = wall ? 0.5 * d : 0.25 * d;
    const double tc = hertz_contact_time(m_eff, r_eff, v0, m);
    const double dmax = hertz_max_overlap(m_eff, r_eff, v0, m);
    for (int k = 0; k < 3; ++k) {
      const ImpactRecord r = run_impact(k, d, v0, 0.0, wall, tc / 1000);
      EXPECT_NEAR(r.contact_time / tc, 1.0, 0.005) << (wall ? "wall" : "pair") << " axis " << k;
      EXPECT_NEAR(r.max_overlap / dmax, 1.0, 0.005) << (wall ? "wall" : "pair") << " axis " << k;
      EXPECT_NEAR(r.speed_after / v0, 1.0, 0.005) << "no damping: elastic rebound, axis " << k;
    }
  }
}

TEST(DemPhysics, RestitutionIsIndependentOfSpeedAndSizeAndMatchesTheLaw) {
  const Material m = elastic_material(0.3);
  double first = -1;
  for (double d : {1e-3, 1e-4}) {
    const Shape s = make_spheroid(d, 1.0, density);
    for (double v0 : {0.01, 0.1, 1.0}) {
      for (bool wall : {false, true}) {
        const double m_eff = wall ? s.mass : 0.5 * s.mass;
        const double r_eff = wall ? 0.5 * d : 0.25 * d;
        const double e_ref = reference_restitution(m_eff, r_eff, v0, m);
        const double tc = hertz_contact_time(m_eff, r_eff, v0, m);
        const ImpactRecord r = run_impact(2, d, v0, 0.3, wall, tc / 1000);
        const double e = r.speed_after / v0;
        EXPECT_NEAR(e / e_ref, 1.0, 0.005) << "d " << d << " v0 " << v0 << (wall ? " wall" : " pair");
        if (first < 0) first = e;
        EXPECT_NEAR(e / first, 1.0, 0.005) << "d " << d << " v0 " << v0;
      }
    }
  }
  // The clipped law with c_n = 0.3 gives a restitution near 0.42 (0.34 if not clipped).
  EXPECT_NEAR(first, 0.42, 0.02);
}

// Spheres take a closed-form pair kernel when every shape is a sphere; with a spheroid in the
// system the general kernel handles the same sphere pairs. Both must give the same bits: an
// oblique, damped, frictional impact of two spheres near the floor, once alone and once with a
// spheroid resting far away.
TEST(DemPhysics, SpherePairsMoveAlikeWithOrWithoutSpheroidsInTheSystem) {
  const double d = 1e-3;
  const Shape sphere = make_spheroid(d, 1.0, density);
  const Shape prolate = make_spheroid(d, 2.0, density);
  DemParameters p;
  p.box = fluidize::testing::open_box({0, 0, 0}, {40 * d, 40 * d, 40 * d});
  p.material = elastic_material(0.3);
  p.material.rolling_friction = 0.01 * d;
  p.gravity = {0, 0, -9.81};
  p.dt = 0.2 * time_step_bounds({sphere, prolate}, p.material, 0.5).critical_time;
  p.skin = 0.1 * d;
  const std::vector<PlacedParticle> spheres{
      {0, {10 * d, 10 * d, 0.52 * d}, Quat{}, {0.2, 0.05, 0}, {0, 1e-12, 0}},
      {0, {11.2 * d, 10.3 * d, 0.6 * d}, Quat{}, {-0.2, 0, -0.01}, {}}};
  std::vector<PlacedParticle> mixed = spheres;
  mixed.push_back({1, {30 * d, 30 * d, 0.6 * d}, Quat{}, {}, {}});
  Solver alone(p, {sphere}, fluidize::testing::make_particles(spheres));
  Solver with_spheroid(p, {sphere, prolate}, fluidize::testing::make_particles(mixed));
  alone.initialize();
  with_spheroid.initialize();
  int touching_steps = 0;
  for (int step = 0; step < 4000; ++step) {
    alone.step();
    with_spheroid.step();
    touching_steps += alone.diagnostics().contacts;
  }
  EXPECT_GT(touching_steps, 10) << "the two spheres should have collided";
  const auto a = fluidize::testing::read_back(alone.particles());
  const auto b = fluidize::testing::read_back(with_spheroid.particles());
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(a.position[i][k], b.position[i][k]) << "particle " << i;
      EXPECT_EQ(a.velocity[i][k], b.velocity[i][k]) << "particle " << i;
      EXPECT_EQ(a.angular_momentum[i][k], b.angular_momentum[i][k]) << "particle " << i;
    }
}

// A prolate spheroid released tilted above the floor topples and rests lying down. Rolling
// friction is on, as in the seed: without it a prolate rocks on its side for ever (rolling
// without slip on a curved face dissipates nothing), and the rest tilt it allows is
// below mu_r / (3 r_e) for alpha = 2 (the meridian radius at the equator is 4 r_e).
TEST(DemPhysics, ProlateSpheroidComesToRestLyingOnTheFloor) {
  const double d = 1e-3;
  const Shape s = make_spheroid(d, 2.0, density);
  DemParameters p;
  p.box = fluidize::testing::open_box({0, 0, 0}, {20 * d, 20 * d, 20 * d});
  p.material = elastic_material(0.3);
  p.material.rolling_friction = 0.05 * s.semi_axes.x;
  p.gravity = {0, 0, -9.81};
  p.dt = 0.2 * time_step_bounds({s}, p.material, 0.5).critical_time;
  p.skin = 0.1 * d;
  const Quat tilt = axis_angle(normalized(Vec3{1, 1, 0}), 0.5);
  Solver solver(p, {s}, fluidize::testing::make_particles({{0, {10 * d, 10 * d, 1.5 * d}, tilt, {}, {}}}));
  solver.initialize();
  const int steps = static_cast<int>(0.6 / p.dt);
  for (int i = 0; i < steps; ++i) solver.step();
  const auto h = fluidize::testing::read_back(solver.particles());
  const Vec3 u = rotate(h.orientation[0], Vec3{0, 0, 1});
  EXPECT_LT(std::abs(u.z), 0.02) << "symmetry axis should be horizontal";
  EXPECT_NEAR(h.position[0].z / s.semi_axes.x, 1.0, 0.01) << "resting on its side: centre at r_e";
  EXPECT_LT(norm(h.velocity[0]), 1e-3);
}

// A sphere rolling on the floor decelerates at 5 mu_r g / (7 R) under rolling friction.
TEST(DemPhysics, RollingFrictionDeceleratesAsTheLawPredicts) {
  const double d = 1e-3, R = 0.5 * d;
  const Shape s = make_spheroid(d, 1.0, density);
  for (int k = 0; k < 2; ++k) {  // rolling along x and along y
    for (double mu_r : {0.0, 0.02 * R}) {
      DemParameters p;
      p.box = fluidize::testing::open_box({0, 0, 0}, {200 * d, 200 * d, 20 * d});
      p.material = elastic_material(0.3);
      p.material.rolling_friction = mu_r;
      p.gravity = {0, 0, -9.81};
      p.dt = 0.2 * time_step_bounds({s}, p.material, 0.1).critical_time;
      p.skin = 0.1 * d;
      const Vec3 e = axis(k);
      const double v0 = 0.05;
      // Rolling without slip: the contact point at -R e_z is at rest, so omega = (e_z x e) v / R.
      const Vec3 omega = cross(Vec3{0, 0, 1}, e) * (v0 / R);
      const Vec3 L_spin = s.inertia.x * omega;
      const double z0 = R - std::pow(3 * s.mass * 9.81 / (4 * p.material.effective_modulus() * std::sqrt(R)), 2.0 / 3.0);
      Solver solver(p, {s}, fluidize::testing::make_particles({{0, {100 * d, 100 * d, z0}, Quat{}, v0 * e, L_spin}}));
      solver.initialize();
      // Let the contact settle, then measure the deceleration over 0.1 s.
      for (int i = 0; i < static_cast<int>(0.02 / p.dt); ++i) solver.step();
      const double va = dot(fluidize::testing::read_back(solver.particles()).velocity[0], e);
      const int n = static_cast<int>(0.1 / p.dt);
      for (int i = 0; i < n; ++i) solver.step();
      const double vb = dot(fluidize::testing::read_back(solver.particles()).velocity[0], e);
      const double decel = (va - vb) / (n * p.dt);
      const double expected = 5 * mu_r * 9.81 / (7 * R);
      if (mu_r == 0)
        EXPECT_LT(std::abs(decel), 1e-3 * 9.81) << "free rolling keeps its speed, axis " << k;
      else
        EXPECT_NEAR(decel / expected, 1.0, 0.03) << "axis " << k;
    }
  }
}

// A block of three flat oblate spheroids side by side on an incline (gravity tilted): at rest
// below tan(angle) = mu_s, sliding together with a = g (sin - mu cos) above it. The friction force
// at the faces excites a rocking of each disc on its (large-radius) face that nothing but rolling
// friction damps, so the seed's rolling friction is on here too.
TEST(DemPhysics, BlockSlidesOnAnInclineOnlyAboveTheFrictionAngle) {
  const double d = 1e-3;
  const Shape s = make_spheroid(d, 0.25, density);
  for (int k = 0; k < 2; ++k) {
    for (double tan_angle : {0.2, 0.5}) {
      const double angle = std::atan(tan_angle), g = 9.81;
      DemParameters p;
      p.box = fluidize::testing::open_box({0, 0, 0}, {400 * d, 400 * d, 20 * d});
      p.material = elastic_material(0.3);
      p.material.rolling_friction = 0.05 * s.semi_axes.x;
      const Vec3 e = axis(k);
      p.gravity = g * std::sin(angle) * e + Vec3{0, 0, -g * std::cos(angle)};
      p.dt = 0.2 * time_step_bounds({s}, p.material, 0.1).critical_time;
      p.skin = 0.1 * d;
      const double c = s.semi_axes.z, a = s.semi_axes.x;
      std::vector<PlacedParticle> block;
      for (int m = 0; m < 3; ++m)
        block.push_back({0, Vec3{200 * d, 200 * d, c * 0.999} + (m * 2 * a * 0.9995) * e, Quat{}, {}, {}});
      Solver solver(p, {s}, fluidize::testing::make_particles(block));
      solver.initialize();
      // Settle the elastic contacts first (normal bounce, Mindlin springs loading).
      for (int i = 0; i < static_cast<int>(0.1 / p.dt); ++i) solver.step();
      const auto before = fluidize::testing::read_back(solver.particles());
      const int n = static_cast<int>(0.05 / p.dt);
      for (int i = 0; i < n; ++i) solver.step();
      const auto after = fluidize::testing::read_back(solver.particles());
      for (int m = 0; m < 3; ++m) {
        const double accel = dot(after.velocity[m] - before.velocity[m], e) / (n * p.dt);
        if (tan_angle < p.material.friction) {
          EXPECT_LT(std::abs(dot(after.position[m] - before.position[m], e)), 1e-4 * d)
              << "stuck below the friction angle, particle " << m << " axis " << k;
          EXPECT_LT(norm(after.velocity[m]), 1e-4) << "at rest below the friction angle";
        } else {
          const double expected = g * (std::sin(angle) - p.material.friction * std::cos(angle));
          EXPECT_NEAR(accel / expected, 1.0, 0.02) << "particle " << m << " axis " << k;
        }
      }
    }
  }
}

// Free asymmetric-ish body (a spheroid spinning about a tilted axis) in empty space: |L| and
// the rotational energy are kept.
TEST(DemPhysics, FreeRotationKeepsAngularMomentumAndEnergy) {
  const double d = 1e-3;
  const Shape s = make_spheroid(d, 2.5, density);
  DemParameters p = gravity_free_box(d, 1e-5);
  const Vec3 L0 = s.inertia.x * Vec3{300, -200, 500};
  Solver solver(p, {s}, fluidize::testing::make_particles({{0, {10 * d, 10 * d, 10 * d}, axis_angle(normalized(Vec3{1, 2, 3}), 0.7), {}, L0}}));
  solver.initialize();
  const double e0 = solver.diagnostics().kinetic_energy;
  for (int i = 0; i < 20000; ++i) solver.step();
  const auto h = fluidize::testing::read_back(solver.particles());
  EXPECT_NEAR(norm(h.angular_momentum[0] - L0) / norm(L0), 0.0, 1e-14);
  EXPECT_NEAR(solver.diagnostics().kinetic_energy / e0, 1.0, 1e-6);
  EXPECT_NEAR(norm(h.orientation[0]), 1.0, 1e-14);
}

// The walls' force is what closes the particles' momentum balance: velocity Verlet gives
// P_{n+1} - P_n = dt/2 (F_n + F_{n+1}) with F = wall force - M g, the pair forces cancelling, so
// the reported wall force must carry every wall contact (floor, side walls, lid, wall cohesion)
// exactly. Spheroids of three shapes thrown into a closed box, every step checked.
TEST(DemPhysics, WallForcesCloseTheParticlesMomentumBalance) {
  const double d = 1e-3, g = 9.81;
  const std::vector<Shape> shapes = {make_spheroid(d, 1.0, density), make_spheroid(d, 2.0, density),
                                     make_spheroid(d, 0.5, density)};
  for (bool cohesion : {false, true}) {
    DemParameters p;
    p.box = fluidize::testing::open_box({0, 0, 0}, {7 * d, 5 * d, 8 * d});
    p.box.lid = true;
    p.material = elastic_material(0.3);
    p.material.rolling_friction = 0.02 * d;
    p.gravity = {0, 0, -g};
    p.dt = 0.2 * time_step_bounds(shapes, p.material, 1.0).critical_time;
    p.skin = 0.1 * d;
    if (cohesion) {
      p.vdw.hamaker = 1e-19;  // strong enough to matter for 1 mm within its range
      p.vdw.h_max = 2e-6;
    }
    std::vector<PlacedParticle> placed;
    for (int k = 0; k < 12; ++k) {
      const Vec3 c{(1.2 + 2.2 * (k % 3)) * d, (1.2 + 2.2 * ((k / 3) % 2)) * d, (1.2 + 2.0 * (k / 6)) * d};
      const Vec3 v{0.4 * std::sin(1.7 * k), 0.4 * std::cos(2.3 * k), 0.3 * std::sin(0.9 * k + 1)};
      placed.push_back({k % 3, c, axis_angle(normalized(Vec3{1.0 + k, 2.0, 3.0 - k}), 0.3 * k), v, {}});
    }
    Solver solver(p, shapes, fluidize::testing::make_particles(placed));
    solver.initialize();
    double mass = 0;
    for (const PlacedParticle& q : placed) mass += shapes[q.shape].mass;
    DemDiagnostics before = solver.diagnostics();
    double worst = 0, side_peak = 0, lid_or_floor_peak = 0;
    const int steps = static_cast<int>(0.03 / p.dt);
    for (int n = 0; n < steps; ++n) {
      solver.step();
      const DemDiagnostics after = solver.diagnostics();
      const double predicted =
          0.5 * p.dt * (before.wall_force_z + after.wall_force_z) - p.dt * mass * g;
      worst = std::fmax(worst, std::abs(after.momentum_z - before.momentum_z - predicted) / (mass * g * p.dt));
      side_peak = std::fmax(side_peak, std::abs(after.wall_force_z - after.floor_force_z));
      lid_or_floor_peak = std::fmax(lid_or_floor_peak, std::abs(after.floor_force_z));
      before = after;
    }
    EXPECT_LT(worst, 1e-6) << "momentum change vs wall force and weight, cohesion " << cohesion;
    // Not a vacuous check: the walls pushed hard, side walls included.
    EXPECT_GT(side_peak, 0.5 * mass * g) << "cohesion " << cohesion;
    EXPECT_GT(lid_or_floor_peak, 2 * mass * g) << "cohesion " << cohesion;
  }
}

// At rest on the floor, the floor carries the weight and no other wall is touched.
TEST(DemPhysics, FloorCarriesTheWeightOfASphereAtRest) {
  const double d = 1e-3, g = 9.81;
  const Shape s = make_spheroid(d, 1.0, density);
  DemParameters p;
  p.box = fluidize::testing::open_box({0, 0, 0}, {10 * d, 10 * d, 10 * d});
  p.material = elastic_material(0.3);
  p.gravity = {0, 0, -g};
  p.dt = 0.2 * time_step_bounds({s}, p.material, 0.1).critical_time;
  p.skin = 0.1 * d;
  Solver solver(p, {s}, fluidize::testing::make_particles({{0, {5 * d, 5 * d, 0.5 * d}, Quat{}, {}, {}}}));
  solver.initialize();
  for (int i = 0; i < static_cast<int>(0.05 / p.dt); ++i) solver.step();
  const DemDiagnostics diag = solver.diagnostics();
  EXPECT_NEAR(diag.floor_force_z / (s.mass * g), 1.0, 1e-6);
  EXPECT_EQ(diag.wall_force_z, diag.floor_force_z);
  EXPECT_NEAR(diag.momentum_z / (s.mass * 1e-3), 0.0, 1e-6);
}

}  // namespace

namespace {

double angle_deg(Vec3 a, Vec3 b) { return 180.0 / pi * std::atan2(norm(cross(a, b)), dot(a, b)); }

// Force on the second of two particles at rest (no damping or friction acts): F_n n.
Vec3 force_on_second(const DemParameters& p, const Shape& s, Vec3 r, Quat qi, Quat qj, ContactNormal mode) {
  DemParameters q = p;
  q.contact_normal = mode;
  const Vec3 c = 0.5 * (p.box.lo + p.box.hi);
  Solver solver(q, {s}, fluidize::testing::make_particles({{0, c, qi, {}, {}}, {0, c + r, qj, {}, {}}}));
  solver.initialize();
  return fluidize::testing::read_back(solver.particles()).force[1];
}

}  // namespace

// contact.normal: with geometric_potential the pair force lies along the GP normal, with
// minimum_translation along the exact penetration normal, and the Hertz force scales as each
// mode's depth^(3/2) (R* is the GP one in both). Oblate spheroids at 1.5 % overlap, where the two
// normals differ by more than a degree.
TEST(DemPhysics, PairForceFollowsTheChosenContactNormal) {
  namespace oracle = fluidize::oracle;
  const double d = 1e-3;
  const Shape s = make_spheroid(d, 0.25, density);
  DemParameters p = gravity_free_box(d, 1e-7);
  std::mt19937_64 rng(2026);
  int tried = 0;
  for (int found = 0; found < 3 && tried < 200; ++tried) {
    const Quat qi = oracle::to_quat(oracle::random_quaternion(rng));
    const Quat qj = oracle::to_quat(oracle::random_quaternion(rng));
    const auto ei = oracle::oracle_ellipsoid(qi, s.semi_axes), ej = oracle::oracle_ellipsoid(qj, s.semi_axes);
    const oracle::Vec dir = oracle::random_direction(rng);
    const Vec3 r = oracle::from_eigen((oracle::tangency_distance(ei.Q, ej.Q, dir) - 0.015 * d) * dir);
    const ContactGeometry gp = detect_contact(r, ellipsoid_frame(qi, s.semi_axes), ellipsoid_frame(qj, s.semi_axes), -1);
    const oracle::Translation exact = oracle::minimum_translation(ei.Q, ej.Q, oracle::to_eigen(r), rng);
    const Vec3 n_exact = oracle::from_eigen(exact.normal);
    if (!gp.touching || angle_deg(gp.normal, n_exact) < 1.0) continue;
    ++found;
    const Vec3 f_gp = force_on_second(p, s, r, qi, qj, ContactNormal::geometric_potential);
    const Vec3 f_mt = force_on_second(p, s, r, qi, qj, ContactNormal::minimum_translation);
    EXPECT_LT(angle_deg(f_gp, gp.normal), 1e-9);
    EXPECT_LT(angle_deg(f_mt, n_exact), 1e-3);
    EXPECT_NEAR(norm(f_mt) / norm(f_gp), std::pow(exact.depth / gp.overlap, 1.5), 1e-6);
  }
  EXPECT_LT(tried, 200) << "no configuration with GP more than 1 deg off the exact normal";
}

// A list build after the particles were relabelled (DemParameters::spatial_sort) may find a pair
// the other way round: its history is then seen from the other particle. Two spheroids in sliding
// contact, relabelled mid-contact so the pair is mirrored, move as without the relabelling: the
// same to round-off (the mirrored pair's contact is computed with the roles swapped), where a
// spring carried with the wrong sign would turn the friction force round.
TEST(DemPhysics, ContactHistorySurvivesARelabellingThatMirrorsThePair) {
  const double d = 1e-3;
  const Shape s = make_spheroid(d, 2.0, density);
  DemParameters p = gravity_free_box(d, 2e-7);
  p.spatial_sort = false;  // the relabelling is done by hand below
  const Vec3 c{10 * d, 10 * d, 10 * d};
  const Quat tilt = axis_angle(Vec3{1, 0, 0}, 0.4);  // keeps its half-width along x
  // Side by side along x, overlapping by 0.3 % of d; the second, tilted about x, slides along y and z.
  const double r_e = s.semi_axes.x;
  const std::vector<PlacedParticle> placed = {{0, c, Quat{}, {}, {}},
                                              {0, c + Vec3{2 * r_e - 0.003 * d, 0, 0}, tilt, {0, 0.02, 0.005}, {0, 0, 1e-12}}};
  Solver plain(p, {s}, fluidize::testing::make_particles(placed));
  Solver relabelled(p, {s}, fluidize::testing::make_particles(placed));
  plain.initialize();
  relabelled.initialize();
  for (int k = 0; k < 50; ++k) {
    plain.step();
    relabelled.step();
  }
  ASSERT_EQ(plain.diagnostics().contacts, 1);
  Kokkos::View<int*, TestMemSpace> swap("swap", 2);
  auto h = Kokkos::create_mirror_view(swap);
  h(0) = 1;
  h(1) = 0;
  Kokkos::deep_copy(swap, h);
  relabelled.reorder_particles(swap);
  relabelled.rebuild_pairs(relabelled.particles().position, relabelled.candidate_shapes(), swap);
  plain.rebuild_pairs(plain.particles().position, plain.candidate_shapes());
  for (int k = 0; k < 150; ++k) {  // the pair is pushed apart in ~400 steps
    plain.step();
    relabelled.step();
  }
  ASSERT_EQ(plain.diagnostics().contacts, 1);
  const auto a = fluidize::testing::read_back(plain.particles());
  const auto b = fluidize::testing::read_back(relabelled.particles());
  ASSERT_GT(norm(a.force[0]), 0);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(norm(a.force[i] - b.force[i]), 1e-8 * norm(a.force[i])) << "particle " << i;
    EXPECT_LT(norm(a.velocity[i] - b.velocity[i]), 1e-10 * 0.02) << "particle " << i;
    EXPECT_LT(norm(a.angular_momentum[i] - b.angular_momentum[i]), 1e-8 * norm(a.angular_momentum[i]) + 1e-30)
        << "particle " << i;
  }
}

// A bed thrown together under gravity for the bitwise comparisons below: a jittered lattice
// 1.9 d apart (every bounding sphere clear of the others), thrown about and falling onto the
// floor with random spins.
struct ThrownBed {
  DemParameters params;
  std::vector<PlacedParticle> placed;
};

ThrownBed thrown_bed(const std::vector<Shape>& shapes, double d, double hamaker) {
  ThrownBed bed;
  DemParameters& p = bed.params;
  p.box = fluidize::testing::open_box({0, 0, 0}, {16 * d, 8 * d, 40 * d}, true);
  p.material = elastic_material(0.3);
  p.material.rolling_friction = 0.01 * d;
  p.dt = 0.2 * time_step_bounds(shapes, p.material, 1.0).critical_time;
  p.skin = 0.1 * d;
  p.vdw.hamaker = hamaker;
  p.vdw.h_max = hamaker > 0 ? 0.02 * d : 0;
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int ix = 0; ix < 8; ++ix)
    for (int iy = 0; iy < 4; ++iy)
      for (int iz = 0; iz < 10; ++iz) {
        const Vec3 c{(1.0 + 1.9 * ix) * d, (1.0 + 1.9 * iy) * d, (1.0 + 1.9 * iz) * d};
        const Quat q = normalized(Quat{unit(rng), unit(rng), unit(rng), unit(rng)});
        const int shape = static_cast<int>(rng() % shapes.size());
        const Vec3 v{0.5 * unit(rng), 0.5 * unit(rng), -0.1 + 0.5 * unit(rng)};
        const Vec3 L = 1e3 * shapes[shape].inertia.x * Vec3{unit(rng), unit(rng), unit(rng)};
        bed.placed.push_back({shape, c + Vec3{0.01 * d * unit(rng), 0, 0}, q, v, L});
      }
  return bed;
}

// Components of position, velocity, angular momentum, force and orientation that differ.
int differing_components(const Solver& a_solver, const Solver& b_solver) {
  const auto a = fluidize::testing::read_back(a_solver.particles());
  const auto b = fluidize::testing::read_back(b_solver.particles());
  int different = 0;
  for (size_t i = 0; i < a.position.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      different += a.position[i][k] != b.position[i][k] || a.velocity[i][k] != b.velocity[i][k] ||
                   a.angular_momentum[i][k] != b.angular_momentum[i][k] || a.force[i][k] != b.force[i][k];
      different += k == 0 && (a.orientation[i].w != b.orientation[i].w || a.orientation[i].x != b.orientation[i].x ||
                              a.orientation[i].y != b.orientation[i].y || a.orientation[i].z != b.orientation[i].z);
    }
  return different;
}

// A bed run twice in lock-step: `a` with the bed's parameters, `b` with `b_params`.
struct SideBySide {
  Solver a, b;
  SideBySide(const ThrownBed& bed, const std::vector<Shape>& shapes, const DemParameters& b_params)
      : a(bed.params, shapes, fluidize::testing::make_particles(bed.placed)),
        b(b_params, shapes, fluidize::testing::make_particles(bed.placed)) {
    a.initialize();
    b.initialize();
  }
  // sample(step) after every tenth step.
  template <class Sample>
  void run(int steps, Sample sample) {
    for (int step = 0; step < steps; ++step) {
      a.step();
      b.step();
      if (step % 10 == 0) sample(step);
    }
  }
};

std::vector<Shape> mixed_shapes(double d) {
  return {make_spheroid(d, 1.0, density), make_spheroid(d, 2.5, density), make_spheroid(0.8 * d, 0.5, density),
          make_spheroid(0.7 * d, 1.0, density)};
}

bool holds_wall_history(const DemHostState& state) {
  for (const double h : state.wall_history)
    if (h != 0) return true;
  return false;
}

// A wall contact's tangential history ends the step the particle leaves the wall. The gather
// skips the walls of particles out of reach that hold no history, and knows which hold one from
// bits it keeps; a restart sets the histories directly and must derive the bits, or a sphere
// that leaves the floor right after it keeps its old history into the next impact. A sphere
// thrown at the floor with spin bounces on; the run restarted at its last step in the first
// contact must drop the history when the sphere leaves, and run as the uninterrupted one.
TEST(DemPhysics, RestartAtTheLastStepOfAWallContactRunsTheUninterruptedTrajectory) {
  const double d = 1e-3;
  const std::vector<Shape> shapes = {make_spheroid(d, 1.0, density)};
  DemParameters p;
  p.box = fluidize::testing::open_box({0, 0, 0}, {20 * d, 20 * d, 20 * d});
  p.material = elastic_material(0.3);
  p.gravity = {0, 0, -9.81};
  p.dt = 0.2 * time_step_bounds(shapes, p.material, 1.0).critical_time;
  p.skin = 0.1 * d;
  const Vec3 spin = 2e3 * shapes[0].inertia.x * Vec3{0.3, -1.0, 0.2};
  const std::vector<PlacedParticle> thrown = {{0, {10 * d, 10 * d, 0.6 * d}, Quat{1, 0, 0, 0}, {0.05, 0.02, -0.2}, spin}};

  // Up to the step at whose end the first contact's history is gone.
  Solver whole(p, shapes, fluidize::testing::make_particles(thrown));
  whole.initialize();
  std::vector<DemHostState> states;
  for (int step = 1; step < 20000; ++step) {
    whole.step();
    states.push_back(whole.export_state());
    if (states.size() > 1 && holds_wall_history(states[states.size() - 2]) && !holds_wall_history(states.back())) break;
  }
  ASSERT_FALSE(holds_wall_history(states.back())) << "the sphere should hit the floor and leave it";
  const DemHostState& last_in_contact = states[states.size() - 2];

  Solver after(p, shapes, fluidize::testing::make_particles(thrown));
  after.restart_from(last_in_contact);
  after.step();  // to the step `whole` is at
  EXPECT_FALSE(holds_wall_history(after.export_state())) << "the history must end when the sphere leaves";
  int impacts = 0, first_difference = -1;
  bool in_contact = false;
  for (int step = 0; step < static_cast<int>(0.05 / p.dt); ++step) {
    whole.step();
    after.step();
    const bool holds = holds_wall_history(whole.export_state());
    impacts += holds && !in_contact;
    in_contact = holds;
    if (first_difference < 0 && whole.export_state().wall_history != after.export_state().wall_history)
      first_difference = step;
  }
  EXPECT_GE(impacts, 1) << "the sphere should hit the floor again";
  EXPECT_EQ(first_difference, -1) << "the wall histories differ from this step after the restart on";
  EXPECT_EQ(differing_components(whole, after), 0);
}

// The host SIMD lanes (core/lanes.hpp) treat contacts and particles several at a time with the
// scalar code's bits: a bed of spheres, prolate and oblate spheroids thrown together under
// gravity runs the very same trajectory with and without them, with and without cohesion. On
// builds without lanes both runs take the scalar path and the test checks determinism only.
TEST(DemPhysics, HostSimdLanesRunTheScalarTrajectoryBitwise) {
  const double d = 1e-4;
  const std::vector<Shape> mixed = mixed_shapes(d);
  const std::vector<Shape> spheres = {make_spheroid(d, 1.0, density), make_spheroid(0.7 * d, 1.0, density)};
  // Mixed shapes without and with cohesion (the spheroid pair kernel), spheres alone without and
  // with cohesion (the closed-form sphere kernel).
  const std::vector<std::pair<std::vector<Shape>, double>> cases = {
      {mixed, 0.0}, {mixed, 2.1e-21}, {spheres, 0.0}, {spheres, 2.1e-21}};
  for (const auto& [shapes, hamaker] : cases) {
    const ThrownBed bed = thrown_bed(shapes, d, hamaker);
    DemParameters scalar_p = bed.params;
    scalar_p.host_simd = false;
    SideBySide lanes_and_scalar(bed, shapes, scalar_p);
    const Solver& lanes = lanes_and_scalar.a;
    const Solver& scalar = lanes_and_scalar.b;
    long long contact_steps = 0;  // contacts summed over the steps
    lanes_and_scalar.run(10000, [&](int) { contact_steps += 10 * lanes_and_scalar.a.diagnostics().contacts; });
    std::printf("[ lanes ] %zu shapes, hamaker %g: about %lld pair contacts over the steps\n", shapes.size(), hamaker,
                contact_steps);
    EXPECT_GT(contact_steps, 20000) << "the particles should collide";
    const int different = differing_components(lanes, scalar);
    EXPECT_EQ(different, 0) << shapes.size() << " shapes, hamaker " << hamaker << ": " << different
                            << " components differ";
  }
}

// The spheroid pair kernel leaves unread the pairs the list proves apart (the gap bound of its
// build less both particles' sweeps since, kernels/neighbor_list.hpp). A proof that came too
// late would lose a contact, or change when one starts: the thrown bed, whose particles fly,
// spin and collide, must run the very trajectory of the kernel that tests every pair, with and
// without cohesion, while a good share of the candidates is skipped.
TEST(DemPhysics, SkippingPairsProvenApartKeepsTheTrajectoryBitwise) {
  const double d = 1e-4;
  const std::vector<Shape> mixed = mixed_shapes(d);
  for (const double hamaker : {0.0, 2.1e-21}) {
    const ThrownBed bed = thrown_bed(mixed, d, hamaker);
    DemParameters every_pair = bed.params;
    every_pair.skip_apart_pairs = false;
    SideBySide both(bed, mixed, every_pair);
    Solver& skipping = both.a;
    Solver& reference = both.b;
    long long candidates = 0, proven_apart = 0, contact_steps = 0;
    both.run(6000, [&](int step) {
      candidates += skipping.num_candidate_pairs();
      proven_apart += skipping.pairs_proven_apart();
      contact_steps += 10 * skipping.diagnostics().contacts;
      EXPECT_EQ(reference.pairs_proven_apart(), skipping.pairs_proven_apart()) << "step " << step;
    });
    std::printf("[ apart ] hamaker %g: %.0f %% of the candidates proven apart, about %lld pair contacts\n", hamaker,
                100.0 * proven_apart / candidates, contact_steps);
    EXPECT_GT(contact_steps, 10000) << "the particles should collide";
    EXPECT_GT(proven_apart, candidates / 10) << "the test should exercise the skip";
    const int different = differing_components(skipping, reference);
    EXPECT_EQ(different, 0) << "hamaker " << hamaker << ": " << different << " components differ";
    EXPECT_EQ(skipping.diagnostics().contacts, reference.diagnostics().contacts);
  }
}
