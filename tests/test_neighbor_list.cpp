#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/constants.hpp"
#include "kernels/laws/contact_geometry.hpp"
#include "kernels/laws/ellipsoid.hpp"
#include "kernels/laws/separation_bound.hpp"
#include "kernels/neighbor_list.hpp"
#include "tests/oracles/oracle_conversions.hpp"
#include "tests/test_harness.hpp"

namespace {

using fluidize::pi;

using fluidize::Box;
using fluidize::Vec3;
using List = fluidize::NeighborList<TestExecSpace>;
using PairVector = std::vector<std::pair<int, int>>;


struct Particles {
  std::vector<Vec3> position;
  std::vector<double> radius;
  int size() const { return static_cast<int>(position.size()); }
};

struct DeviceParticles {
  Kokkos::View<double* [3], TestMemSpace> position;
  Kokkos::View<double*, TestMemSpace> radius;
};

DeviceParticles to_device(const Particles& p) {
  DeviceParticles d{Kokkos::View<double* [3], TestMemSpace>("position", p.size()),
                    Kokkos::View<double*, TestMemSpace>("radius", p.size())};
  auto position = Kokkos::create_mirror_view(d.position);
  auto radius = Kokkos::create_mirror_view(d.radius);
  for (int i = 0; i < p.size(); ++i) {
    position(i, 0) = p.position[i].x;
    position(i, 1) = p.position[i].y;
    position(i, 2) = p.position[i].z;
    radius(i) = p.radius[i];
  }
  Kokkos::deep_copy(d.position, position);
  Kokkos::deep_copy(d.radius, radius);
  return d;
}

// A box of thickness ly holding n spheres with radii uniform in [0.5, 1.75] r_base at the
// number density of a packing of solid fraction 0.6, square in x-z.
Box dense_box(int n, double r_base, double ly, bool periodic) {
  const double a = 0.5, b = 1.75;
  const double mean_r3 = (std::pow(b, 4) - std::pow(a, 4)) / (4 * (b - a)) * std::pow(r_base, 3);
  const double volume = n * (4.0 / 3.0) * pi * mean_r3 / 0.6;
  const double side = std::sqrt(volume / ly);
  Box box;
  box.lo = {-0.3 * side, -0.5 * ly, 0.0};  // hi.y - lo.y == ly exactly
  box.hi = {0.7 * side, 0.5 * ly, side};
  box.periodic_y = periodic;
  return box;
}

// Random centres (overlaps allowed: the list sees only centres and radii). A fraction of them
// lies within `band` of y = lo.y or hi.y, so periodic-image pairs occur, a few lie slightly
// outside the box in x and z, and two sit exactly on y = lo.y and y = hi.y. Particle 0 has the
// largest radius, 1.75 r_base, so the cutoff is known.
Particles random_particles(int n, const Box& box, double r_base, double near_y_fraction, double band,
                           std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Particles p;
  const Vec3 l = box.hi - box.lo;
  for (int i = 0; i < n; ++i) {
    Vec3 x{box.lo.x + l.x * u(rng), box.lo.y + l.y * u(rng), box.lo.z + l.z * u(rng)};
    if (u(rng) < near_y_fraction) x.y = u(rng) < 0.5 ? box.lo.y + band * u(rng) : box.hi.y - band * u(rng);
    if (u(rng) < 0.02) x.x = u(rng) < 0.5 ? box.lo.x - r_base * u(rng) : box.hi.x + r_base * u(rng);
    if (u(rng) < 0.02) x.z = u(rng) < 0.5 ? box.lo.z - r_base * u(rng) : box.hi.z + r_base * u(rng);
    p.position.push_back(x);
    p.radius.push_back(r_base * (0.5 + 1.25 * u(rng)));
  }
  if (n >= 1) p.radius[0] = 1.75 * r_base;
  if (n >= 2) {
    p.position[n / 3].y = box.lo.y;
    p.position[n / 2].y = box.periodic_y ? std::nextafter(box.hi.y, box.lo.y) : box.hi.y;
  }
  return p;
}

// The N^2 oracle, with its own minimum image: the nearest of the images y + k L, k = -1, 0, 1.
PairVector brute_force_pairs(const Particles& p, const Box& box, double skin) {
  PairVector pairs;
  const double ly = box.hi.y - box.lo.y;
  for (int i = 0; i < p.size(); ++i)
    for (int j = i + 1; j < p.size(); ++j) {
      const double dx = p.position[j].x - p.position[i].x;
      const double dz = p.position[j].z - p.position[i].z;
      const double dy0 = p.position[j].y - p.position[i].y;
      double d2 = dx * dx + dy0 * dy0 + dz * dz;
      if (box.periodic_y)
        for (int k : {-1, 1}) {
          const double dy = dy0 + k * ly;
          d2 = std::min(d2, dx * dx + dy * dy + dz * dz);
        }
      const double cutoff = p.radius[i] + p.radius[j] + skin;
      if (d2 < cutoff * cutoff) pairs.emplace_back(i, j);
    }
  return pairs;
}

int count_periodic_image_pairs(const PairVector& pairs, const Particles& p, const Box& box) {
  int count = 0;
  for (const auto& [i, j] : pairs)
    if (std::abs(p.position[j].y - p.position[i].y) > 0.5 * box.length_y()) ++count;
  return count;
}

template <class View>
std::vector<int> to_vector(const View& v) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  return std::vector<int>(h.data(), h.data() + h.extent(0));
}

