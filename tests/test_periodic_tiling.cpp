// A bed periodic in y tiled along y (benchmarks' million-particle beds): the copies are the
// periodic images made real, so every particle of every copy feels the original's force and
// torque; ids, offsets and contact histories follow.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <unordered_map>

#include "core/time_step.hpp"
#include "kernels/dem_solver.hpp"
#include "kernels/setup/particle_insertion.hpp"
#include "kernels/setup/upload_particles.hpp"
#include "kernels/setup/periodic_tiling.hpp"
#include "tests/test_harness.hpp"

namespace {

using namespace fluidize;
using Solver = DemSolver<TestExecSpace>;

constexpr double d = 1e-3;

DemParameters bed_parameters(const std::vector<Shape>& shapes, double thickness, double friction) {
  DemParameters p;
  p.box.lo = {0, 0, 0};
  p.box.hi = {8 * d, thickness, 40 * d};
  p.box.periodic_y = true;
  p.material.friction = friction;
  p.dt = 0.2 * time_step_bounds(shapes, p.material, 0.5).critical_time;
  p.skin = 0.1 * d;
  return p;
}

int crossing_contacts(const DemHostState& s, double thickness) {
  std::unordered_map<long long, double> y;
  for (std::size_t i = 0; i < s.id.size(); ++i) y[s.id[i]] = s.position[3 * i + 1];
  int n = 0;
  for (std::size_t e = 0; e < s.history_first_id.size(); ++e)
    n += std::abs(y[s.history_second_id[e]] - y[s.history_first_id[e]]) > 0.5 * thickness;
  return n;
}

// 140 prolates thrown together near the floor: after some thousand steps many touch, some through
// the periodic boundary.
DemHostState thrown_bed(const std::vector<Shape>& shapes, const DemParameters& p) {
  InsertionRequest req;
  req.shapes = shapes;
  req.counts = {140};
  req.box = p.box;
  req.region_bottom = 1.2 * d;
  req.region_top = 12 * d;
  req.initial_speed = 0.2;
  req.seed = 3;
  ParticleState<TestMemSpace> state = upload_particles<TestMemSpace>(insert_particles(req));
  auto id = Kokkos::create_mirror_view(state.id);
  for (int i = 0; i < state.size(); ++i) id(i) = 7 + 2 * i;  // ids neither indices nor contiguous
  Kokkos::deep_copy(state.id, id);
  Solver solver(p, shapes, state);
  solver.initialize();
  // Until some contacts reach through the periodic boundary (3000 steps with GCC; the step
  // count differs with the compiler's trajectory, the test's claim does not).
  for (int k = 0; k < 3000; ++k) solver.step();
  for (int more = 0; more < 40 && crossing_contacts(solver.export_state(), p.box.length_y()) < 3; ++more)
    for (int k = 0; k < 500; ++k) solver.step();
  return solver.export_state();
}

// Forces and torques of one evaluation of a state, by id.
std::unordered_map<long long, std::array<double, 6>> evaluate(const DemParameters& p, const std::vector<Shape>& shapes,
                                                              const DemHostState& s) {
  Solver solver(p, shapes, ParticleState<TestMemSpace>(static_cast<int>(s.id.size())));
  solver.restart_from(s);
  solver.initialize();
  const DemHostState e = solver.export_state();
  std::unordered_map<long long, std::array<double, 6>> out;
  for (std::size_t i = 0; i < e.id.size(); ++i)
    out[e.id[i]] = {e.force[3 * i], e.force[3 * i + 1], e.force[3 * i + 2],
                    e.torque[3 * i], e.torque[3 * i + 1], e.torque[3 * i + 2]};
  return out;
}


TEST(PeriodicTiling, CopiesFeelTheOriginalsForcesAndTorques) {
  const std::vector<Shape> shapes{make_spheroid(d, 2.0, 1349.5)};
  const double thickness = 4 * d;
  const int copies = 3;
  // Without friction the contacts' tangential history carries no force, so the dropped
  // histories of the pairs that touched through the boundary change nothing.
  const DemParameters p = bed_parameters(shapes, thickness, 0.0);
  const DemHostState bed = thrown_bed(shapes, p);
  const int crossing = crossing_contacts(bed, thickness);
  ASSERT_GT(crossing, 0) << "the bed should have contacts through the periodic boundary";
  ASSERT_GT(bed.history_first_id.size(), 3u * crossing);

  const DemHostState tiled = tile_along_y(bed, thickness, copies);
  const std::size_t n = bed.id.size();
  ASSERT_EQ(tiled.id.size(), copies * n);
  EXPECT_EQ(std::set<long long>(tiled.id.begin(), tiled.id.end()).size(), copies * n) << "ids unique";
  EXPECT_EQ(tiled.history_first_id.size(), copies * (bed.history_first_id.size() - crossing));
  long long stride = 0;
  for (long long id : bed.id) stride = std::max(stride, id + 1);
  for (int k = 0; k < copies; ++k)
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t t = k * n + i;
      EXPECT_EQ(tiled.id[t], bed.id[i] + k * stride);
      EXPECT_EQ(tiled.position[3 * t], bed.position[3 * i]);
      EXPECT_DOUBLE_EQ(tiled.position[3 * t + 1], bed.position[3 * i + 1] + k * thickness);
      EXPECT_EQ(tiled.quaternion[4 * t + 3], bed.quaternion[4 * i + 3]);
    }

  DemParameters wide = p;
  wide.box.hi.y = copies * thickness;
  const auto original = evaluate(p, shapes, bed);
  const auto copied = evaluate(wide, shapes, tiled);
  double force_scale = 0, torque_scale = 0;
  for (const auto& [id, ft] : original) {
    force_scale = std::max(force_scale, std::hypot(ft[0], ft[1], ft[2]));
    torque_scale = std::max(torque_scale, std::hypot(ft[3], ft[4], ft[5]));
  }
  ASSERT_GT(torque_scale, 0) << "prolates in contact should feel torques";
  for (int k = 0; k < copies; ++k)
    for (long long id : bed.id) {
      const auto& a = original.at(id);
      const auto& b = copied.at(id + k * stride);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(b[c], a[c], 1e-12 * force_scale) << "force, particle " << id << " copy " << k;
        EXPECT_NEAR(b[3 + c], a[3 + c], 1e-12 * torque_scale) << "torque, particle " << id << " copy " << k;
      }
    }
}

TEST(PeriodicTiling, BadArgumentsAreRefused) {
  DemHostState s;
  EXPECT_THROW(tile_along_y(s, 1e-3, 0), std::invalid_argument);
  EXPECT_THROW(tile_along_y(s, 0.0, 2), std::invalid_argument);
}

}  // namespace
