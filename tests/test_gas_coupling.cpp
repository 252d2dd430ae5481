// Particles and gas together against theory and conservation laws: the porosity holds exactly
// the particles' volume (also straddling faces and the periodic seam); the force the gas receives
// is exactly minus the particle-fluid forces; a frozen packed bed gives the pressure gradient its
// drag law predicts and that Ergun's equation predicts within the law's known spread.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "fluid/drag_laws.hpp"
#include "fluid/particle_gas_coupling.hpp"
#include "tests/dem_test_setup.hpp"

namespace {

using fluidize::DragLaw;
using fluidize::GasParameters;
using fluidize::Quat;
using fluidize::Shape;
using fluidize::Vec3;
using fluidize::testing::make_particles;
using fluidize::testing::PlacedParticle;
using Gas = fluidize::GasSolver<TestExecSpace>;
using Coupling = fluidize::ParticleGasCoupling<TestExecSpace>;

GasParameters column(int nx, int ny, int nz, double cell, double thickness) {
  GasParameters p;
  p.grid.lo = {0, 0, 0};
  p.grid.nx = nx;
  p.grid.ny = ny;
  p.grid.nz = nz;
  p.grid.h = {cell, thickness / ny, cell};
  p.grid.periodic_y = true;
  return p;
}

Quat random_orientation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  Quat q{n(rng), n(rng), n(rng), n(rng)};
  return fluidize::normalized(q);
}

std::vector<Shape> mixed_shapes(double d) {
  return {fluidize::make_spheroid(d, 1.0, 1349.5), fluidize::make_spheroid(d, 0.25, 1349.5),
          fluidize::make_spheroid(d, 3.5, 1349.5)};
}

// Random particles anywhere in the box, many straddling faces, some across the periodic seam.
std::vector<PlacedParticle> random_particles(int n, Vec3 extent, std::mt19937_64& rng, double speed) {
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<PlacedParticle> placed(n);
  for (int i = 0; i < n; ++i) {
    placed[i].shape = i % 3;
    placed[i].position = {extent.x * (0.05 + 0.9 * u(rng)), extent.y * u(rng), extent.z * (0.05 + 0.9 * u(rng))};
    if (i % 7 == 0) placed[i].position.y = extent.y * (i % 2 ? 1e-9 : 1 - 1e-9);  // on the seam
    placed[i].orientation = random_orientation(rng);
    placed[i].velocity = {speed * (u(rng) - 0.5), speed * (u(rng) - 0.5), speed * (u(rng) - 0.5)};
  }
  return placed;
}

double solid_volume_in_cells(const Coupling& c, const fluidize::GasGrid& g) {
  auto eps = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.porosity());
  double sum = 0;
  for (int k = 0; k < g.num_cells(); ++k) sum += (1 - eps(k)) * g.cell_volume();
  return sum;
}

TEST(GasCoupling, PorosityHoldsExactlyTheParticlesVolume) {
  std::mt19937_64 rng(7);
  const double d = 1e-3;
  const auto shapes = mixed_shapes(d);
  for (int ny : {1, 2, 3}) {
    GasParameters p = column(6, ny, 10, 3.5 * d, 9 * d);
    const Vec3 extent{6 * 3.5 * d, 9 * d, 10 * 3.5 * d};
    const auto placed = random_particles(300, extent, rng, 0);
    double expected = 0;
    for (const auto& q : placed) expected += shapes[q.shape].volume;
    auto particles = make_particles(placed);
    fluidize::ShapeTable<TestMemSpace> table(shapes);
    Coupling coupling(p.grid, 1.205, 1.8e-5, DragLaw::hoelzer_sommerfeld, table, particles.size());
    coupling.locate(particles);
    EXPECT_NEAR(solid_volume_in_cells(coupling, p.grid) / expected, 1.0, 1e-13) << "ny = " << ny;
  }
}