struct HostList {
  int n = 0, num_pairs = 0;
  std::vector<int> offsets, first, second, reverse_offsets, reverse_pair, cell_offsets, cell_particles;
};

HostList copy_to_host(const List& list) {
  return {list.num_particles(),          list.num_pairs(),           to_vector(list.offsets),
          to_vector(list.first),         to_vector(list.second),     to_vector(list.reverse_offsets),
          to_vector(list.reverse_pair),  to_vector(list.cell_offsets()), to_vector(list.cell_particles())};
}

// Checks the CSR structure, the transpose and the cell lists, and that the pairs are exactly
// the oracle's, in its (i, then j) order.
void expect_matches_oracle(const HostList& h, const PairVector& oracle, int n) {
  ASSERT_EQ(h.n, n);
  ASSERT_EQ(h.num_pairs, static_cast<int>(oracle.size()));
  ASSERT_EQ(h.offsets.size(), static_cast<size_t>(n + 1));
  ASSERT_EQ(h.first.size(), oracle.size());
  ASSERT_EQ(h.second.size(), oracle.size());
  EXPECT_EQ(h.offsets[0], 0);
  EXPECT_EQ(h.offsets[n], h.num_pairs);
  for (int i = 0; i < n; ++i) {
    ASSERT_LE(h.offsets[i], h.offsets[i + 1]) << "i = " << i;
    for (int k = h.offsets[i]; k < h.offsets[i + 1]; ++k) {
      EXPECT_EQ(h.first[k], i) << "pair " << k;
      EXPECT_GT(h.second[k], i) << "pair " << k;
      if (k > h.offsets[i]) {
        EXPECT_LT(h.second[k - 1], h.second[k]) << "row " << i << " not ascending";
      }
    }
  }
  int mismatches = 0;
  for (size_t k = 0; k < oracle.size(); ++k)
    if (h.first[k] != oracle[k].first || h.second[k] != oracle[k].second) ++mismatches;
  EXPECT_EQ(mismatches, 0) << "pairs differ from the brute-force list";

  ASSERT_EQ(h.reverse_offsets.size(), static_cast<size_t>(n + 1));
  ASSERT_EQ(h.reverse_pair.size(), oracle.size());
  EXPECT_EQ(h.reverse_offsets[0], 0);
  EXPECT_EQ(h.reverse_offsets[n], h.num_pairs);
  std::vector<int> seen(oracle.size(), 0);
  for (int j = 0; j < n; ++j) {
    ASSERT_LE(h.reverse_offsets[j], h.reverse_offsets[j + 1]);
    for (int k = h.reverse_offsets[j]; k < h.reverse_offsets[j + 1]; ++k) {
      const int p = h.reverse_pair[k];
      ASSERT_GE(p, 0);
      ASSERT_LT(p, h.num_pairs);
      EXPECT_EQ(h.second[p], j) << "reverse pair " << p << " listed under " << j;
      ++seen[p];
      if (k > h.reverse_offsets[j]) {
        EXPECT_LT(h.reverse_pair[k - 1], p) << "reverse row " << j << " not ascending";
      }
    }
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), h.num_pairs) << "a pair missing from or repeated in the transpose";

  std::vector<int> in_cells(n, 0);
  ASSERT_EQ(h.cell_particles.size(), static_cast<size_t>(n));
  for (size_t c = 0; c + 1 < h.cell_offsets.size(); ++c)
    for (int k = h.cell_offsets[c]; k < h.cell_offsets[c + 1]; ++k) {
      ++in_cells[h.cell_particles[k]];
      if (k > h.cell_offsets[c]) {
        EXPECT_LT(h.cell_particles[k - 1], h.cell_particles[k]);
      }
    }
  EXPECT_EQ(std::count(in_cells.begin(), in_cells.end(), 1), n) << "cell lists are not a partition";
}

