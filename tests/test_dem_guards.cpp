// Nothing lost or wrong without a word: particles leaving the box are counted and kept, a
// non-finite state is found and named, the deepest overlap is reported.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/dem_test_setup.hpp"

namespace {

using namespace fluidize;
using fluidize::testing::PlacedParticle;
using Solver = DemSolver<TestExecSpace>;

DemParameters small_box() {
  DemParameters p;
  p.box = fluidize::testing::open_box({0, 0, 0}, {0.02, 0.02, 0.02});
  p.gravity = {0, 0, -9.81};
  p.dt = 5e-6;
  p.skin = 1e-4;
  return p;
}

void poison_velocity(ParticleState<TestMemSpace>& s, int i) {
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.velocity);
  v(i, 1) = std::numeric_limits<double>::quiet_NaN();
  Kokkos::deep_copy(s.velocity, v);
}

TEST(DemGuards, ParticleLeavingTheBoxIsCountedAndKept) {
  const Shape s = make_spheroid(1e-3, 1.0, 1349.5);
  Solver solver(small_box(), {s},
                fluidize::testing::make_particles({{0, {0.01, 0.01, 0.0195}, Quat{}, {0, 0, 1.0}, {}},
                                                   {0, {0.005, 0.01, 0.005}, Quat{}, {}, {}}}));
  solver.initialize();
  EXPECT_EQ(solver.diagnostics().outside_domain, 0);
  for (int k = 0; k < 400; ++k) solver.step();  // 2 ms at 1 m/s: 2 mm up, past the open top
  EXPECT_EQ(solver.diagnostics().outside_domain, 1);
  EXPECT_EQ(solver.particles().size(), 2);
  // It is still simulated: gravity brings it back within 2 v/g = 0.2 s.
  for (int k = 0; k < 60000; ++k) solver.step();
  EXPECT_EQ(solver.diagnostics().outside_domain, 0);
}

TEST(DemGuards, NonFiniteStateNamesTheParticle) {
  const Shape s = make_spheroid(1e-3, 2.0, 1349.5);
  std::vector<PlacedParticle> placed;
  for (int i = 0; i < 5; ++i) placed.push_back({0, {0.003 + 0.003 * i, 0.01, 0.01}, Quat{}, {}, {}});
  Solver solver(small_box(), {s}, fluidize::testing::make_particles(placed));
  solver.initialize();
  EXPECT_EQ(solver.diagnostics().first_non_finite, -1);
  poison_velocity(solver.particles(), fluidize::testing::index_of_placed(solver.particles())[3]);
  solver.step();
  // The diagnostic is an index (the solver reorders particles): the one it names is the fourth placed.
  const int bad = solver.diagnostics().first_non_finite;
  ASSERT_GE(bad, 0);
  auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.particles().id);
  EXPECT_EQ(id(bad), 103);
}

TEST(DemGuards, WorstOverlapNamesThePairAndItsDepth) {
  const Shape s = make_spheroid(1e-3, 1.0, 1349.5);
  // Particles 100 and 101 (ids) overlap by 1 % of d; 102 rests lightly on the floor.
  Solver solver(small_box(), {s},
                fluidize::testing::make_particles({{0, {0.005, 0.01, 0.01}, Quat{}, {}, {}},
                                                   {0, {0.005 + 0.99e-3, 0.01, 0.01}, Quat{}, {}, {}},
                                                   {0, {0.015, 0.01, 0.4999e-3}, Quat{}, {}, {}}}));
  solver.initialize();
  const WorstOverlap w = solver.worst_overlap();
  EXPECT_EQ(w.id_i, 100);
  EXPECT_EQ(w.id_j, 101);
  EXPECT_NEAR(w.ratio, 0.01, 1e-9);
  EXPECT_NEAR(solver.diagnostics().max_overlap_ratio, 0.01, 1e-9);
}

