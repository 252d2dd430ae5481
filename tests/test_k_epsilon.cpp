// The k-epsilon model against theory: decaying homogeneous turbulence follows the model's own ODE
// solution k = k0 (1 + (C2 - 1) t e0/k0)^(-1/(C2 - 1)) at first order in dt; the strain rate of
// linear velocity fields and the variable-viscosity flux of a quadratic profile are exact; a
// turbulent channel has the flat profile and the wall friction of a turbulent channel (Dean's
// correlation), while a slow one stays laminar (Poiseuille); continuity holds as without the model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "fluid/gas_solver.hpp"
#include "fluid/gas_stencils.hpp"
#include "tests/gas_test_setup.hpp"
#include "tests/test_harness.hpp"

namespace {

using fluidize::GasGrid;
using fluidize::GasParameters;
using Solver = fluidize::GasSolver<TestExecSpace>;
using Model = fluidize::KEpsilonModel<TestExecSpace>;
using View = Kokkos::View<double*, TestMemSpace>;
using fluidize::testing::host_copy;
using fluidize::testing::NoParticles;

GasParameters column(int nx, int ny, int nz, double width, double height, double U) {
  GasParameters p = fluidize::testing::gas_column(nx, ny, nz, width, height, U);
  p.k_epsilon = true;
  return p;
}

View filled(const char* label, int n, double value) {
  View v(std::string(label), n);
  Kokkos::deep_copy(v, value);
  return v;
}

// Fills face velocities with u_d = f_d(x, y, z) at the face centres.
struct LinearField {
  double a = 0, gamma = 0, b = 0;  // u_x = a x + gamma z, u_y = b x, u_z = -a z
};

void fill_faces(const GasGrid& g, const View u[3], LinearField f) {
  for (int d = 0; d < 3; ++d) {
    const View ud = u[d];
    Kokkos::parallel_for(
        "fill", Kokkos::RangePolicy<TestExecSpace>(0, g.num_faces(d)), KOKKOS_LAMBDA(const int face) {
          int c[3];
          g.face_coords(d, face, c[0], c[1], c[2]);
          double x[3];
          for (int e = 0; e < 3; ++e) x[e] = (c[e] + (e == d ? 0.0 : 0.5)) * g.spacing(e);
          ud(face) = d == 0 ? f.a * x[0] + f.gamma * x[2] : (d == 1 ? f.b * x[0] : -f.a * x[2]);
        });
  }
}

// variable_viscous_term at every interior z-face for u_z = x^2 and mu_t = m0 + m1 x (cell centres).
View viscous_terms(const GasGrid& g, double mu, double m0, double m1) {
  View w("w", g.num_faces(2)), mu_t("mu_t", g.num_cells()), k("k", g.num_cells()), out("out", g.num_faces(2));
  const fluidize::gas_detail::LogLawWall wall;
  Kokkos::parallel_for(
      "fill", Kokkos::RangePolicy<TestExecSpace>(0, g.num_faces(2)), KOKKOS_LAMBDA(const int f) {
        int c[3];
        g.face_coords(2, f, c[0], c[1], c[2]);
        const double x = (c[0] + 0.5) * g.h.x;
        w(f) = x * x;
      });
  Kokkos::parallel_for(
      "fill", Kokkos::RangePolicy<TestExecSpace>(0, g.num_cells()), KOKKOS_LAMBDA(const int cell) {
        int c[3];
        g.cell_coords(cell, c[0], c[1], c[2]);
        mu_t(cell) = m0 + m1 * (c[0] + 0.5) * g.h.x;
      });
  Kokkos::parallel_for(
      "viscous", Kokkos::RangePolicy<TestExecSpace>(0, g.num_faces(2)), KOKKOS_LAMBDA(const int f) {
        int c[3];
        g.face_coords(2, f, c[0], c[1], c[2]);
        out(f) = g.face_kind(2, c[2]) == fluidize::FaceKind::interior
                     ? fluidize::gas_detail::variable_viscous_term(g, w, mu_t, k, wall, mu, 2, c)
                     : 0.0;
      });
  return out;
}

TEST(KEpsilon, HomogeneousTurbulenceDecaysAsTheModelsOdeAtFirstOrder) {
  // A closed, quiescent box (no inflow, no gravity): the velocity stays zero, so k and e only
  // decay: dk/dt = -e, de/dt = -C2 e^2/k.
  const double k0 = 0.02, e0 = 0.5, C2 = 1.92, t_end = 0.2;  // t_end = 5 k0/e0 ... k falls 3-fold
  const double n = 1 / (C2 - 1);
  const auto exact_k = [&](double t) { return k0 * std::pow(1 + (C2 - 1) * e0 / k0 * t, -n); };
  const auto exact_e = [&](double t) { return e0 * std::pow(1 + (C2 - 1) * e0 / k0 * t, -n - 1); };
  double previous_error = 0;
  for (int refinement = 0; refinement < 2; ++refinement) {
    GasParameters p = column(4, 1, 6, 0.04, 0.06, 0.0);
    p.dt = 1e-3 / (1 << refinement);
    p.turbulence.wall_functions = false;
    Solver gas(p);
    NoParticles none(p.grid.num_cells());
    gas.initialize(none.porosity);
    const int cells = p.grid.num_cells();
    gas.turbulence()->set_state(filled("k", cells, k0), filled("e", cells, e0));
    const int steps = static_cast<int>(std::lround(t_end / p.dt));
    for (int s = 0; s < steps; ++s) gas.step(none.porosity, none.solid, none.drag, none.source);
    const auto k = host_copy(gas.turbulence()->kinetic_energy());
    const auto e = host_copy(gas.turbulence()->dissipation());
    double error = 0;
    for (int c = 0; c < cells; ++c) {
      error = std::fmax(error, std::abs(k[c] / exact_k(t_end) - 1));
      EXPECT_NEAR(e[c] / exact_e(t_end), 1, 0.03);
      EXPECT_EQ(k[c], k[0]) << "homogeneous turbulence must stay homogeneous (cell " << c << ")";
    }
    EXPECT_LT(error, 0.02 / (1 << refinement)) << "dt " << p.dt;
    if (refinement == 1) {
      // First order: halving dt halves the error.
      EXPECT_NEAR(previous_error / error, 2.0, 0.15);
    }
    previous_error = error;
  }
}

TEST(KEpsilon, StrainRateOfLinearFieldsIsExact) {
  GasParameters p = column(6, 3, 7, 0.06, 0.07, 1.0);
  p.dt = 1e-4;
  const GasGrid& g = p.grid;
  Model model(g, p.density, p.viscosity, p.dt, 1.0, p.turbulence);
  View u[3];
  for (int d = 0; d < 3; ++d) u[d] = View("u", g.num_faces(d));
  View out("S2", g.num_cells());
  struct Case {
    LinearField field;
    double expected;
  };
  // 2 S:S: shear gamma^2; plane strain 4 a^2; the x-y shear b^2 (u_y = b x); all together add up
  // with the cross term of the two shears absent (they are in different planes).
  const Case cases[] = {{{0, 3.0, 0}, 9.0}, {{2.0, 0, 0}, 16.0}, {{0, 0, 5.0}, 25.0}, {{2.0, 3.0, 5.0}, 50.0}};
  for (const Case& c : cases) {
    fill_faces(g, u, c.field);
    model.strain_rate_squared(u, out);
    const auto s2 = host_copy(out);
    for (int cell = 0; cell < g.num_cells(); ++cell) {
      int i, j, k;
      g.cell_coords(cell, i, j, k);
      if (i == 0 || i == g.nx - 1 || k == 0 || k == g.nz - 1) continue;  // beside a boundary's ghost
      EXPECT_NEAR(s2[cell], c.expected, 1e-9 * c.expected) << "cell " << i << " " << j << " " << k;
    }
  }
}

TEST(KEpsilon, VariableViscosityFluxOfAQuadraticProfileIsExact) {
  // d/dx((mu + m0 + m1 x) d(x^2)/dx) = 2 (mu + m0) + 4 m1 x at the face's x.
  GasParameters p = column(8, 1, 5, 0.08, 0.05, 1.0);
  const GasGrid& g = p.grid;
  const double mu = 1.8e-5, m0 = 3e-4, m1 = 0.02;
  const auto out = host_copy(viscous_terms(g, mu, m0, m1));
  int checked = 0;
  for (int f = 0; f < g.num_faces(2); ++f) {
    int c[3];
    g.face_coords(2, f, c[0], c[1], c[2]);
    if (g.face_kind(2, c[2]) != fluidize::FaceKind::interior || c[0] == 0 || c[0] == g.nx - 1) continue;
    const double x = (c[0] + 0.5) * g.h.x;
    const double expected = 2 * (mu + m0) + 4 * m1 * x;
    EXPECT_NEAR(out[f], expected, 1e-9 * expected) << "face " << c[0] << " " << c[2];
    ++checked;
  }
  EXPECT_EQ(checked, (g.nx - 2) * (g.nz - 1));
  // And with mu_t = 0 it is the laminar stencil mu lap u, whose value for x^2 is 2 mu.
  const auto laminar = host_copy(viscous_terms(g, mu, 0, 0));
  for (int f = 0; f < g.num_faces(2); ++f) {
    int c[3];
    g.face_coords(2, f, c[0], c[1], c[2]);
    if (g.face_kind(2, c[2]) == fluidize::FaceKind::interior && c[0] > 0 && c[0] < g.nx - 1) {
      EXPECT_NEAR(laminar[f], 2 * mu, 1e-9 * mu);
    }
  }
}

struct ChannelResult {
  double pressure_gradient = 0;  // -dp/dz over the upper half [Pa/m]
  double peak_to_mean = 0;       // centreline / mean velocity at the outlet layer
  double max_viscosity_ratio = 0;
  double continuity = 0;
  double worst_layer_flux = 0;  // max |eps u_z mean - U| / U over layers
};

ChannelResult run_channel(int nx, int nz, double W, double H, double U, double flow_throughs) {
  GasParameters p = column(nx, 1, nz, W, H, U);
  p.dt = std::fmin(0.25 * p.grid.h.x / U, 0.2 * p.grid.h.x * p.grid.h.x * p.density / p.viscosity);
  Solver gas(p);
  NoParticles none(p.grid.num_cells());
  gas.initialize(none.porosity);
  fluidize::GasStepReport report;
  const int steps = static_cast<int>(flow_throughs * H / U / p.dt);
  for (int s = 0; s < steps; ++s) report = gas.step(none.porosity, none.solid, none.drag, none.source);
  EXPECT_TRUE(report.cg_converged);
  ChannelResult r;
  const auto layers = gas.layer_mean_pressures();
  r.pressure_gradient = (layers[nz / 2] - layers[nz - 2]) / ((nz - 2 - nz / 2) * p.grid.h.z);
  const auto w = host_copy(gas.face_velocity(2));
  double peak = 0, mean = 0;
  for (int i = 0; i < nx; ++i) {
    const double v = w[p.grid.face(2, i, 0, nz - 1)];
    peak = std::fmax(peak, v);
    mean += v / nx;
  }
  r.peak_to_mean = peak / mean;
  r.max_viscosity_ratio = report.turbulence.max_viscosity_ratio;
  r.continuity = report.continuity_residual;
  for (int m = 0; m <= nz; ++m)
    r.worst_layer_flux = std::fmax(r.worst_layer_flux, std::abs(gas.layer_superficial_velocity(m) / U - 1));
  return r;
}

TEST(KEpsilon, TurbulentChannelIsFlatAndHasTurbulentWallFriction) {
  // Re = rho U W / mu = 8000: a turbulent channel. Dean's correlation for the skin friction of a
  // fully developed channel, C_f = 0.073 Re^-0.25, gives -dp/dz = 2 tau_w / W with
  // tau_w = C_f rho U^2 / 2; laminar flow would need 12 mu U / W^2, five times less.
  const double W = 0.06, H = 0.9, U = 2.0, rho = 1.205, mu = 1.8e-5;
  const ChannelResult r = run_channel(12, 90, W, H, U, 4);
  const double re = rho * U * W / mu;
  const double dean = 2 * (0.073 * std::pow(re, -0.25) * 0.5 * rho * U * U) / W;
  const double laminar = 12 * mu * U / (W * W);
  std::printf("turbulent channel: -dp/dz %.4g Pa/m (Dean %.4g, laminar %.4g), peak/mean %.4f, max mu_t/mu %.1f\n",
              r.pressure_gradient, dean, laminar, r.peak_to_mean, r.max_viscosity_ratio);
  EXPECT_GT(r.max_viscosity_ratio, 10) << "no turbulence produced";
  EXPECT_GT(r.peak_to_mean, 1.05);
  EXPECT_LT(r.peak_to_mean, 1.3) << "a laminar profile peaks at 1.5";
  EXPECT_NEAR(r.pressure_gradient / dean, 1, 0.1) << "Dean " << dean << " Pa/m, laminar " << laminar << " Pa/m";
  EXPECT_LT(r.continuity, 1e-9 * U / (H / 90));
  EXPECT_LT(r.worst_layer_flux, 1e-9);
}

TEST(KEpsilon, SlowChannelStaysLaminar) {
  // Re = 6: the inflow's turbulence (5 %) decays and the wall friction is Poiseuille's.
  const double W = 0.01, H = 0.1, U = 0.01, mu = 1.8e-5;
  const ChannelResult r = run_channel(12, 40, W, H, U, 3);
  EXPECT_LT(r.max_viscosity_ratio, 0.25);
  EXPECT_NEAR(r.pressure_gradient / (12 * mu * U / (W * W)), 1, 0.03);
}

}  // namespace