constexpr double kRadius = 1.0;
constexpr double kSkin = 0.3;
constexpr double kCutoff = 2 * 1.75 * kRadius + kSkin;  // the cell width the list needs

TEST(NeighborList, PeriodicDenseMixtureMatchesBruteForce) {
  const int n = 2000;
  const Box box = dense_box(n, kRadius, 13.0, true);
  const Particles p = random_particles(n, box, kRadius, 0.3, 2.0, 11);
  const DeviceParticles d = to_device(p);
  List list;
  list.build(d.position, d.radius, box, kSkin);
  const PairVector oracle = brute_force_pairs(p, box, kSkin);
  EXPECT_EQ(list.grid().ny, 3);
  EXPECT_GT(count_periodic_image_pairs(oracle, p, box), 100);
  EXPECT_GT(oracle.size(), static_cast<size_t>(2 * n));
  expect_matches_oracle(copy_to_host(list), oracle, n);
}

TEST(NeighborList, WalledBoxMatchesBruteForce) {
  const int n = 2000;
  const Box box = dense_box(n, kRadius, 13.0, false);
  const Particles p = random_particles(n, box, kRadius, 0.3, 2.0, 12);
  const DeviceParticles d = to_device(p);
  List list;
  list.build(d.position, d.radius, box, kSkin);
  const PairVector oracle = brute_force_pairs(p, box, kSkin);
  EXPECT_EQ(count_periodic_image_pairs(oracle, p, box), 0);
  EXPECT_GT(oracle.size(), static_cast<size_t>(2 * n));
  expect_matches_oracle(copy_to_host(list), oracle, n);
}

TEST(NeighborList, TwoBuildsGiveIdenticalArrays) {
  const int n = 2000;
  const Box box = dense_box(n, kRadius, 13.0, true);
  const Particles p = random_particles(n, box, kRadius, 0.3, 2.0, 13);
  const DeviceParticles d = to_device(p);
  List list;
  list.build(d.position, d.radius, box, kSkin);
  const HostList a = copy_to_host(list);
  list.build(d.position, d.radius, box, kSkin);
  const HostList b = copy_to_host(list);
  EXPECT_EQ(list.builds(), 2);
  EXPECT_GT(a.num_pairs, 0);
  EXPECT_EQ(a.offsets, b.offsets);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
  EXPECT_EQ(a.reverse_offsets, b.reverse_offsets);
  EXPECT_EQ(a.reverse_pair, b.reverse_pair);
  EXPECT_EQ(a.cell_particles, b.cell_particles);
}

// A periodic axis of 2 cells: the -1 and +1 neighbours are the same cell; of 3 cells, the -1
// neighbour of the first is the +1 neighbour of the last. Either would double pairs if visited twice.
TEST(NeighborList, PeriodicAxisOfTwoAndThreeCellsCountsEachPairOnce) {
  struct Case {
    double thickness;
    int cells;
  };
  for (const Case c : {Case{2 * kCutoff * (1 + 1e-6), 2}, Case{3 * kCutoff * (1 + 1e-6), 3}, Case{2 * kCutoff, 1}}) {
    const int n = 600;
    const Box box = dense_box(n, kRadius, c.thickness, true);
    const Particles p = random_particles(n, box, kRadius, 0.3, 2.0, 14 + c.cells);
    const DeviceParticles d = to_device(p);
    List list;
    list.build(d.position, d.radius, box, kSkin);
    const PairVector oracle = brute_force_pairs(p, box, kSkin);
    SCOPED_TRACE("thickness " + std::to_string(c.thickness));
    EXPECT_EQ(list.grid().ny, c.cells);
    EXPECT_GT(count_periodic_image_pairs(oracle, p, box), 50);
    expect_matches_oracle(copy_to_host(list), oracle, n);
  }
}

TEST(NeighborList, ThinPeriodicBoxIsRejectedWithItsThickness) {
  const int n = 200;
  Box box = dense_box(n, kRadius, 2 * kCutoff * (1 - 1e-6), true);
  const Particles p = random_particles(n, box, kRadius, 0.0, 0.0, 15);
  const DeviceParticles d = to_device(p);
  List list;
  try {
    list.build(d.position, d.radius, box, kSkin);
    ADD_FAILURE() << "a periodic thickness below 2 * (2 * max radius + skin) was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("periodic thickness"), std::string::npos) << msg;
    EXPECT_NE(msg.find("ambiguous"), std::string::npos) << msg;
  }
  EXPECT_EQ(list.builds(), 0);
  box.periodic_y = false;  // walls: no images, no limit
  EXPECT_NO_THROW(list.build(d.position, d.radius, box, kSkin));
}

