// The bed's structure (kernels/analysis/): cluster labels against a brute-force union-find on
// random graphs and under reordering; the gyration elongation and length of known shapes; each
// particle's force taken apart into contact and van der Waals parts, against the laws written out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "kernels/analysis/cluster_shapes.hpp"
#include "kernels/analysis/particle_clusters.hpp"
#include "kernels/analysis/particle_force_parts.hpp"
#include "tests/dem_test_setup.hpp"

namespace {

using namespace fluidize;
using IntView = Kokkos::View<int*, TestMemSpace>;

// A pair list over n particles: pairs (first < second) sorted by first, with flags.
struct Graph {
  int n = 0;
  std::vector<long long> id;
  std::vector<int> first, second, touching, cohesive;
};

Graph random_graph(int n, int pairs, unsigned seed) {
  std::mt19937 rng(seed);
  Graph g;
  g.n = n;
  for (int i = 0; i < n; ++i) g.id.push_back(1000 + 7 * i);
  std::shuffle(g.id.begin(), g.id.end(), rng);
  std::vector<std::pair<int, int>> list;
  std::uniform_int_distribution<int> pick(0, n - 1);
  while (static_cast<int>(list.size()) < pairs) {
    // Mostly near neighbours in index, as a binned list is, so that chains and big clusters form.
    const int i = pick(rng), j = std::min(n - 1, i + 1 + static_cast<int>(rng() % 6));
    if (i != j) list.emplace_back(i, j);
  }
  std::sort(list.begin(), list.end());
  list.erase(std::unique(list.begin(), list.end()), list.end());
  for (const auto& [i, j] : list) {
    g.first.push_back(i);
    g.second.push_back(j);
    const unsigned r = rng() % 10;
    g.touching.push_back(r < 3 ? 1 : 0);
    g.cohesive.push_back(r >= 3 && r < 5 ? 1 : 0);
  }
  return g;
}

IntView device_ints(const std::vector<int>& v, const char* label) {
  IntView d(std::string(label), v.size());
  auto h = Kokkos::create_mirror_view(d);
  for (std::size_t k = 0; k < v.size(); ++k) h(k) = v[k];
  Kokkos::deep_copy(d, h);
  return d;
}

Kokkos::View<long long*, TestMemSpace> device_ids(const std::vector<long long>& v) {
  Kokkos::View<long long*, TestMemSpace> d("id", v.size());
  auto h = Kokkos::create_mirror_view(d);
  for (std::size_t k = 0; k < v.size(); ++k) h(k) = v[k];
  Kokkos::deep_copy(d, h);
  return d;
}

std::vector<long long> device_labels(const Graph& g, ClusterBond bond, std::vector<int>* sizes = nullptr) {
  PairState<TestMemSpace> pairs;
  pairs.num_pairs = static_cast<int>(g.first.size());
  pairs.first = device_ints(g.first, "first");
  pairs.second = device_ints(g.second, "second");
  pairs.touching = device_ints(g.touching, "touching");
  pairs.cohesive = device_ints(g.cohesive, "cohesive");
  const auto id = device_ids(g.id);
  const auto c = find_clusters<TestExecSpace>(pairs, id, bond);
  auto label = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.label);
  auto size = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.size);
  if (sizes) sizes->assign(size.data(), size.data() + g.n);
  return {label.data(), label.data() + g.n};
}

// Union-find with path halving, one pair after the other: the reference.
std::vector<long long> union_find_labels(const Graph& g, ClusterBond bond) {
  std::vector<int> parent(g.n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t p = 0; p < g.first.size(); ++p) {
    if (!g.touching[p] && !(bond == ClusterBond::cohesion && g.cohesive[p])) continue;
    parent[find(g.first[p])] = find(g.second[p]);
  }
  std::vector<long long> smallest(g.n, -1), label(g.n);
  for (int i = 0; i < g.n; ++i) {
    const int r = find(i);
    if (smallest[r] < 0 || g.id[i] < smallest[r]) smallest[r] = g.id[i];
  }
  for (int i = 0; i < g.n; ++i) label[i] = smallest[find(i)];
  return label;
}