// A particle that moves across a face hands its volume over gradually (no jump of a whole
// particle volume) and never loses any.
TEST(GasCoupling, PorosityChangesSmoothlyAsAParticleCrossesAFace) {
  const double d = 1e-3, cell = 3 * d;
  GasParameters p = column(4, 1, 4, cell, 2 * d);
  const auto shapes = mixed_shapes(d);
  fluidize::ShapeTable<TestMemSpace> table(shapes);
  double previous = -1, largest_jump = 0;
  for (int s = 0; s <= 60; ++s) {
    PlacedParticle one;
    one.position = {cell * (1.5 + s / 60.0), d, 1.5 * cell};
    one.orientation = Quat{1, 0, 0, 0};
    auto particles = make_particles({one});
    Coupling coupling(p.grid, 1.205, 1.8e-5, DragLaw::hoelzer_sommerfeld, table, 1);
    coupling.locate(particles);
    auto eps = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), coupling.porosity());
    const double in_cell_1 = (1 - eps(p.grid.cell(1, 0, 1))) * p.grid.cell_volume() / shapes[0].volume;
    const double in_cell_2 = (1 - eps(p.grid.cell(2, 0, 1))) * p.grid.cell_volume() / shapes[0].volume;
    EXPECT_NEAR(in_cell_1 + in_cell_2, 1.0, 1e-14);
    if (previous >= 0) largest_jump = std::fmax(largest_jump, std::abs(in_cell_1 - previous));
    previous = in_cell_1;
  }
  EXPECT_NEAR(previous, 0.0, 1e-14);  // ended wholly in cell 2
  EXPECT_LT(largest_jump, 0.1);       // 256 samples, 1/60 of a cell (1/20 d_p) per move
}

// Particles held fixed in a gas column: the coupling and the gas built over them, and one
// coupled gas step (coefficients from the particles, gas step, forces back on the particles).
struct FixedParticlesInGas {
  fluidize::ShapeTable<TestMemSpace> table;
  fluidize::ParticleState<TestMemSpace> particles;
  Coupling coupling;
  Gas gas;
  Kokkos::View<double* [3], TestMemSpace> force;
  FixedParticlesInGas(const GasParameters& p, DragLaw law, const std::vector<Shape>& shapes,
                      const std::vector<PlacedParticle>& placed)
      : table(shapes),
        particles(make_particles(placed)),
        coupling(p.grid, p.density, p.viscosity, law, table, particles.size()),
        gas(p),
        force("force", particles.size()) {
    coupling.locate(particles);
    gas.initialize(coupling.porosity());
  }
  fluidize::GasStepReport step() {
    coupling.exchange_coefficients(particles, gas);
    const auto report =
        gas.step(coupling.porosity(), coupling.solid_fraction(), coupling.drag_coefficient(), coupling.drag_source());
    coupling.particle_forces(particles, gas, force);
    return report;
  }
};

// Newton's third law between the phases: after the gas step the sum of the forces on the
// particles equals minus what the gas received, to round-off.
TEST(GasCoupling, ForceOnParticlesIsMinusForceOnGasEachStep) {
  std::mt19937_64 rng(11);
  const double d = 1e-3;
  const auto shapes = mixed_shapes(d);
  for (int ny : {1, 2}) {
    GasParameters p = column(6, ny, 12, 3 * d, 6 * d);
    p.superficial_velocity = 0.4;
    p.dt = 2e-4;
    const Vec3 extent{18 * d, 6 * d, 36 * d};
    FixedParticlesInGas fixed(p, DragLaw::hoelzer_sommerfeld, shapes, random_particles(400, extent, rng, 0.3));
    for (int s = 0; s < 5; ++s) {
      ASSERT_TRUE(fixed.step().cg_converged);
      const auto t = fixed.coupling.totals(fixed.gas);
      const double scale = fluidize::norm(t.drag) + fluidize::norm(t.pressure);
      ASSERT_GT(scale, 0);
      EXPECT_LT(fluidize::norm(t.on_particles + t.on_gas), 1e-12 * scale) << "ny " << ny << " step " << s;
    }
  }
}

// Spheres of d_p on a regular lattice, 27 per cell, none crossing a face: uniform porosity
// 1 - pi/6 * 27 d^3 / dV. Steady gas through the fixed bed: -dp/dz - rho g = n f_d(eps, U/eps)/eps.
// A uniform packed bed: per_edge^3 (27 by default) particles per cell on a cubic lattice, in cell
// layers [k_begin, k_end) of a column nx cells wide and one cell thick.
std::vector<PlacedParticle> lattice_bed(int nx, int k_begin, int k_end, double cell, int per_edge = 3) {
  const int m = per_edge;
  std::vector<PlacedParticle> placed;
  for (int k = k_begin; k < k_end; ++k)
    for (int i = 0; i < nx; ++i)
      for (int a = 0; a < m; ++a)
        for (int b = 0; b < m; ++b)
          for (int c = 0; c < m; ++c) {
            PlacedParticle q;
            q.position = {(i + (a + 0.5) / m) * cell, (b + 0.5) / m * cell, (k + (c + 0.5) / m) * cell};
            q.orientation = Quat{1, 0, 0, 0};
            placed.push_back(q);
          }
  return placed;
}