void move_particle(const DeviceParticles& d, int i, Vec3 to) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d.position);
  h(i, 0) = to.x;
  h(i, 1) = to.y;
  h(i, 2) = to.z;
  Kokkos::deep_copy(d.position, h);
}

TEST(NeighborList, RebuildWhenADisplacementExceedsHalfTheSkin) {
  const int n = 300;
  const Box box = dense_box(n, kRadius, 13.0, true);
  Particles p = random_particles(n, box, kRadius, 0.0, 0.0, 16);
  const double ly = box.length_y();
  p.position[5].y = box.hi.y - 0.2 * kSkin;  // about to cross the periodic boundary upwards
  p.position[9].y = box.lo.y + 0.2 * kSkin;  // and downwards
  const DeviceParticles d = to_device(p);
  List list;
  EXPECT_TRUE(list.needs_rebuild(d.position)) << "no build yet";
  list.build(d.position, d.radius, box, kSkin);
  EXPECT_FALSE(list.needs_rebuild(d.position));

  const Vec3 diagonal = Vec3{1, 1, 1} / std::sqrt(3.0);
  const Vec3 p3 = p.position[3];
  move_particle(d, 3, p3 + 0.49 * kSkin * diagonal);
  EXPECT_FALSE(list.needs_rebuild(d.position)) << "0.49 skin";
  const auto reference = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.reference_position());
  EXPECT_EQ(reference(3, 0), p3.x) << "the reference must keep the positions of the build";
  EXPECT_EQ(reference(3, 2), p3.z);
  move_particle(d, 3, p3 + 0.51 * kSkin * diagonal);
  EXPECT_TRUE(list.needs_rebuild(d.position)) << "0.51 skin";
  move_particle(d, 3, p3);

  // Moves across the periodic boundary, with the positions wrapped as the integrator does.
  for (const auto& [i, direction] : {std::pair<int, double>{5, 1.0}, std::pair<int, double>{9, -1.0}}) {
    const Vec3 start = p.position[i];
    for (const double fraction : {0.49, 0.51}) {
      const Vec3 moved = box.wrap(start + Vec3{0, direction * fraction * kSkin, 0});
      ASSERT_GT(std::abs(moved.y - start.y), 0.5 * ly) << "the move must cross the boundary";
      move_particle(d, i, moved);
      EXPECT_EQ(list.needs_rebuild(d.position), fraction > 0.5) << "particle " << i << ", " << fraction << " skin";
    }
    move_particle(d, i, start);
  }
  EXPECT_FALSE(list.needs_rebuild(d.position));

  p.position.pop_back();
  p.radius.pop_back();
  const DeviceParticles fewer = to_device(p);
  EXPECT_TRUE(list.needs_rebuild(fewer.position)) << "particle count changed";
  list.set_builds(41);  // a restart restores the counter
  list.build(d.position, d.radius, box, kSkin);
  EXPECT_EQ(list.builds(), 42);
}

TEST(NeighborList, EmptyAndSingleParticle) {
  Box box;
  box.lo = {0, 0, 0};
  box.hi = {10, 10, 10};
  for (int n : {0, 1}) {
    Particles p;
    if (n == 1) {
      p.position.push_back({5, 5, 5});
      p.radius.push_back(1.0);
    }
    const DeviceParticles d = to_device(p);
    List list;
    list.build(d.position, d.radius, box, kSkin);
    const HostList h = copy_to_host(list);
    EXPECT_EQ(h.n, n);
    EXPECT_EQ(h.num_pairs, 0);
    EXPECT_EQ(h.offsets, std::vector<int>(n + 1, 0));
    EXPECT_EQ(h.reverse_offsets, std::vector<int>(n + 1, 0));
    EXPECT_TRUE(h.first.empty() && h.second.empty() && h.reverse_pair.empty());
    EXPECT_FALSE(list.needs_rebuild(d.position));
  }
}

// Spheroids for the orientation-aware list: semi-axes (r_e, r_e, r_p) of volume-equivalent
// radius 1, random orientations, bounding radius = largest semi-axis.
struct Spheroids {
  Particles centres;  // radius = bounding radius
  std::vector<fluidize::Quat> orientation;
  std::vector<Vec3> semi_axes;
  std::vector<fluidize::EllipsoidFrame> frame;
};