TEST(ParticleClusters, LabelsMatchUnionFindByContactAndByBond) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const Graph g = random_graph(400 + 50 * seed, 300 + 120 * seed, seed);
    for (ClusterBond bond : {ClusterBond::contact, ClusterBond::cohesion}) {
      std::vector<int> sizes;
      const std::vector<long long> got = device_labels(g, bond, &sizes);
      const std::vector<long long> want = union_find_labels(g, bond);
      ASSERT_EQ(got, want) << "seed " << seed << (bond == ClusterBond::contact ? " contact" : " bond");
      for (int i = 0; i < g.n; ++i)
        ASSERT_EQ(sizes[i], std::count(want.begin(), want.end(), want[i])) << "size of particle " << i;
    }
  }
}

TEST(ParticleClusters, CountsOfAKnownGraph) {
  // 0-1-2 touching, 3-4 cohesive only, 5 alone, 6-7 touching.
  Graph g;
  g.n = 8;
  g.id = {50, 40, 30, 20, 10, 5, 70, 60};
  g.first = {0, 1, 3, 6};
  g.second = {1, 2, 4, 7};
  g.touching = {1, 1, 0, 1};
  g.cohesive = {0, 0, 1, 0};
  EXPECT_EQ(device_labels(g, ClusterBond::contact), (std::vector<long long>{30, 30, 30, 20, 10, 5, 60, 60}));
  EXPECT_EQ(device_labels(g, ClusterBond::cohesion), (std::vector<long long>{30, 30, 30, 10, 10, 5, 60, 60}));
  PairState<TestMemSpace> pairs;
  pairs.num_pairs = 4;
  pairs.first = device_ints(g.first, "first");
  pairs.second = device_ints(g.second, "second");
  pairs.touching = device_ints(g.touching, "touching");
  pairs.cohesive = device_ints(g.cohesive, "cohesive");
  const auto id = device_ids(g.id);
  const ClusterCounts contact = count_clusters<TestExecSpace>(find_clusters<TestExecSpace>(pairs, id, ClusterBond::contact), id);
  const ClusterCounts bond = count_clusters<TestExecSpace>(find_clusters<TestExecSpace>(pairs, id, ClusterBond::cohesion), id);
  EXPECT_EQ(contact.clusters, 2);
  EXPECT_EQ(contact.clustered, 5);
  EXPECT_EQ(contact.largest, 3);
  EXPECT_DOUBLE_EQ(contact.mean_size(), 2.5);
  EXPECT_EQ(bond.clusters, 3);
  EXPECT_EQ(bond.clustered, 7);
  EXPECT_DOUBLE_EQ(bond.clustered_fraction(), 7.0 / 8);
}

TEST(ParticleClusters, LabelsFollowTheParticlesUnderReordering) {
  const Graph g = random_graph(600, 700, 42);
  const std::vector<long long> before = device_labels(g, ClusterBond::cohesion);
  // Move particle k to index to[k]; a pair keeps first < second.
  std::vector<int> to(g.n);
  std::iota(to.begin(), to.end(), 0);
  std::shuffle(to.begin(), to.end(), std::mt19937(7));
  Graph h;
  h.n = g.n;
  h.id.resize(g.n);
  for (int k = 0; k < g.n; ++k) h.id[to[k]] = g.id[k];
  std::vector<std::tuple<int, int, int, int>> list;
  for (std::size_t p = 0; p < g.first.size(); ++p) {
    const int a = to[g.first[p]], b = to[g.second[p]];
    list.emplace_back(std::min(a, b), std::max(a, b), g.touching[p], g.cohesive[p]);
  }
  std::sort(list.begin(), list.end());
  for (const auto& [a, b, t, c] : list) {
    h.first.push_back(a);
    h.second.push_back(b);
    h.touching.push_back(t);
    h.cohesive.push_back(c);
  }
  const std::vector<long long> after = device_labels(h, ClusterBond::cohesion);
  for (int k = 0; k < g.n; ++k) ASSERT_EQ(after[to[k]], before[k]) << "particle id " << g.id[k];
}

