// Insertion (no overlaps, inside the box, reproducible, clear failure) and the packing
// measurement (porosity of known lattices, order parameters, region rules).
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "core/time_step.hpp"
#include "kernels/analysis/packing_analysis.hpp"
#include "kernels/laws/contact_geometry.hpp"
#include "kernels/laws/ellipsoid.hpp"
#include "kernels/setup/particle_insertion.hpp"
#include "tests/test_harness.hpp"

namespace {

using namespace fluidize;

Box seed_like_box(double d) {
  Box b;
  b.lo = {0, 0, 0};
  b.hi = {20 * d, 6 * d, 100 * d};
  b.periodic_y = true;
  return b;
}

TEST(ParticleInsertion, PlacesEveryParticleWithoutOverlapInsideTheBox) {
  const double d = 1e-3;
  InsertionRequest req;
  req.shapes = {make_spheroid(d, 0.25, 1349.5), make_spheroid(d, 3.5, 1349.5), make_spheroid(1.5 * d, 1.0, 1349.5)};
  req.counts = {150, 150, 60};
  req.box = seed_like_box(d);
  req.region_bottom = 2 * d;
  req.seed = 42;
  const InsertionResult r = insert_particles(req);
  ASSERT_EQ(r.particles.size(), 360u);
  int per_shape[3] = {0, 0, 0};
  for (const auto& p : r.particles) ++per_shape[p.shape];
  EXPECT_EQ(per_shape[0], 150);
  EXPECT_EQ(per_shape[1], 150);
  EXPECT_EQ(per_shape[2], 60);
  std::vector<EllipsoidFrame> frames;
  for (const auto& p : r.particles) {
    const Shape& s = req.shapes[p.shape];
    frames.push_back(ellipsoid_frame(p.orientation, s.semi_axes));
    EXPECT_NEAR(norm(p.orientation), 1.0, 1e-12);
    // Inside the walls: the support height along each wall normal is below the distance.
    EXPECT_LT(support_height(frames.back().Q, {1, 0, 0}), p.position.x);
    EXPECT_LT(support_height(frames.back().Q, {1, 0, 0}), req.box.hi.x - p.position.x);
    EXPECT_LT(support_height(frames.back().Q, {0, 0, 1}), p.position.z);
    EXPECT_GE(p.position.y, req.box.lo.y);
    EXPECT_LT(p.position.y, req.box.hi.y);
  }
  // Every pair, periodic images included, by the exact test (brute force).
  int close_pairs = 0;
  for (std::size_t i = 0; i < r.particles.size(); ++i)
    for (std::size_t j = i + 1; j < r.particles.size(); ++j) {
      const Vec3 rij = req.box.displacement(r.particles[i].position, r.particles[j].position);
      const double reach = req.shapes[r.particles[i].shape].bounding_radius + req.shapes[r.particles[j].shape].bounding_radius;
      if (norm(rij) >= reach) continue;
      ++close_pairs;
      const ContactGeometry g = detect_contact(rij, frames[i], frames[j], -1.0);
      EXPECT_FALSE(g.touching || g.deep_overlap) << "pair " << i << ", " << j;
    }
  EXPECT_GT(close_pairs, 10) << "the test should include near pairs";
}

TEST(ParticleInsertion, SameSeedSameParticles) {
  InsertionRequest req;
  req.shapes = {make_spheroid(1e-3, 2.0, 1000)};
  req.counts = {100};
  req.box = seed_like_box(1e-3);
  req.seed = 9;
  const auto a = insert_particles(req), b = insert_particles(req);
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    EXPECT_EQ(a.particles[i].position.x, b.particles[i].position.x);
    EXPECT_EQ(a.particles[i].orientation.w, b.particles[i].orientation.w);
  }
  req.seed = 10;
  EXPECT_NE(insert_particles(req).particles[0].position.x, a.particles[0].position.x);
}

TEST(ParticleInsertion, TooSmallARegionIsAClearError) {
  InsertionRequest req;
  req.shapes = {make_spheroid(1e-3, 1.0, 1000)};
  req.counts = {500};
  req.box = seed_like_box(1e-3);
  req.region_bottom = 2e-3;
  req.region_top = 4e-3;  // room for ~60 spheres at most
  req.max_attempts_per_particle = 200;
  try {
    insert_particles(req);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("insertion.region_top"), std::string::npos) << e.what();
  }
}

TEST(ParticleInsertion, RandomRotationsAreUniform) {
  // <u_z^2> = 1/3 and <u_z> = 0 for uniform orientations.
  InsertionRequest req;
  req.shapes = {make_spheroid(1e-3, 2.0, 1000)};
  req.counts = {1500};
  req.box = seed_like_box(1e-3);
  req.box.hi.z = 0.5;
  const auto r = insert_particles(req);
  double m1 = 0, m2 = 0;
  for (const auto& p : r.particles) {
    const double uz = rotate(p.orientation, Vec3{0, 0, 1}).z;
    m1 += uz;
    m2 += uz * uz;
  }
  m1 /= r.particles.size();
  m2 /= r.particles.size();
  EXPECT_NEAR(m1, 0.0, 0.05);
  EXPECT_NEAR(m2, 1.0 / 3.0, 0.03);
}