fluidize::Quat random_orientation(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return fluidize::normalized(fluidize::Quat{g(rng), g(rng), g(rng), g(rng)});
}

Spheroids random_spheroids(int n, const Box& box, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Spheroids s;
  s.centres = random_particles(n, box, kRadius, 0.3, 2.0, seed);
  for (int i = 0; i < n; ++i) {
    const double alpha = i % 3 == 0 ? 0.4 : (i % 3 == 1 ? 2.5 : 1.0);  // oblate, prolate, spheres
    const Vec3 axes{std::cbrt(1 / alpha), std::cbrt(1 / alpha), std::cbrt(alpha * alpha)};
    s.semi_axes.push_back(axes);
    s.orientation.push_back(random_orientation(rng));
    s.frame.push_back(fluidize::ellipsoid_frame(s.orientation.back(), axes));
    s.centres.radius[i] = std::max(axes.x, axes.z);
  }
  return s;
}

// How far a turn moves a surface point per unit of 2 sin(theta/2): the bounding radius, 0 for a sphere.
double spheroid_sweep(const Spheroids& s, int i) {
  return s.semi_axes[i].x == s.semi_axes[i].z ? 0.0 : s.centres.radius[i];
}

struct DeviceShapes {
  Kokkos::View<double* [6], TestMemSpace> support;
  Kokkos::View<double* [4], TestMemSpace> orientation;
  Kokkos::View<double*, TestMemSpace> sweep;
  fluidize::CandidateShapes<TestMemSpace> view(double reach) const { return {support, orientation, sweep, reach}; }
};

DeviceShapes to_device(const Spheroids& s) {
  const int n = s.centres.size();
  DeviceShapes d{Kokkos::View<double* [6], TestMemSpace>("support", n),
                 Kokkos::View<double* [4], TestMemSpace>("orientation", n),
                 Kokkos::View<double*, TestMemSpace>("sweep", n)};
  auto Q = Kokkos::create_mirror_view(d.support);
  auto q = Kokkos::create_mirror_view(d.orientation);
  auto sweep = Kokkos::create_mirror_view(d.sweep);
  for (int i = 0; i < n; ++i) {
    fluidize::store_symmetric(Q, i, s.frame[i].Q);
    fluidize::store_quat(q, i, s.orientation[i]);
    sweep(i) = spheroid_sweep(s, i);
  }
  Kokkos::deep_copy(d.support, Q);
  Kokkos::deep_copy(d.orientation, q);
  Kokkos::deep_copy(d.sweep, sweep);
  return d;
}

// Minimum-image displacement j - i, as the oracle takes it.
Vec3 minimum_image(const Particles& p, const Box& box, int i, int j) {
  Vec3 r = p.position[j] - p.position[i];
  const double ly = box.length_y();
  if (box.periodic_y) {
    if (r.y > 0.5 * ly) r.y -= ly;
    if (r.y < -0.5 * ly) r.y += ly;
  }
  return r;
}

// The separating-axis gap along the line of centres, |r| - h_i(r^) - h_j(r^), written out here.
double axis_gap(const Spheroids& s, int i, int j, Vec3 r) {
  const double d = fluidize::norm(r);
  const Vec3 u = r / d;
  return d - fluidize::support_height(s.frame[i].Q, u) - fluidize::support_height(s.frame[j].Q, u);
}

// 1500 random spheroids in a dense periodic box, on the device, with the list of their build
// (no van der Waals reach) and its host copy.
struct SpheroidBed {
  Box box;
  Spheroids s;
  DeviceParticles d;
  DeviceShapes shapes;
  List list;
  HostList h;
  explicit SpheroidBed(std::uint64_t seed)
      : box(dense_box(1500, kRadius, 13.0, true)), s(random_spheroids(1500, box, seed)), d(to_device(s.centres)),
        shapes(to_device(s)) {
    list.build(d.position, d.radius, box, kSkin, shapes.view(0.0));
    h = copy_to_host(list);
  }
  int size() const { return s.centres.size(); }
};

Vec3 random_axis(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  return fluidize::normalized(Vec3{u(rng), u(rng), u(rng)});
}

