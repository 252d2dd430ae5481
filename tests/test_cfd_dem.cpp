// The coupled CFD-DEM loop against theory: a single particle falling through a tall quiescent
// column reaches the terminal velocity where its Hoelzer-Sommerfeld drag balances weight minus
// buoyancy (the buoyancy coming from the gas's own hydrostatic pressure gradient), for a sphere
// and for a prolate spheroid falling end-on and broadside; the phases exchange momentum exactly
// while the particle crosses cell faces.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/constants.hpp"
#include "core/quaternion.hpp"
#include "coupling/coupled_step.hpp"
#include "fluid/drag_laws.hpp"
#include "tests/dem_test_setup.hpp"

namespace {

using fluidize::pi;

using fluidize::CouplingSettings;
using fluidize::DemParameters;
using fluidize::Quat;
using fluidize::Shape;
using fluidize::Vec3;
using Dem = fluidize::DemSolver<TestExecSpace>;
using Coupler = fluidize::CfdDemCoupler<TestExecSpace>;

constexpr double rho_f = 1.205, mu_f = 1.8e-5, g = 9.81;

// Force balance (m - rho_f V) g = |f_d(v)| solved by bisection with the same drag law.
double terminal_velocity(const Shape& s, Vec3 axis) {
  fluidize::DragInput in;
  in.porosity = 1;
  in.d_p = s.equivalent_diameter;
  in.rho_f = rho_f;
  in.mu_f = mu_f;
  in.r_e = s.semi_axes.x;
  in.r_p = s.semi_axes.z;
  in.axis = axis;
  const double net_weight = (s.mass - rho_f * s.volume) * g;
  double lo = 0, hi = 100;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    in.slip = {0, 0, mid};
    (norm(fluidize::hoelzer_sommerfeld_drag(in)) < net_weight ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct Fall {
  double speed, expected, worst_imbalance;
};

Fall fall_through_column(const Shape& s, Quat orientation) {
  const double cell = 0.01;
  DemParameters p;
  p.box = fluidize::testing::open_box({0, 0, 0}, {3 * cell, cell, 20 * cell}, true);
  p.gravity = {0, 0, -g};
  p.dt = 2e-5;  // no contacts: only the drag relaxation time (~0.03 s) limits it
  p.skin = 0.1 * s.equivalent_diameter;
  Dem dem(p, {s}, fluidize::testing::make_particles({{0, {1.5 * cell, 0.5 * cell, 18 * cell}, orientation, {}, {}}}));
  CouplingSettings c;
  c.gas.grid.lo = {0, 0, 0};
  c.gas.grid.h = {cell, cell, cell};
  c.gas.grid.nx = 3;
  c.gas.grid.ny = 1;
  c.gas.grid.nz = 20;
  c.gas.density = rho_f;
  c.gas.viscosity = mu_f;
  c.gas.gravity = p.gravity;
  c.dem_steps_per_gas_step = 5;
  c.gas.dt = c.dem_steps_per_gas_step * p.dt;
  c.probe_height = 0.19;
  Coupler coupler(c, dem);
  fluidize::CoupledStep<TestExecSpace> step(dem, &coupler);
  step.start_gas();
  dem.initialize();
  const Vec3 axis = fluidize::rotate(orientation, Vec3{0, 0, 1});
  Fall f{0, terminal_velocity(s, axis), 0};
  const int steps = static_cast<int>(0.25 / p.dt);  // ~7 relaxation times
  for (int k = 1; k <= steps; ++k)
    if (step.advance()) f.worst_imbalance = std::fmax(f.worst_imbalance, coupler.last().momentum_imbalance);
  f.speed = -fluidize::testing::read_back(dem.particles()).velocity[0].z;
  return f;
}

TEST(CfdDem, SingleParticleReachesTheHoelzerSommerfeldTerminalVelocity) {
  const double d = 100e-6;
  const Shape sphere = fluidize::make_spheroid(d, 1.0, 1349.5);
  const Shape prolate = fluidize::make_spheroid(d, 2.5, 1349.5);
  const Quat upright{1, 0, 0, 0};
  const Quat lying = fluidize::axis_angle({1, 0, 0}, 0.5 * pi);
  const Fall a = fall_through_column(sphere, upright);
  const Fall b = fall_through_column(prolate, upright);
  const Fall c = fall_through_column(prolate, lying);
  std::printf("terminal velocity [m/s]: sphere %.5f (balance %.5f), prolate end-on %.5f (%.5f), broadside %.5f (%.5f)\n",
              a.speed, a.expected, b.speed, b.expected, c.speed, c.expected);
  for (const Fall& f : {a, b, c}) {
    EXPECT_NEAR(f.speed / f.expected, 1.0, 0.01);
    EXPECT_LT(f.worst_imbalance, 1e-12);
  }
  EXPECT_GT(b.expected, c.expected * 1.05);  // end-on falls faster: the orientation matters
}

}  // namespace