// Simple cubic lattice of spheres touching each other: porosity 1 - pi/6.
PackingInput cubic_lattice(double d, int nx, int ny, int nz, Quat q, double alpha) {
  PackingInput in;
  in.box.lo = {0, 0, 0};
  in.box.hi = {nx * d, ny * d, 200 * d};
  in.box.periodic_y = true;
  in.shapes = {alpha == 1.0 ? make_spheroid(d, 1.0, 1000) : make_spheroid(d, alpha, 1000)};
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 0; iy < ny; ++iy)
      for (int iz = 0; iz < nz; ++iz) {
        in.shape.push_back(0);
        in.position.insert(in.position.end(), {(ix + 0.5) * d, (iy + 0.5) * d, (iz + 0.5) * d});
        in.quaternion.insert(in.quaternion.end(), {q.w, q.x, q.y, q.z});
        in.coordination.push_back(6);
      }
  return in;
}

TEST(PackingAnalysis, SimpleCubicLatticePorosity) {
  const double d = 1e-3;
  const PackingMeasurement m = measure_packing(cubic_lattice(d, 16, 6, 24, Quat{}, 1.0));
  ASSERT_TRUE(m.valid) << m.note;
  // Jittered sampling: no aliasing against the lattice, well inside the (conservative) error bar.
  EXPECT_NEAR(m.porosity, 1 - pi / 6, 0.005);
  EXPECT_LT(m.porosity_standard_error, 0.02);
  EXPECT_NEAR(m.bed_height, 24 * d, 1.01 * d);
  EXPECT_DOUBLE_EQ(m.coordination_number, 6.0);
  // The region keeps clear of walls, floor and surface.
  EXPECT_GE(m.region_x_lo, 2 * d - 1e-12);
  EXPECT_GE(m.region_z_lo, 3 * d - 1e-12);
  EXPECT_LE(m.region_z_hi, m.bed_height - 3 * d + 1e-12);
}

TEST(PackingAnalysis, OrderParametersOfAlignedBeds) {
  const double d = 1e-3;
  // Spheroids of alpha 0.5 on a lattice loose enough that they do not overlap.
  const PackingMeasurement up = measure_packing(cubic_lattice(1.6 * d, 12, 4, 20, Quat{}, 0.5));
  ASSERT_TRUE(up.valid) << up.note;
  EXPECT_NEAR(up.order_parameter, 1.0, 1e-12);
  EXPECT_NEAR(up.nematic_order, 1.0, 1e-12);
  const Quat flat = axis_angle({0, 1, 0}, pi / 2);
  const PackingMeasurement lying = measure_packing(cubic_lattice(1.6 * d, 12, 4, 20, flat, 0.5));
  ASSERT_TRUE(lying.valid) << lying.note;
  EXPECT_NEAR(lying.order_parameter, -0.5, 1e-12);
  EXPECT_NEAR(lying.nematic_order, 1.0, 1e-12);
}

TEST(PackingAnalysis, ShallowBedIsReportedNotMeasured) {
  const PackingMeasurement m = measure_packing(cubic_lattice(1e-3, 16, 6, 5, Quat{}, 1.0));
  EXPECT_FALSE(m.valid);
  EXPECT_NE(m.note.find("shallow"), std::string::npos);
}

TEST(TimeStep, RayleighAndHertzTimesOfTheSeedMaterial) {
  Material m;  // E = 1e7, nu = 0.3
  const Shape s = make_spheroid(1e-3, 1.0, 1349.5);
  // t_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766), G = E / (2 (1 + nu)).
  const double expected_tr = pi * 0.5e-3 * std::sqrt(1349.5 / (1e7 / 2.6)) / (0.1631 * 0.3 + 0.8766);
  const TimeStepBounds b = time_step_bounds({s}, m, 1.0);
  EXPECT_NEAR(b.rayleigh_time / expected_tr, 1.0, 1e-12);
  EXPECT_NEAR(b.max_dt, 0.5 * std::min(b.rayleigh_time, b.hertz_time / 5), 1e-18);
  // Thinner oblates and smaller particles need shorter steps.
  EXPECT_LT(time_step_bounds({make_spheroid(1e-3, 0.25, 1349.5)}, m, 1.0).rayleigh_time, b.rayleigh_time);
  EXPECT_NEAR(time_step_bounds({make_spheroid(25e-6, 1.0, 1349.5)}, m, 1.0).rayleigh_time / b.rayleigh_time, 0.025,
              1e-12);
}

// The speed a step resolves: the approach speed itself where the Hertz time governs; where the
// Rayleigh time does, the faster speed at which the Hertz time / 5 falls to it. The guard is twice that.
TEST(TimeStep, ResolvedApproachSpeedIsWhereTheHertzTimeMeetsTheCriticalTime) {
  Material m;
  const Shape s = make_spheroid(50e-6, 2.5, 1349.5);
  const TimeStepBounds fast = time_step_bounds({s}, m, 0.5);
  ASSERT_FALSE(fast.rayleigh_governs());
  EXPECT_DOUBLE_EQ(fast.resolved_speed, 0.5);
  EXPECT_DOUBLE_EQ(fast.guard_speed, 1.0);
  const TimeStepBounds slow = time_step_bounds({s}, m, 0.005);
  ASSERT_TRUE(slow.rayleigh_governs());
  EXPECT_EQ(slow.critical_time, slow.rayleigh_time);
  EXPECT_GT(slow.resolved_speed, 0.005);
  // At the resolved speed the bound is the same whichever time one takes.
  const TimeStepBounds at_resolved = time_step_bounds({s}, m, slow.resolved_speed);
  EXPECT_NEAR(at_resolved.hertz_time / 5 / slow.rayleigh_time, 1.0, 1e-12);
  EXPECT_NEAR(slow.guard_speed, 2 * slow.resolved_speed, 1e-15);
  // t_H ~ v^(-1/5): for the seed's material the Rayleigh time takes over below about 3 cm/s at
  // any size (both times scale with the size), here for alpha 2.5.
  EXPECT_NEAR(slow.resolved_speed, 0.032, 0.002);
}

}  // namespace