TEST(NeighborList, OrientationAwareListKeepsExactlyThePairsWithinTheSkinAlongTheAxis) {
  const int n = 1500;
  const Box box = dense_box(n, kRadius, 13.0, true);
  const Spheroids s = random_spheroids(n, box, 21);
  const DeviceParticles d = to_device(s.centres);
  const DeviceShapes shapes = to_device(s);
  for (const double reach : {0.0, 0.2}) {
    List list;
    list.build(d.position, d.radius, box, kSkin, shapes.view(reach));
    PairVector oracle;
    const PairVector bounding = brute_force_pairs(s.centres, box, kSkin);
    for (const auto& [i, j] : bounding)
      if (axis_gap(s, i, j, minimum_image(s.centres, box, i, j)) <= kSkin + reach) oracle.emplace_back(i, j);
    SCOPED_TRACE("reach " + std::to_string(reach));
    EXPECT_GT(count_periodic_image_pairs(oracle, s.centres, box), 50);
    EXPECT_LT(oracle.size(), 0.8 * bounding.size()) << "the bounding spheres of spheroids hold many far pairs";
    expect_matches_oracle(copy_to_host(list), oracle, n);
  }
}

// The guarantee the pruning rests on: a pruned pair does not touch while each particle has moved
// and turned by less than half the skin in all, |dx| + R 2 sin(theta/2) < skin / 2. Each pruned
// pair is pushed towards the other along the line of centres and turned about a random axis,
// splitting the budget between the two in several ways; the exact narrow phase decides.
TEST(NeighborList, PrunedPairsCannotTouchBeforeTheSkinCriterionFires) {
  const SpheroidBed bed(22);
  const Box& box = bed.box;
  const Spheroids& s = bed.s;
  const HostList& h = bed.h;
  std::vector<std::pair<int, int>> kept;
  for (int k = 0; k < h.num_pairs; ++k) kept.emplace_back(h.first[k], h.second[k]);
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double budget = 0.999 * 0.5 * kSkin;
  int pruned = 0, near_pruned = 0, touching = 0;
  for (const auto& [i, j] : brute_force_pairs(s.centres, box, kSkin)) {
    if (std::binary_search(kept.begin(), kept.end(), std::make_pair(i, j))) continue;
    ++pruned;
    const Vec3 r = minimum_image(s.centres, box, i, j);
    if (axis_gap(s, i, j, r) < 2 * kSkin) ++near_pruned;
    const Vec3 u_r = r / fluidize::norm(r);
    for (int trial = 0; trial < 8; ++trial) {
      Vec3 moved_r = r;
      fluidize::EllipsoidFrame frame[2] = {s.frame[i], s.frame[j]};
      const int ends[2] = {i, j};
      for (int e = 0; e < 2; ++e) {
        const double move = budget * u(rng);  // the rest of the budget goes into the turn
        moved_r = moved_r - (e == 0 ? 1.0 : -1.0) * move * u_r;
        const double sweep = s.semi_axes[ends[e]].x == s.semi_axes[ends[e]].z ? 0.0 : s.centres.radius[ends[e]];
        if (sweep == 0) continue;
        const double sin_half = std::min(1.0, (budget - move) / (2 * sweep));
        const double angle = 2 * std::asin(sin_half);
        const fluidize::Quat turn = fluidize::axis_angle(random_axis(rng), angle);
        frame[e] = fluidize::ellipsoid_frame(turn * s.orientation[ends[e]], s.semi_axes[ends[e]]);
      }
      if (fluidize::detect_contact(moved_r, frame[0], frame[1], -1, -1).touching) ++touching;
    }
  }
  EXPECT_GT(near_pruned, 200) << "too few pruned pairs near the skin to test the bound";
  EXPECT_EQ(touching, 0) << "of " << pruned << " pruned pairs, moved within the skin budget";
}