// A column nx x nz cells of edge `cell`, one cell thick, with gravity and superficial velocity U:
// the set-up of the frozen lattice beds.
GasParameters bed_column(int nx, int nz, double cell, double U) {
  GasParameters p = column(nx, 1, nz, cell, cell);
  p.superficial_velocity = U;
  p.dt = 1e-4;
  p.gravity = {0, 0, -9.81};
  return p;
}

struct FrozenBedResult {
  double measured, predicted, ergun, eps;
};

FrozenBedResult frozen_bed(DragLaw law, double U) {
  const double d = 1e-3, cell = 3 * d;
  const GasParameters p = bed_column(4, 24, cell, U);
  const std::vector<PlacedParticle> placed = lattice_bed(4, 2, 18, cell);
  const std::vector<Shape> shapes{fluidize::make_spheroid(d, 1.0, 1349.5)};
  FixedParticlesInGas bed(p, law, shapes, placed);
  for (int s = 0; s < 300; ++s) bed.step();
  const Gas& gas = bed.gas;
  const int k1 = 6, k2 = 14;
  FrozenBedResult r;
  const std::vector<double> layer = gas.layer_mean_pressures();
  r.measured = -(layer[k2] - layer[k1]) / ((k2 - k1) * cell) - p.density * 9.81;
  r.eps = 1 - 27 * shapes[0].volume / p.grid.cell_volume();
  fluidize::DragInput in;
  in.slip = {0, 0, U / r.eps};
  in.porosity = r.eps;
  in.d_p = d;
  in.rho_f = p.density;
  in.mu_f = p.viscosity;
  in.r_e = in.r_p = 0.5 * d;
  const double f = law == DragLaw::ergun_wen_yu ? norm(fluidize::ergun_wen_yu_drag(in))
                                                : norm(fluidize::hoelzer_sommerfeld_drag(in));
  const double n = 27 / p.grid.cell_volume();
  r.predicted = n * f / r.eps;
  const double e = r.eps;
  r.ergun = 150 * p.viscosity * (1 - e) * (1 - e) * U / (e * e * e * d * d) + 1.75 * p.density * (1 - e) * U * U / (e * e * e * d);
  return r;
}

// A frozen bed resting on the distributor (layers 0..11): the first interior face takes the
// bottom cells' particles whole, so its momentum control volume must reach the distributor. Then
// the gradient across it is the bed's own (a control volume of one cell there would put 1.5
// cells of solid into it and steepen it five-fold), and the pressure extrapolated to z = 0
// balances the gas force on all particles and Ergun over the whole bed height.
TEST(GasCoupling, BedOnTheDistributorHasAUniformGradientDownToIt) {
  const double d = 1e-3, cell = 3 * d, U = 0.3;
  const GasParameters p = bed_column(4, 24, cell, U);
  const int layers = 12;
  const std::vector<PlacedParticle> placed = lattice_bed(4, 0, layers, cell);
  const std::vector<Shape> shapes{fluidize::make_spheroid(d, 1.0, 1349.5)};
  FixedParticlesInGas bed(p, DragLaw::ergun_wen_yu, shapes, placed);
  for (int s = 0; s < 300; ++s) bed.step();
  const Gas& gas = bed.gas;
  const std::vector<double> layer = gas.layer_mean_pressures();
  const double head = p.density * 9.81;
  const double first = (layer[0] - layer[1]) / cell - head;
  const double inside = (layer[3] - layer[9]) / (6 * cell) - head;
  EXPECT_NEAR(first / inside, 1.0, 0.01) << "first face " << first << " Pa/m, inside " << inside << " Pa/m";
  const int probe = 16;  // a layer above the bed
  const double z_probe = (probe + 0.5) * cell;
  const double drop = 1.5 * layer[0] - 0.5 * layer[1] - layer[probe] - head * z_probe;
  const double area = p.grid.nx * p.grid.h.x * p.grid.ny * p.grid.h.y;
  const fluidize::CouplingTotals totals = bed.coupling.totals(gas);
  EXPECT_NEAR(drop * area / totals.on_particles.z, 1.0, 0.01);
  const double e = 1 - 27 * shapes[0].volume / p.grid.cell_volume();
  const double ergun = 150 * p.viscosity * (1 - e) * (1 - e) * U / (e * e * e * d * d) +
                       1.75 * p.density * (1 - e) * U * U / (e * e * e * d);
  // Ergun over the whole bed, top cell included: with the cells reading their velocity as the
  // faces' flux over their own porosity the top cell sees its full slip (the plain mean of the face
  // velocities, one of them in the freeboard, gave it about 3/4 and the bed 0.975 of Ergun).
  EXPECT_NEAR(drop / (ergun * layers * cell), 1.0, 0.02);
}

