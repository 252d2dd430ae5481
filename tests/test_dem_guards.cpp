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

}  // namespace