// The pair kernel skips by the list's gap bound (kernels/laws/separation_bound.hpp). Against the
// support-function oracle's exact distance (tests/oracles, dense sampling of directions): never
// above it, never below the line-of-centres gap, exact for two spheres; and for separated pairs
// near it, which is what makes the skip worth having.
TEST(NeighborList, GapBoundLiesBelowTheSurfaceDistanceAndNearIt) {
  const SpheroidBed bed(25);
  const Box& box = bed.box;
  const Spheroids& s = bed.s;
  const HostList& h = bed.h;
  const auto bound = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), bed.list.gap_bound);
  ASSERT_EQ(static_cast<int>(bound.extent(0)), h.num_pairs);
  std::mt19937_64 rng(26);
  int separated = 0, near_exact = 0, checked = 0;
  double worst_excess = -1;
  for (int k = 0; k < h.num_pairs; k += 7) {  // a sample: the oracle is slow
    const int i = h.first[k], j = h.second[k];
    const Vec3 r = minimum_image(s.centres, box, i, j);
    const auto ei = fluidize::oracle::oracle_ellipsoid(s.orientation[i], s.semi_axes[i]);
    const auto ej = fluidize::oracle::oracle_ellipsoid(s.orientation[j], s.semi_axes[j]);
    const double exact = -fluidize::oracle::minimum_translation(ei.Q, ej.Q, fluidize::oracle::to_eigen(r), rng, 600).depth;
    ++checked;
    worst_excess = std::max(worst_excess, bound(k) - exact);
    EXPECT_LE(bound(k), exact + 1e-12) << "pair " << i << "-" << j << ": the bound must stay below the distance";
    EXPECT_GE(bound(k), axis_gap(s, i, j, r) - 1e-12) << "pair " << i << "-" << j;
    const bool spheres = s.semi_axes[i].x == s.semi_axes[i].z && s.semi_axes[j].x == s.semi_axes[j].z;
    if (spheres) {
      EXPECT_NEAR(bound(k), fluidize::norm(r) - s.semi_axes[i].x - s.semi_axes[j].x, 1e-12);
    }
    if (exact > 0.01 * kRadius) {
      ++separated;
      near_exact += bound(k) > 0.9 * exact;
    }
  }
  std::printf("[ bound ] %d pairs, %d separated: %d with the bound above 0.9 of the distance, worst excess %.2e\n",
              checked, separated, near_exact, worst_excess);
  EXPECT_GT(separated, 100);
  EXPECT_GT(near_exact, 0.8 * separated) << "the second normal should land near the common normal";
}

// The skip's guarantee, end to end through the list: after every particle moved and turned
// (within the skin budget, so no rebuild is due), needs_rebuild has recorded each surface sweep
// |dx| + R 2 sin(theta/2), and no pair the ApartTest proves apart touches by the exact narrow
// phase.
TEST(NeighborList, PairsProvenApartDoNotTouchAfterTheParticlesMoveAndTurn) {
  SpheroidBed bed(27);
  const int n = bed.size();
  const Box& box = bed.box;
  Spheroids& s = bed.s;
  const DeviceParticles& d = bed.d;
  DeviceShapes& shapes = bed.shapes;
  List& list = bed.list;
  const HostList& h = bed.h;
  std::mt19937_64 rng(28);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // Each particle spends a random part of a budget just under skin / 2, some on a move in a
  // random direction, the rest on a turn about a random axis.
  const double budget = 0.999 * 0.5 * kSkin;
  auto position = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d.position);
  auto orientation = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), shapes.orientation);
  std::vector<double> expected_sweep(n);
  for (int i = 0; i < n; ++i) {
    const double spent = budget * u(rng);
    const double move = spheroid_sweep(s, i) == 0 ? spent : spent * u(rng);
    const Vec3 dx = move * random_axis(rng);
    const Vec3 moved = box.wrap(s.centres.position[i] + dx);
    for (int k = 0; k < 3; ++k) position(i, k) = moved[k];
    double turn_sweep = 0;
    if (spheroid_sweep(s, i) > 0) {
      const double angle = 2 * std::asin((spent - move) / (2 * spheroid_sweep(s, i)));
      s.orientation[i] = fluidize::axis_angle(random_axis(rng), angle) * s.orientation[i];
      turn_sweep = spent - move;
    }
    fluidize::store_quat(orientation, i, s.orientation[i]);
    s.frame[i] = fluidize::ellipsoid_frame(s.orientation[i], s.semi_axes[i]);
    s.centres.position[i] = moved;
    expected_sweep[i] = move + turn_sweep;
  }
  Kokkos::deep_copy(d.position, position);
  Kokkos::deep_copy(shapes.orientation, orientation);
  ASSERT_FALSE(list.needs_rebuild(d.position, shapes.orientation)) << "every sweep is below skin / 2";
  const auto sweep = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.surface_sweep);
  for (int i = 0; i < n; ++i) ASSERT_NEAR(sweep(i), expected_sweep[i], 1e-9 * kRadius) << "particle " << i;

  const fluidize::ApartTest<Kokkos::HostSpace> test{
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.gap_bound), sweep, 0.0};
  int proven = 0, touching_proven = 0;
  for (int p = 0; p < h.num_pairs; ++p) {
    const int i = h.first[p], j = h.second[p];
    if (!test.proves_apart(p, i, j)) continue;
    ++proven;
    touching_proven +=
        fluidize::detect_contact(minimum_image(s.centres, box, i, j), s.frame[i], s.frame[j], -1, -1).touching;
  }
  std::printf("[ apart ] %d of %d pairs proven apart after the moves\n", proven, h.num_pairs);
  EXPECT_GT(proven, h.num_pairs / 10);
  EXPECT_EQ(touching_proven, 0) << "of " << proven << " pairs proven apart";
}