// Uniform flow up through porosity steps (a dense lattice, a looser one, the freeboard): every
// cell reads the interstitial velocity U / eps_c of its own porosity, the bed's top cell and the
// cells beside each step included, as continuity says.
TEST(GasCoupling, CellsReadTheInterstitialVelocityOfTheirOwnPorosity) {
  const double d = 1e-3, cell = 3 * d, U = 0.2;
  const GasParameters p = bed_column(3, 10, cell, U);
  std::vector<PlacedParticle> placed = lattice_bed(p.grid.nx, 0, 4, cell);  // 27 spheres per cell
  const std::vector<PlacedParticle> looser = lattice_bed(p.grid.nx, 4, 6, cell, 2);  // 8 per cell
  placed.insert(placed.end(), looser.begin(), looser.end());
  const std::vector<Shape> shapes{fluidize::make_spheroid(d, 1.0, 1349.5)};
  FixedParticlesInGas bed(p, DragLaw::ergun_wen_yu, shapes, placed);
  for (int s = 0; s < 300; ++s) bed.step();
  auto eps = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), bed.gas.porosity());
  auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), bed.coupling.cell_velocity());
  ASSERT_LT(eps(p.grid.cell(0, 0, 3)), eps(p.grid.cell(0, 0, 4)) - 0.1) << "the lattice has a porosity step";
  // Across a layer the mean superficial flux is U to round-off (continuity); single cells differ

  for (int k = 0; k < p.grid.nz; ++k) {
    double flux = 0;
    for (int i = 0; i < p.grid.nx; ++i) {
      const int c = p.grid.cell(i, 0, k);
      flux += u(c, 2) * eps(c) / p.grid.nx;
      if (k >= 6) continue;
      EXPECT_NEAR(u(c, 2) * eps(c) / U, 1.0, 2e-2) << "cell " << i << ", " << k << " eps " << eps(c);
      EXPECT_NEAR(u(c, 0) / U, 0.0, 2e-2) << "cell " << i << ", " << k;
    }
    EXPECT_NEAR(flux / U, 1.0, 1e-9) << "layer " << k << " eps " << eps(p.grid.cell(0, 0, k));
  }
}

TEST(GasCoupling, FrozenPackedBedFollowsItsDragLawAndErgun) {
  for (double U : {0.05, 0.3, 1.0}) {
    const auto hs = frozen_bed(DragLaw::hoelzer_sommerfeld, U);
    EXPECT_NEAR(hs.measured / hs.predicted, 1.0, 0.02) << "U " << U;
    // Hoelzer-Sommerfeld with Di Felice's voidage function is known to fall below Ergun in packed
    // beds (Di Felice fitted expanded beds; e.g. Beetstra et al. 2007 find it 30-50 % low at
    // eps 0.4-0.5): here it gives 0.66 of Ergun at eps = 0.476 over Re 3 to 60.
    EXPECT_GT(hs.measured / hs.ergun, 0.55) << "U " << U;
    EXPECT_LT(hs.measured / hs.ergun, 0.80) << "U " << U;
    const auto er = frozen_bed(DragLaw::ergun_wen_yu, U);
    EXPECT_NEAR(er.measured / er.predicted, 1.0, 0.02) << "U " << U;
    EXPECT_NEAR(er.measured / er.ergun, 1.0, 0.02) << "U " << U;
    std::printf("U %.2f eps %.4f: HS %.2f (law %.2f, Ergun %.2f) Pa/m; Ergun law %.2f Pa/m\n", U, hs.eps,
                hs.measured, hs.predicted, hs.ergun, er.measured);
  }
}

}  // namespace
