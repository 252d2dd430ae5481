// Ellipsoid against a flat wall (kernels/laws/wall_contact.hpp): analytic sphere and spheroid cases on
// walls along x, y and z, and tilted spheroids against a brute-force minimum over the surface.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "core/shape.hpp"
#include "kernels/laws/wall_contact.hpp"
#include "tests/device_map.hpp"
#include "tests/oracles/oracle_conversions.hpp"
#include "tests/test_harness.hpp"

namespace {

using fluidize::Quat;
using fluidize::Vec3;
using fluidize::WallContact;
namespace oracle = fluidize::oracle;

using fluidize::testing::map_on_device;

struct WallInput {
  Vec3 centre;
  Quat q;
  Vec3 semi;
  Vec3 plane_point, wall_normal;
};

struct SphereWallContact {
  KOKKOS_INLINE_FUNCTION WallContact operator()(const WallInput& w) const {
    return fluidize::sphere_wall_contact(w.centre, w.semi.x, w.plane_point, w.wall_normal);
  }
};

struct DetectWallContact {
  KOKKOS_INLINE_FUNCTION WallContact operator()(const WallInput& w) const {
    return fluidize::detect_wall_contact(w.centre, fluidize::ellipsoid_frame(w.q, w.semi), w.plane_point, w.wall_normal);
  }
};

std::vector<WallContact> detect_on_device(const std::vector<WallInput>& inputs) {
  return map_on_device<WallContact>(inputs, DetectWallContact{});
}

using fluidize::oracle::to_eigen;

Quat quat_z_to(Vec3 v) {  // rotation taking body z onto the unit vector v
  const Vec3 axis = fluidize::cross(Vec3{0, 0, 1}, v);
  const double s = fluidize::norm(axis);
  if (s < 1e-14) return v.z > 0 ? Quat{} : Quat{0, 1, 0, 0};
  return fluidize::axis_angle(axis / s, std::atan2(s, v.z));
}

// Walls along x, y and z with either orientation of the inward normal, through off-origin points.
struct Wall {
  Vec3 point, normal, along;  // along: a direction in the wall plane
};
std::vector<Wall> walls() {
  std::vector<Wall> w;
  const Vec3 e[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int k = 0; k < 3; ++k)
    for (double sign : {1.0, -1.0}) w.push_back({{0.3e-3, -0.2e-3, 0.1e-3}, sign * e[k], e[(k + 1) % 3]});
  return w;
}

void expect_wall_contact(const WallContact& c, const Wall& w, double overlap, double radius, double reach,
                         double scale, const char* what) {
  EXPECT_EQ(c.touching, overlap > 0) << what;
  EXPECT_NEAR(c.overlap, overlap, 1e-12 * scale) << what;
  EXPECT_NEAR(c.radius, radius, 1e-12 * radius) << what;
  EXPECT_LT(fluidize::norm(c.normal + w.normal), 1e-15) << what;
  EXPECT_LT(fluidize::norm(c.point + reach * w.normal), 1e-12 * scale) << what;
}

TEST(WallContact, SphereOnPlane) {
  const double R = 30e-6;
  std::vector<WallInput> inputs;
  std::vector<double> heights;
  for (const Wall& w : walls())
    for (double h : {0.99 * R, 0.999999 * R, 1.01 * R}) {
      inputs.push_back({w.point + h * w.normal + 0.7 * R * w.along, fluidize::axis_angle(w.along, 0.4), {R, R, R},
                        w.point, w.normal});
      heights.push_back(h);
    }
  const auto got = detect_on_device(inputs);
  // The closed-form kernel (all-sphere systems) gives the same contact without a frame.
  const auto closed_form = map_on_device<WallContact>(inputs, SphereWallContact{});
  for (size_t k = 0; k < inputs.size(); ++k) {
    expect_wall_contact(got[k], walls()[k / 3], R - heights[k], R, R, R, "sphere");
    expect_wall_contact(closed_form[k], walls()[k / 3], R - heights[k], R, R, R, "sphere, closed form");
  }
}

TEST(WallContact, SpheroidStandingOnPoleAndLyingOnSide) {
  for (double alpha : {0.25, 0.5, 2.0, 3.5}) {
    const Vec3 semi = fluidize::make_spheroid(50e-6, alpha, 1.0).semi_axes;
    const double a = semi.x, c = semi.z, delta = 1e-3 * a;
    std::vector<WallInput> inputs;
    for (const Wall& w : walls()) {
      inputs.push_back({w.point + (c - delta) * w.normal, quat_z_to(w.normal), semi, w.point, w.normal});
      inputs.push_back({w.point + (a - delta) * w.normal, quat_z_to(w.along), semi, w.point, w.normal});
    }
    const auto got = detect_on_device(inputs);
    for (size_t k = 0; k < walls().size(); ++k) {
      expect_wall_contact(got[2 * k], walls()[k], delta, a * a / c, c, a, "standing on its pole: R* = a^2/c");
      // Equator: meridional radius c^2/a and transverse radius a, Gaussian radius sqrt of their product.
      expect_wall_contact(got[2 * k + 1], walls()[k], delta, c, a, a, "lying on its side: R* = c");
    }
  }
}

TEST(WallContact, TiltedSpheroidMatchesBruteForceMinimum) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> height(0.95, 1.05);
  std::vector<WallInput> inputs;
  for (double alpha : {0.25, 0.5, 1.0, 2.0, 3.5})
    for (const Wall& w : walls())
      for (int k = 0; k < 6; ++k) {
        const auto qa = oracle::random_quaternion(rng);
        const Quat q{qa[0], qa[1], qa[2], qa[3]};
        const Vec3 semi = fluidize::make_spheroid(50e-6, alpha, 1.0).semi_axes;
        const auto e = oracle::make_ellipsoid(q.w, q.x, q.y, q.z, to_eigen(semi));
        const double reach = std::sqrt(to_eigen(w.normal).dot(e.Q * to_eigen(w.normal)));
        inputs.push_back({w.point + height(rng) * reach * w.normal + 1e-5 * w.along, q, semi, w.point, w.normal});
      }
  const auto got = detect_on_device(inputs);
  double worst_overlap = 0, worst_point = 0, worst_radius = 0;
  int touching = 0;
  for (size_t k = 0; k < inputs.size(); ++k) {
    const WallInput& in = inputs[k];
    const auto e = oracle::make_ellipsoid(in.q.w, in.q.x, in.q.y, in.q.z, to_eigen(in.semi));
    const oracle::Vec n = to_eigen(in.wall_normal);
    const oracle::Vec lowest = oracle::lowest_point_along(e, n);
    const double overlap = -(n.dot(to_eigen(in.centre - in.plane_point)) + n.dot(lowest));
    const double radius = 1 / std::sqrt(oracle::gaussian_curvature(to_eigen(in.semi),
                                                                    e.R.transpose() * lowest));
    const double scale = in.semi.x;
    EXPECT_EQ(got[k].touching, overlap > 0) << "case " << k;
    touching += got[k].touching;
    worst_overlap = std::max(worst_overlap, std::abs(got[k].overlap - overlap) / scale);
    worst_point = std::max(worst_point, (to_eigen(got[k].point) - lowest).norm() / scale);
    worst_radius = std::max(worst_radius, std::abs(got[k].radius - radius) / radius);
    EXPECT_NEAR(got[k].overlap, overlap, 1e-12 * scale) << "case " << k;
    EXPECT_LT((to_eigen(got[k].point) - lowest).norm(), 1e-6 * scale) << "case " << k;
    EXPECT_NEAR(got[k].radius, radius, 1e-6 * radius) << "case " << k;
  }
  EXPECT_GT(touching, 30);
  EXPECT_LT(touching, static_cast<int>(inputs.size()) - 30);
  std::printf("[ wall vs brute force ] %zu cases (%d touching): worst overlap %.1e a, point %.1e a, R* %.1e rel\n",
              inputs.size(), touching, worst_overlap, worst_point, worst_radius);
}

}  // namespace