// The time step's guard reads the largest normal approach speed of touching surfaces: two
// particles meeting head-on at +-v approach at 2 v (measured at their first touching step, before
// the contact has slowed them), a particle striking the floor at its own speed; the bounce that
// follows is slower and leaves the record. Closed-form spheres, spheroids (the GP kernel) and
// spheres with cohesion (the spheroid kernel's sphere branch) alike, and through a restart.
DemParameters weightless_box() {
  DemParameters p = small_box();
  p.gravity = {0, 0, 0};
  p.dt = 2e-7;
  return p;
}

double approach_after_collision(const Shape& s, DemParameters p, double v, Vec3 direction) {
  const Vec3 c{0.01, 0.01, 0.01};
  const double gap = 0.1 * s.bounding_radius;
  const Vec3 offset = (s.semi_axes.z + 0.5 * gap) * direction;
  Solver solver(p, {s},
                fluidize::testing::make_particles({{0, c - offset, Quat{}, v * direction, {}},
                                                   {0, c + offset, Quat{}, -v * direction, {}}}));
  solver.initialize();
  EXPECT_EQ(solver.max_approach_speed(), 0.0);
  const int steps = static_cast<int>(2 * gap / (2 * v) / p.dt) + 4000;  // meet, touch, part
  for (int k = 0; k < steps; ++k) solver.step();
  EXPECT_EQ(solver.diagnostics().contacts, 0) << "the pair should have parted";
  const DemHostState state = solver.export_state();
  EXPECT_EQ(state.max_approach_speed, solver.max_approach_speed());
  Solver restarted(p, {s}, fluidize::testing::make_particles({{0, c - offset, Quat{}, {}, {}},
                                                               {0, c + offset, Quat{}, {}, {}}}));
  restarted.restart_from(state);
  EXPECT_EQ(restarted.max_approach_speed(), state.max_approach_speed);
  return solver.max_approach_speed();
}

TEST(DemGuards, HeadOnApproachSpeedIsMonitored) {
  const double v = 0.3;
  const Vec3 along_x{1, 0, 0}, along_z{0, 0, 1};
  // Spheres (closed form) along x; the relative speed at first touch is 2v less at most the
  // step's own deceleration (none: the contact force comes after the touch).
  const double spheres = approach_after_collision(make_spheroid(1e-3, 1.0, 1349.5), weightless_box(), v, along_x);
  EXPECT_NEAR(spheres, 2 * v, 1e-9);
  // Prolate spheroids tip to tip along their axis (z): the GP kernel.
  const double prolates = approach_after_collision(make_spheroid(1e-3, 2.0, 1349.5), weightless_box(), v, along_z);
  EXPECT_NEAR(prolates, 2 * v, 1e-9);
  // Cohesive spheres: the attraction speeds them up on the way in (by far less than 1e-6 m/s here).
  DemParameters cohesive = weightless_box();
  cohesive.vdw.hamaker = 2.1e-21;
  cohesive.vdw.h_max = 2e-9;
  const double sticky = approach_after_collision(make_spheroid(1e-3, 1.0, 1349.5), cohesive, v, along_x);
  EXPECT_NEAR(sticky, 2 * v, 1e-6);
}

TEST(DemGuards, WallApproachSpeedIsMonitored) {
  const Shape s = make_spheroid(1e-3, 1.0, 1349.5);
  DemParameters p = weightless_box();
  Solver solver(p, {s}, fluidize::testing::make_particles({{0, {0.01, 0.01, 0.6e-3}, Quat{}, {0, 0, -0.4}, {}}}));
  solver.initialize();
  for (int k = 0; k < 4000; ++k) solver.step();  // 0.1 mm to the floor at 0.4 m/s, touch, rebound
  EXPECT_GT(solver.diagnostics().max_speed, 0.0);
  EXPECT_NEAR(solver.max_approach_speed(), 0.4, 1e-9);
}

}  // namespace