// ---- cluster shapes ----

ClusterShapeInput spheres(const std::vector<Vec3>& centres, double radius, Box box = {}) {
  ClusterShapeInput in;
  in.box = box;
  for (const Vec3& c : centres) {
    in.label.push_back(1);
    in.position.insert(in.position.end(), {c.x, c.y, c.z});
    in.quaternion.insert(in.quaternion.end(), {1, 0, 0, 0});
    in.semi_axes.insert(in.semi_axes.end(), {radius, radius, radius});
    in.coordination.push_back(1);
    in.cohesive_neighbours.push_back(0);
  }
  return in;
}

TEST(ClusterShapes, StraightRowsOfSpheresAreChainsOfTheirLength) {
  const double d = 50e-6;
  for (int members : {2, 3, 5, 8}) {
    std::vector<Vec3> row;
    // Along a tilted axis, so the long axis is no coordinate axis.
    const Vec3 u = Vec3{1, 0, 2} / std::sqrt(5.0);
    for (int k = 0; k < members; ++k) row.push_back(Vec3{1e-3, 1e-3, 1e-3} + (k * d) * u);
    const auto shapes = cluster_shapes(spheres(row, 0.5 * d));
    ASSERT_EQ(shapes.size(), 1u);
    const ClusterShape& s = shapes[0];
    EXPECT_EQ(s.members, members);
    EXPECT_NEAR(s.elongation, std::sqrt((5.0 * members * members - 2) / 3), 1e-9);
    EXPECT_NEAR(s.length, members * d, 1e-12);
    EXPECT_NEAR(std::abs(dot(s.axis, u)), 1.0, 1e-12);
    EXPECT_EQ(s.chain, members >= 3) << members << " in a row";
  }
}

TEST(ClusterShapes, CompactClustersAreNoChains) {
  const double d = 50e-6, r = 0.5 * d;
  // A regular tetrahedron of touching spheres: isotropic, elongation 1.
  const std::vector<Vec3> tetra = {{0, 0, 0}, {d, 0, 0}, {0.5 * d, std::sqrt(3.0) / 2 * d, 0},
                                   {0.5 * d, std::sqrt(3.0) / 6 * d, std::sqrt(2.0 / 3) * d}};
  const auto t = cluster_shapes(spheres(tetra, r));
  ASSERT_EQ(t.size(), 1u);
  EXPECT_NEAR(t[0].elongation, 1.0, 1e-9);
  EXPECT_FALSE(t[0].chain);
  // A 3 x 3 square sheet: two equal long axes, elongation 1 as well.
  std::vector<Vec3> sheet;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) sheet.push_back({a * d, 0, b * d});
  EXPECT_NEAR(cluster_shapes(spheres(sheet, r))[0].elongation, 1.0, 1e-9);
}

TEST(ClusterShapes, ARowAcrossThePeriodicBoundaryIsUnwrapped) {
  const double d = 50e-6;
  Box box = fluidize::testing::open_box({0, 0, 0}, {40 * d, 10 * d, 40 * d}, true);
  std::vector<Vec3> row;
  for (int k = 0; k < 4; ++k) row.push_back({20 * d, std::fmod((8.5 + k) * d, 10 * d), 20 * d});
  const auto s = cluster_shapes(spheres(row, 0.5 * d, box));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0].length, 4 * d, 1e-12);
  EXPECT_NEAR(s[0].elongation, std::sqrt((5.0 * 16 - 2) / 3), 1e-9);
}

