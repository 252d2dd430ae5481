// Van der Waals cohesion in the time loop: a fine doublet stays bonded, the same doublet
// without cohesion comes apart; momentum of an isolated cohesive pair is conserved; walls attract
// with the sphere-plane law (a launched particle stays on the floor only with wall cohesion).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/time_step.hpp"
#include "tests/dem_test_setup.hpp"

namespace {

using namespace fluidize;
using fluidize::testing::PlacedParticle;
using Solver = DemSolver<TestExecSpace>;

constexpr double d = 25e-6;

DemParameters fine_powder(double hamaker, Vec3 gravity) {
  const Shape s = make_spheroid(d, 1.0, 1349.5);
  DemParameters p;
  p.box = fluidize::testing::open_box({0, 0, 0}, {40 * d, 40 * d, 40 * d});
  p.gravity = gravity;
  p.dt = 0.2 * time_step_bounds({s}, p.material, 0.05).critical_time;
  p.skin = 0.1 * d;
  p.vdw.hamaker = hamaker;
  p.vdw.h_min = 1e-9;
  p.vdw.h_max = default_vdw_cutoff(hamaker > 0 ? hamaker : 2.1e-21, 0.5 * d, s.mass * 9.81, 0.01, 1e-9);
  return p;
}

// Two 25 um spheres resting on the floor in contact; the second is pushed away at 0.3 mm/s.
// The well depth is A R/(12 h_min) = 2.2e-18 J, nine times the relative kinetic energy of the
// push (2.5e-19 J): bonded with cohesion, apart without (the spheres roll freely on the floor).
double final_gap(double hamaker, double& h_max) {
  const Shape s = make_spheroid(d, 1.0, 1349.5);
  const DemParameters p = fine_powder(hamaker, {0, 0, -9.81});
  const double z = 0.5 * d;
  Solver solver(p, {s},
                fluidize::testing::make_particles({{0, {20 * d, 20 * d, z}, Quat{}, {}, {}},
                                                   {0, {21 * d, 20 * d, z}, Quat{}, {3e-4, 0, 0}, {}}}));
  h_max = p.vdw.h_max;
  solver.initialize();
  const int steps = static_cast<int>(5e-3 / p.dt);
  for (int k = 0; k < steps; ++k) solver.step();
  const auto h = fluidize::testing::read_back(solver.particles());
  return norm(h.position[1] - h.position[0]) - d;
}

TEST(DemCohesion, FineDoubletStaysBondedOnlyWithVanDerWaals) {
  double h_max = 0;
  EXPECT_LT(final_gap(2.1e-21, h_max), h_max) << "bonded by van der Waals";
  EXPECT_GT(final_gap(0.0, h_max), 20 * h_max) << "without cohesion the push separates them";
}

TEST(DemCohesion, IsolatedPairConservesMomentumAndAttracts) {
  const Shape s = make_spheroid(d, 2.0, 1349.5);
  const DemParameters p = fine_powder(2.1e-21, {0, 0, 0});
  // Two prolates side by side along x, 5 nm apart, tilted differently about x (so their x
  // extents stay r_e): attraction, torques, no external force.
  const Quat qi = axis_angle({1, 0, 0}, 0.3), qj = axis_angle({1, 0, 0}, -0.2);
  const double sep = 2 * s.semi_axes.x + 5e-9;
  Solver solver(p, {s},
                fluidize::testing::make_particles({{0, {20 * d, 20 * d, 20 * d}, qi, {}, {}},
                                                   {0, {20 * d + sep, 20 * d, 20 * d}, qj, {}, {}}}));
  solver.initialize();
  for (int k = 0; k < 2000; ++k) solver.step();
  const auto end = fluidize::testing::read_back(solver.particles());
  const Vec3 momentum = s.mass * (end.velocity[0] + end.velocity[1]);
  const double scale = s.mass * (norm(end.velocity[0]) + norm(end.velocity[1]));
  ASSERT_GT(scale, 0) << "the pair should have been set in motion by the attraction";
  EXPECT_LT(norm(momentum), 1e-9 * scale);
  EXPECT_GT(end.velocity[0].x, 0) << "i is pulled towards j";
  EXPECT_LT(end.velocity[1].x, 0) << "j is pulled towards i";
}

// ---- wall cohesion ----

// Highest gap above the floor reached by a 25 um sphere whose surface starts just touching the
// floor, launched upwards at v0, over t_end; and its gap at t_end.
struct Flight {
  double highest_gap = 0, final_gap = 0, h_max = 0;
};
Flight launch_from_floor(double hamaker, bool wall_cohesion, double v0, double t_end) {
  const Shape s = make_spheroid(d, 1.0, 1349.5);
  DemParameters p = fine_powder(hamaker, {0, 0, -9.81});
  p.wall_cohesion = wall_cohesion;
  Solver solver(p, {s}, fluidize::testing::make_particles({{0, {20 * d, 20 * d, 0.5 * d}, Quat{}, {0, 0, v0}, {}}}));
  solver.initialize();
  Flight f;
  f.h_max = p.vdw.h_max;
  const int steps = static_cast<int>(t_end / p.dt);
  for (int k = 0; k < steps; ++k) {
    solver.step();
    f.final_gap = fluidize::testing::read_back(solver.particles()).position[0].z - 0.5 * d;
    f.highest_gap = std::max(f.highest_gap, f.final_gap);
  }
  return f;
}

// v0 = 0.6 mm/s: kinetic energy m v0^2/2 = 2.0e-18 J. Ballistic, the sphere rises v0^2/(2g) =
// 18 nm. The wall's well from gap 0 is F(h_min) h_min (the clamp) + the integral of
// A R/(6 h^2) beyond h_min, about 2 A R/(6 h_min) = 8.7e-18 J: four times deeper, so with wall
// cohesion the sphere turns back within a few nm (energy balance: ~1 nm) and stays on the floor.
// Closer: below h_min the attraction is the constant F_c = (A R/(6 h_min^2)) Pi(h_min) - F(h_max),
// so the sphere rises v0^2 / (2 (F_c/m + g)) = 0.44 nm and, damped, comes to rest at the Hertz
// overlap that carries F_c + m g.
TEST(DemCohesion, LaunchedSphereStaysOnTheFloorOnlyWithWallCohesion) {
  const double v0 = 6e-4, g = 9.81, ballistic = v0 * v0 / (2 * g);
  const Flight held = launch_from_floor(2.1e-21, true, v0, 1e-3);
  const Flight free_wall = launch_from_floor(2.1e-21, false, v0, 1e-3);
  const Flight no_cohesion = launch_from_floor(0.0, true, v0, 1e-3);
  const Shape s = make_spheroid(d, 1.0, 1349.5);
  const double R = 0.5 * d, A = 2.1e-21, h_min = 1e-9;
  const auto sphere_plane = [&](double h) { return A * R / (6 * h * h) * std::pow(R / (R + h / 2), 3); };
  const double F_c = sphere_plane(h_min) - sphere_plane(held.h_max);
  const double rise = v0 * v0 / (2 * (F_c / s.mass + g));
  const Material m;
  const double E_star = m.youngs_modulus / (2 * (1 - m.poisson_ratio * m.poisson_ratio));
  const double rest_overlap = std::pow(3 * (F_c + s.mass * g) / (4 * E_star * std::sqrt(R)), 2.0 / 3.0);
  EXPECT_NEAR(held.highest_gap, rise, 0.005 * rise) << "turns back inside the h_min clamp";
  EXPECT_NEAR(-held.final_gap, rest_overlap, 0.005 * rest_overlap) << "at rest, pressed by attraction + weight";
  // Without wall attraction the single particle flies ballistically (nothing else acts on it).
  EXPECT_NEAR(free_wall.highest_gap, ballistic, 0.01 * ballistic);
  EXPECT_NEAR(no_cohesion.highest_gap, ballistic, 0.01 * ballistic);
  std::printf("highest gap: %.4g nm held (expected %.4g), %.4g nm free (ballistic %.4g); final overlap %.4g nm "
              "(expected %.4g)\n",
              held.highest_gap * 1e9, rise * 1e9, free_wall.highest_gap * 1e9, ballistic * 1e9, -held.final_gap * 1e9,
              rest_overlap * 1e9);
}

// Host oracle for one particle near one flat wall: the support point towards the wall, the gap,
// and the Gaussian radius of curvature there from the body-frame formula
// K_G = 1/[a^2 b^2 c^2 (x^2/a^4 + y^2/b^4 + z^2/c^4)^2] (docs/contact-algorithms.md section 5).
struct WallExpectation {
  Vec3 force, torque;
};
WallExpectation sphere_plane_law(const VanDerWaals& law, Vec3 centre, Quat q, Vec3 semi, Vec3 plane_point,
                                 Vec3 wall_normal) {
  const Vec3 u = -wall_normal;  // towards the wall
  const Vec3 ub = rotate_inverse(q, u);
  const Vec3 a2{semi.x * semi.x, semi.y * semi.y, semi.z * semi.z};
  const double reach = std::sqrt(a2.x * ub.x * ub.x + a2.y * ub.y * ub.y + a2.z * ub.z * ub.z);
  const Vec3 xb{a2.x * ub.x / reach, a2.y * ub.y / reach, a2.z * ub.z / reach};  // support point, body frame
  const double gap = dot(centre - plane_point, wall_normal) - reach;
  const double R_wall = semi.x * semi.y * semi.z *
                        (xb.x * xb.x / (a2.x * a2.x) + xb.y * xb.y / (a2.y * a2.y) + xb.z * xb.z / (a2.z * a2.z));
  const auto unshifted = [&](double h) {
    const double pi = semi.x / (semi.x + h / 2) * semi.y / (semi.y + h / 2) * semi.z / (semi.z + h / 2);
    return law.hamaker * R_wall / (6 * h * h) * pi;
  };
  WallExpectation e;
  if (gap >= law.h_max) return e;
  const double magnitude = unshifted(std::max(gap, law.h_min)) - unshifted(law.h_max);
  e.force = magnitude * u;
  e.torque = cross(rotate(q, xb), e.force);
  return e;
}

struct Placed {
  int shape;
  Vec3 centre;
  Quat q;
  std::vector<int> walls;  // the walls within reach (WallIndex)
};

// Particles near each of the six walls of a closed box (lid, walls in y), one near two walls,
// one far from all; zero gravity, so the force on each is the wall attraction alone.
TEST(DemCohesion, WallForceIsTheSpherePlaneLawOnEveryFlatWall) {
  const Shape sphere = make_spheroid(d, 1.0, 1349.5);
  const Shape prolate = make_spheroid(d, 2.0, 1349.5);
  const std::vector<Shape> shapes{sphere, prolate};
  DemParameters p = fine_powder(2.1e-21, {0, 0, 0});
  p.box.lid = true;
  p.vdw.h_max = 50e-9;
  const double L = 40 * d, R = 0.5 * d;
  const Quat tilt = normalized(Quat{0.9, 0.3, -0.2, 0.25});
  const double tilted_reach = std::sqrt(quadratic_form(ellipsoid_frame(tilt, prolate.semi_axes).Q, Vec3{0, 0, 1}));
  const std::vector<Placed> placed = {
      {0, {10 * d, 10 * d, R + 2e-9}, Quat{}, {wall_z_lo}},
      {0, {R + 5e-9, 20 * d, 20 * d}, Quat{}, {wall_x_lo}},
      {0, {L - R - 10e-9, 20 * d, 25 * d}, Quat{}, {wall_x_hi}},
      {0, {25 * d, R + 20e-9, 20 * d}, Quat{}, {wall_y_lo}},
      {0, {15 * d, L - R - 0.4e-9, 15 * d}, Quat{}, {wall_y_hi}},  // below h_min: clamped
      {0, {30 * d, 30 * d, L - R - 30e-9}, Quat{}, {wall_z_hi}},
      {0, {R + 3e-9, 30 * d, R + 7e-9}, Quat{}, {wall_x_lo, wall_z_lo}},
      {1, {30 * d, 10 * d, tilted_reach + 4e-9}, tilt, {wall_z_lo}},
      {0, {20 * d, 20 * d, 20 * d}, Quat{}, {}},
      {0, {8 * d, 8 * d, R + 60e-9}, Quat{}, {}},  // beyond h_max
  };
  std::vector<fluidize::testing::PlacedParticle> particles;
  for (const Placed& pl : placed) particles.push_back({pl.shape, pl.centre, pl.q, {}, {}});

  const Vec3 plane_point[wall_count] = {p.box.lo, p.box.hi, p.box.lo, p.box.hi, p.box.lo, p.box.hi};
  const Vec3 normal[wall_count] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (bool on : {true, false}) {
    DemParameters pw = p;
    pw.wall_cohesion = on;
    Solver solver(pw, shapes, fluidize::testing::make_particles(particles));
    solver.initialize();
    auto f = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.particles().force);
    auto t = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.particles().torque);
    const std::vector<int> index = fluidize::testing::index_of_placed(solver.particles());
    double worst_force = 0, worst_torque = 0;
    for (std::size_t i = 0; i < placed.size(); ++i) {
      WallExpectation e;
      if (on) {
        for (int w : placed[i].walls) {
          const WallExpectation one = sphere_plane_law(pw.vdw, placed[i].centre, placed[i].q,
                                                       shapes[placed[i].shape].semi_axes, plane_point[w], normal[w]);
          e.force += one.force;
          e.torque += one.torque;
        }
      }
      const Vec3 got_f = load3(f, index[i]), got_t = load3(t, index[i]);
      SCOPED_TRACE("particle " + std::to_string(i) + (on ? " with" : " without") + " wall cohesion");
      if (placed[i].walls.empty() || !on) {
        EXPECT_EQ(norm(got_f), 0.0);
        EXPECT_EQ(norm(got_t), 0.0);
        continue;
      }
      ASSERT_GT(norm(e.force), 0);
      worst_force = std::max(worst_force, norm(got_f - e.force) / norm(e.force));
      // Torques are zero for spheres (the force passes through the centre); the tilted prolate's
      // lever arm is the support point.
      worst_torque = std::max(worst_torque, norm(got_t - e.torque) / (prolate.bounding_radius * norm(e.force)));
    }
    std::printf("wall cohesion %s: worst relative force error %.2e, torque %.2e\n", on ? "on" : "off", worst_force,
                worst_torque);
    EXPECT_LT(worst_force, 1e-9);
    EXPECT_LT(worst_torque, 1e-9);
  }
}

// Periodic y faces are not walls: a particle next to y = 0 of a periodic box feels nothing there.
TEST(DemCohesion, PeriodicFacesDoNotAttract) {
  const Shape sphere = make_spheroid(d, 1.0, 1349.5);
  DemParameters p = fine_powder(2.1e-21, {0, 0, 0});
  p.box.periodic_y = true;
  Solver solver(p, {sphere}, fluidize::testing::make_particles({{0, {20 * d, 0.5 * d + 2e-9, 20 * d}, Quat{}, {}, {}}}));
  solver.initialize();
  auto f = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.particles().force);
  EXPECT_EQ(norm(load3(f, 0)), 0.0);
}

}  // namespace
