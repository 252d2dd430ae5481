// The gas solver without particles against theory: a channel between no-slip walls fed with a
// uniform inflow develops plane Poiseuille flow, whose pressure gradient -12 mu U / W^2 and
// parabolic profile it must reproduce (and, to round-off, the discrete 1-D solution of its own
// stencil); the averaged continuity equation holds to round-off, also with a porosity that
// changes in time and space; a quiescent column is hydrostatic.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/constants.hpp"
#include "fluid/gas_solver.hpp"
#include "tests/gas_test_setup.hpp"
#include "tests/test_harness.hpp"

namespace {

using fluidize::pi;

using fluidize::GasGrid;
using fluidize::GasParameters;
using Solver = fluidize::GasSolver<TestExecSpace>;
using fluidize::testing::host_copy;
using fluidize::testing::NoParticles;


GasParameters channel(int nx, int nz, double width, double height, double U) {
  return fluidize::testing::gas_column(nx, 1, nz, width, height, U);
}

// The discrete steady 1-D problem mu (w_{i+1} - 2 w_i + w_{i-1}) / h^2 = G with mirrored ghosts
// at both walls, scaled to mean U: returns G (Thomas algorithm).
double discrete_poiseuille_gradient(int n, double h, double mu, double U) {
  std::vector<double> a(n, 1), b(n, -2), c(n, 1), r(n, h * h / mu);
  b[0] = -3;
  b[n - 1] = -3;
  for (int i = 1; i < n; ++i) {
    const double m = a[i] / b[i - 1];
    b[i] -= m * c[i - 1];
    r[i] -= m * r[i - 1];
  }
  std::vector<double> w(n);
  w[n - 1] = r[n - 1] / b[n - 1];
  for (int i = n - 2; i >= 0; --i) w[i] = (r[i] - c[i] * w[i + 1]) / b[i];
  double mean = 0;
  for (double v : w) mean += v / n;
  return U / mean;  // w is the profile for G = 1
}

TEST(GasColumn, ChannelDevelopsPoiseuilleFlowWithTheWallFrictionPressureGradient) {
  const int nx = 16, nz = 40;
  const double W = 0.01, H = 0.08, U = 0.01;
  GasParameters p = channel(nx, nz, W, H, U);
  const double nu = p.viscosity / p.density;
  p.dt = 0.2 * p.grid.h.x * p.grid.h.x / nu;
  Solver gas(p);
  NoParticles none(p.grid.num_cells());
  gas.initialize(none.porosity);
  fluidize::GasStepReport report;
  const int steps = static_cast<int>(12 * W * W / nu / p.dt / (pi * pi));  // slowest mode decays e^-12
  for (int s = 0; s < steps; ++s) report = gas.step(none.porosity, none.solid, none.drag, none.source);
  EXPECT_TRUE(report.cg_converged);
  EXPECT_LT(report.continuity_residual, 1e-9 * U / p.grid.h.z);

  // Pressure gradient in the developed part (the entrance length is ~0.05 Re W, a few cells).
  const int k1 = 15, k2 = 35;
  const std::vector<double> layer = gas.layer_mean_pressures();
  const double dpdz = (layer[k2] - layer[k1]) / ((k2 - k1) * p.grid.h.z);
  const double analytic = -12 * p.viscosity * U / (W * W);
  const double discrete = discrete_poiseuille_gradient(nx, p.grid.h.x, p.viscosity, U);
  EXPECT_NEAR(dpdz / discrete, 1.0, 1e-6) << dpdz << " vs discrete " << discrete;
  EXPECT_NEAR(dpdz / analytic, 1.0, 0.02) << dpdz << " vs analytic " << analytic;

  // Parabolic profile at mid height, and every layer carries U (continuity).
  const auto w = host_copy(gas.face_velocity(2));
  const GasGrid& g = p.grid;
  double worst = 0;
  for (int i = 0; i < nx; ++i) {
    const double x = (i + 0.5) * g.h.x;
    const double parabola = 6 * U * x * (W - x) / (W * W);
    worst = std::fmax(worst, std::abs(w[g.face(2, i, 0, nz / 2)] - parabola) / (1.5 * U));
  }
  EXPECT_LT(worst, 0.01);
  for (int m = 0; m <= nz; m += 5) EXPECT_NEAR(gas.layer_superficial_velocity(m), U, 1e-10 * U) << "layer " << m;
}

// A porosity field that moves through the grid: the projection must satisfy
// d(eps)/dt + div(eps u) = 0 cell by cell, with the time derivative, to the solver tolerance.
TEST(GasColumn, AveragedContinuityHoldsWithATimeDependentPorosity) {
  const int nx = 8, nz = 24;
  GasParameters p = channel(nx, nz, 0.02, 0.06, 0.05);
  p.grid.ny = 2;  // two periodic cells across the thickness, so y-fluxes matter too
  p.dt = 1e-3;
  Solver gas(p);
  const int n = p.grid.num_cells();
  NoParticles field(n);
  auto eps_h = Kokkos::create_mirror_view(field.porosity);
  auto set_porosity = [&](double t) {
    for (int c = 0; c < n; ++c) {
      int i, j, k;
      p.grid.cell_coords(c, i, j, k);
      eps_h(c) = 0.7 + 0.2 * std::sin(2 * pi * (k * p.grid.h.z / 0.06 - 5 * t)) * std::cos(pi * (i + 0.5) / nx) +
                 0.03 * j;
    }
    Kokkos::deep_copy(field.porosity, eps_h);
  };
  set_porosity(0);
  gas.initialize(field.porosity);
  for (int s = 1; s <= 40; ++s) {
    set_porosity(s * p.dt);
    const auto report = gas.step(field.porosity, field.solid, field.drag, field.source);
    ASSERT_TRUE(report.cg_converged) << "step " << s;
    // d(eps)/dt is ~ 0.2 * 2 pi * 5 = 6 1/s here; the residual must be round-off against it.
    EXPECT_LT(report.continuity_residual, 1e-8) << "step " << s;
  }
}

// No inflow, gravity on: the gas stays at rest and p = rho g (H - z) to round-off.
TEST(GasColumn, QuiescentColumnIsHydrostatic) {
  GasParameters p = channel(4, 20, 0.01, 0.1, 0.0);
  p.gravity = {0, 0, -9.81};
  p.dt = 1e-3;
  Solver gas(p);
  NoParticles none(p.grid.num_cells());
  gas.initialize(none.porosity);
  for (int s = 0; s < 5; ++s) gas.step(none.porosity, none.solid, none.drag, none.source);
  const std::vector<double> layer = gas.layer_mean_pressures();
  for (int k = 0; k < p.grid.nz; ++k) {
    const double z = (k + 0.5) * p.grid.h.z;
    EXPECT_NEAR(layer[k], p.density * 9.81 * (0.1 - z), 1e-9) << "layer " << k;
  }
  double max_speed = 0;
  for (int d = 0; d < 3; ++d)
    for (double v : host_copy(gas.face_velocity(d))) max_speed = std::fmax(max_speed, std::abs(v));
  EXPECT_LT(max_speed, 1e-12);
}

}  // namespace