TEST(ClusterShapes, AProlateAloneInAPairCountsItsOwnExtent) {
  // Two prolates (a = b = r, c = 2.5 r) end to end along z: the length is the sum of their axes.
  const double r = 20e-6, c = 2.5 * r;
  ClusterShapeInput in = spheres({{0, 0, 0}, {0, 0, 2 * c}}, r);
  in.semi_axes = {r, r, c, r, r, c};
  in.coordination = {0, 0};
  in.cohesive_neighbours = {1, 1};
  const auto s = cluster_shapes(in);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0].length, 4 * c, 1e-12);
  EXPECT_EQ(s[0].cohesion_only_members, 2);
  // l1 = c^2 + c^2/5, l2 = r^2/5
  EXPECT_NEAR(s[0].elongation, std::sqrt((c * c + c * c / 5) / (r * r / 5)), 1e-9);
}

// ---- forces taken apart ----

using Solver = DemSolver<TestExecSpace>;
constexpr double d = 25e-6, R = 0.5 * d;

DemParameters cohesive_box(double hamaker) {
  DemParameters p;
  p.box = fluidize::testing::open_box({0, 0, 0}, {40 * d, 40 * d, 40 * d});
  p.gravity = {0, 0, 0};
  p.dt = 1e-9;
  p.skin = 0.1 * d;
  p.vdw.hamaker = hamaker;
  p.vdw.h_min = 1e-9;
  p.vdw.h_max = 200e-9;
  return p;
}

// Seed eq. 5 for two equal spheres, with the upper cut-off's shift: (A/12) R/h^2 (R/(R + h/2))^6.
double sphere_pair_vdw(const VanDerWaals& w, double h) {
  auto unshifted = [&](double x) {
    const double he = std::max(x, w.h_min);
    return w.hamaker / 12 * R / (he * he) * std::pow(R / (R + 0.5 * he), 6);
  };
  return unshifted(h) - unshifted(w.h_max);
}

struct Parts {
  std::vector<Vec3> contact, cohesion, total;
  std::vector<int> held;
};

Parts parts_of(const Solver& solver) {
  const auto p = particle_force_parts(solver);
  auto contact = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.contact);
  auto cohesion = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.cohesion);
  auto held = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.cohesive_neighbours);
  auto f = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.particles().force);
  Parts out;
  for (const int i : fluidize::testing::index_of_placed(solver.particles())) {
    out.contact.push_back(load3(contact, i));
    out.cohesion.push_back(load3(cohesion, i));
    out.total.push_back(load3(f, i));
    out.held.push_back(held(i));
  }
  return out;
}

TEST(ParticleForceParts, ASeparatedPairIsHeldByVanDerWaalsAlone) {
  const DemParameters p = cohesive_box(2.1e-21);
  const Shape s = make_spheroid(d, 1.0, 1349.5);
  const double gap = 20e-9;
  Solver solver(p, {s},
                fluidize::testing::make_particles({{0, {20 * d, 20 * d, 20 * d}, Quat{}, {}, {}},
                                                   {0, {20 * d + d + gap, 20 * d, 20 * d}, Quat{}, {}, {}}}));
  solver.initialize();
  const Parts got = parts_of(solver);
  const double f = sphere_pair_vdw(p.vdw, gap);
  EXPECT_NEAR(got.cohesion[0].x, f, 1e-9 * f) << "pulled towards the other";
  EXPECT_NEAR(got.cohesion[1].x, -f, 1e-9 * f);
  EXPECT_EQ(norm(got.contact[0]), 0.0);
  EXPECT_EQ(got.held, (std::vector<int>{1, 1}));
}