TEST(NeighborList, OrientationAwareListRebuildsWhenATurnSweepsHalfTheSkin) {
  const int n = 300;
  const Box box = dense_box(n, kRadius, 13.0, true);
  const Spheroids s = random_spheroids(n, box, 24);
  const DeviceParticles d = to_device(s.centres);
  DeviceShapes shapes = to_device(s);
  List list;
  list.build(d.position, d.radius, box, kSkin, shapes.view(0.0));
  EXPECT_FALSE(list.needs_rebuild(d.position, shapes.orientation));
  EXPECT_THROW((void)list.needs_rebuild(d.position), std::invalid_argument) << "orientations are needed";
  const int prolate = 1;  // i % 3 == 1: alpha 2.5
  const double radius = s.centres.radius[prolate];
  const Vec3 p = s.centres.position[prolate];
  const Vec3 axis = fluidize::normalized(Vec3{0.3, -0.5, 0.8});
  auto turn_to = [&](double sweep_fraction, double move_fraction) {
    const double angle = 2 * std::asin(sweep_fraction * 0.5 * kSkin / (2 * radius));
    auto q = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), shapes.orientation);
    fluidize::store_quat(q, prolate, fluidize::axis_angle(axis, angle) * s.orientation[prolate]);
    Kokkos::deep_copy(shapes.orientation, q);
    move_particle(d, prolate, p + move_fraction * 0.5 * kSkin * Vec3{1, 0, 0});
    return list.needs_rebuild(d.position, shapes.orientation);
  };
  EXPECT_FALSE(turn_to(0.98, 0.0)) << "a turn sweeping 0.98 of skin / 2";
  EXPECT_TRUE(turn_to(1.02, 0.0)) << "a turn sweeping 1.02 of skin / 2";
  EXPECT_FALSE(turn_to(0.49, 0.49)) << "move and turn together below skin / 2";
  EXPECT_TRUE(turn_to(0.52, 0.5)) << "move and turn together above skin / 2";
  const auto reference = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.reference_orientation());
  EXPECT_EQ(reference(prolate, 0), s.orientation[prolate].w) << "the reference keeps the orientations of the build";
  // A sphere's turn moves no surface point.
  const int sphere = 2;
  auto q = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), shapes.orientation);
  fluidize::store_quat(q, prolate, s.orientation[prolate]);
  fluidize::store_quat(q, sphere, fluidize::axis_angle(axis, 3.0) * s.orientation[sphere]);
  Kokkos::deep_copy(shapes.orientation, q);
  move_particle(d, prolate, p);
  EXPECT_FALSE(list.needs_rebuild(d.position, shapes.orientation));
}

// Not asserted: the build time of the seed's bed (18,000 spheres, 60 x 6 x 480 d_p box,
// poured to solid fraction ~0.6), reported for the thread count this binary runs with.
TEST(NeighborList, BuildTimeOfTheSeedBed) {
  const int n = 18000;
  const double d_p = 1.0;
  Box box;
  box.lo = {0, 0, 0};
  box.hi = {60 * d_p, 6 * d_p, 480 * d_p};
  const double bed_height = n * (pi / 6) * std::pow(d_p, 3) / 0.6 / (60 * 6 * d_p * d_p);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const double spread : {0.0, 0.5}) {  // monodisperse, then radii within +-50 %
    Particles p;
    for (int i = 0; i < n; ++i) {
      p.position.push_back({60 * d_p * u(rng), 6 * d_p * u(rng), bed_height * u(rng)});
      p.radius.push_back(0.5 * d_p * (1 + spread * (2 * u(rng) - 1)));
    }
    const DeviceParticles d = to_device(p);
    List list;
    list.build(d.position, d.radius, box, 0.1 * d_p);  // warm-up: first-touch allocations
    std::vector<double> ms;
    for (int k = 0; k < 5; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      list.build(d.position, d.radius, box, 0.1 * d_p);
      Kokkos::fence();
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    std::printf("[ timing ] %s: n = %d, radius spread %.0f %%, %d pairs, %d x %d x %d cells, concurrency %d: "
                "build median %.2f ms (min %.2f)\n",
                TestExecSpace::name(), n, 100 * spread, list.num_pairs(), list.grid().nx, list.grid().ny,
                list.grid().nz, TestExecSpace().concurrency(), ms[2], ms[0]);
    EXPECT_GT(list.num_pairs(), n);
  }
}

}  // namespace