TEST(ParticleForceParts, ATouchingPairSplitsIntoHertzAndVanDerWaalsAtContact) {
  const DemParameters p = cohesive_box(2.1e-21);
  const Shape s = make_spheroid(d, 1.0, 1349.5);
  const double overlap = 1e-3 * d;
  Solver solver(p, {s},
                fluidize::testing::make_particles({{0, {20 * d, 20 * d, 20 * d}, Quat{}, {}, {}},
                                                   {0, {20 * d + d - overlap, 20 * d, 20 * d}, Quat{}, {}, {}}}));
  solver.initialize();
  const Parts got = parts_of(solver);
  // Hertz at rest: (4/3) E* sqrt(R* delta) delta with R* = R/2, repulsive.
  const double hertz = 4.0 / 3.0 * p.material.effective_modulus() * std::sqrt(0.5 * R * overlap) * overlap;
  EXPECT_NEAR(got.contact[0].x, -hertz, 1e-9 * hertz);
  EXPECT_NEAR(got.contact[1].x, hertz, 1e-9 * hertz);
  const double f = sphere_pair_vdw(p.vdw, 0.0);  // a touching pair: the force at h_min
  EXPECT_NEAR(got.cohesion[0].x, f, 1e-6 * f);
  EXPECT_EQ(got.held, (std::vector<int>{0, 0})) << "touching, so not held by cohesion alone";
  for (int k = 0; k < 2; ++k) EXPECT_LE(norm(got.contact[k] + got.cohesion[k] - got.total[k]), 1e-12 * hertz);
}

// A touching pair thrown apart: once beyond h_max nothing of its contact or its cohesion stays
// in the force parts, also when one step takes it from contact to beyond h_max (a short h_max and
// a long step, as for coarse particles: h_max = 2 h_min at 1 mm).
TEST(ParticleForceParts, APairThatPartsBeyondTheCutoffKeepsNoForce) {
  DemParameters p = cohesive_box(2.1e-21);
  p.vdw.h_max = 1.5e-9;
  p.dt = 2e-8;  // 0.1 m/s apart: 2 nm a step
  const Shape s = make_spheroid(d, 1.0, 1349.5);
  const double overlap = 1e-5 * d;
  Solver solver(p, {s},
                fluidize::testing::make_particles({{0, {20 * d, 20 * d, 20 * d}, Quat{}, {-0.05, 0, 0}, {}},
                                                   {0, {20 * d + d - overlap, 20 * d, 20 * d}, Quat{}, {0.05, 0, 0}, {}}}));
  solver.initialize();
  EXPECT_GT(norm(parts_of(solver).cohesion[0]), 0.0) << "touching: attracted at h_min";
  for (int k = 0; k < 250; ++k) solver.step();  // 0.1 m/s apart for 5 us: 0.5 um, beyond h_max
  const auto end = fluidize::testing::read_back(solver.particles());
  ASSERT_GT(norm(end.position[1] - end.position[0]) - d, 2 * p.vdw.h_max);
  ASSERT_EQ(solver.num_candidate_pairs(), 1) << "still a candidate, so the kernel evaluates it apart";
  const Parts got = parts_of(solver);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(norm(got.cohesion[k]), 0.0) << "particle " << k;
    EXPECT_EQ(norm(got.contact[k]), 0.0) << "particle " << k;
    EXPECT_EQ(got.held[k], 0);
  }
}

TEST(ParticleForceParts, TheFloorsAttractionIsCohesionNotContact) {
  DemParameters p = cohesive_box(2.1e-21);
  p.gravity = {0, 0, -9.81};
  const Shape s = make_spheroid(d, 1.0, 1349.5);
  const double gap = 30e-9;
  Solver solver(p, {s}, fluidize::testing::make_particles({{0, {20 * d, 20 * d, R + gap}, Quat{}, {}, {}}}));
  solver.initialize();
  const Parts got = parts_of(solver);
  const double wall = p.vdw.wall_force_magnitude(gap, R, s.semi_axes);
  ASSERT_GT(wall, 0);
  EXPECT_NEAR(got.cohesion[0].z, -wall, 1e-12 * wall);
  EXPECT_LE(norm(got.contact[0]), 1e-9 * wall) << "no contact: all of f - m g is the wall's attraction";
  EXPECT_EQ(got.held[0], 0) << "walls are not neighbours";
}

}  // namespace
