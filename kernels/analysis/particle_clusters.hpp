#pragma once
// Clusters of particles: the connected components of the graph whose edges are the pairs that
// touch (ClusterBond::contact) or that touch or are held by van der Waals force within h_max
// (ClusterBond::cohesion). Found on the device by hooking roots to smaller roots and pointer
// jumping; a component's root is then its smallest index, whatever the order the threads ran
// in, and its label the smallest particle id in it, so labels do not depend on the thread count,
// the backend or the particles' order in memory. Integer atomics only (a minimum), and no
// floating point: the same labels bit for bit.
#include <Kokkos_Core.hpp>
#include <climits>
#include <utility>

#include "kernels/pair_record.hpp"
#include "kernels/parallel/deterministic_sum.hpp"

namespace fluidize {

enum class ClusterBond { contact, cohesion };

template <class MemorySpace>
struct ParticleClusters {
  Kokkos::View<long long*, MemorySpace> label;  // the smallest id in the particle's cluster
  Kokkos::View<int*, MemorySpace> size;         // members of the particle's cluster (1: alone)
};

// What timeseries.csv reports of one clustering: clusters of two or more particles.
struct ClusterCounts {
  int clusters = 0;   // with two or more members
  int clustered = 0;  // particles in them
  int largest = 0;    // members of the largest cluster (1 when none has two)
  int particles = 0;
  double mean_size() const { return clusters ? double(clustered) / clusters : 0.0; }
  double clustered_fraction() const { return particles ? double(clustered) / particles : 0.0; }
};

namespace cluster_detail {

template <class ExecSpace>
using IntView = Kokkos::View<int*, typename ExecSpace::memory_space>;

// parent(i) <- its root, by repeated pointer jumping (parents only ever point to smaller
// indices, so no cycle); `next` is scratch of the same size.
template <class ExecSpace>
void compress(IntView<ExecSpace>& parent, IntView<ExecSpace>& next, int n) {
  for (;;) {
    int moved = 0;
    const auto from = parent;
    const auto to = next;
    Kokkos::parallel_reduce(
        "clusters::compress", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(const int i, int& m) {
          const int up = from(i), top = from(up);
          to(i) = top;
          m += top != up ? 1 : 0;
        },
        moved);
    std::swap(parent, next);
    if (moved == 0) return;
  }
}

}  // namespace cluster_detail

// The roots (smallest index of each component) per particle.
template <class ExecSpace>
Kokkos::View<int*, typename ExecSpace::memory_space> cluster_roots(
    const PairState<typename ExecSpace::memory_space>& pairs, int n, ClusterBond bond) {
  using IntView = cluster_detail::IntView<ExecSpace>;
  IntView parent(Kokkos::view_alloc(Kokkos::WithoutInitializing, "clusters.parent"), n);
  IntView next(Kokkos::view_alloc(Kokkos::WithoutInitializing, "clusters.next"), n);
  Kokkos::parallel_for(
      "clusters::init", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(const int i) { parent(i) = i; });
  const auto first = pairs.first, second = pairs.second, touching = pairs.touching, cohesive = pairs.cohesive;
  const bool with_cohesion = bond == ClusterBond::cohesion;
  for (;;) {
    cluster_detail::compress<ExecSpace>(parent, next, n);
    // Hook each root that a bonded pair joins to another root onto the smaller one; parent is
    // read only here, the hooks go to a copy, so a pass sees one consistent forest.
    Kokkos::deep_copy(next, parent);
    const auto roots = parent;
    const auto hooked = next;
    int hooks = 0;
    Kokkos::parallel_reduce(
        "clusters::hook", Kokkos::RangePolicy<ExecSpace>(0, pairs.num_pairs),
        KOKKOS_LAMBDA(const int p, int& h) {
          if (touching(p) == 0 && !(with_cohesion && cohesive(p) != 0)) return;
          const int a = roots(first(p)), b = roots(second(p));
          if (a == b) return;
          Kokkos::atomic_fetch_min(&hooked(a > b ? a : b), a > b ? b : a);
          ++h;
        },
        hooks);
    if (hooks == 0) return parent;
    std::swap(parent, next);
  }
}

// Each particle's cluster label (the smallest id among its members) and size.
template <class ExecSpace>
ParticleClusters<typename ExecSpace::memory_space> find_clusters(
    const PairState<typename ExecSpace::memory_space>& pairs,
    const Kokkos::View<const long long*, typename ExecSpace::memory_space>& id, ClusterBond bond) {
  using memory_space = typename ExecSpace::memory_space;
  const int n = static_cast<int>(id.extent(0));
  const auto root = cluster_roots<ExecSpace>(pairs, n, bond);
  Kokkos::View<long long*, memory_space> smallest_id(Kokkos::view_alloc(Kokkos::WithoutInitializing, "clusters.id"), n);
  Kokkos::View<int*, memory_space> members("clusters.members", n);
  Kokkos::parallel_for(
      "clusters::init_labels", Kokkos::RangePolicy<ExecSpace>(0, n),
      KOKKOS_LAMBDA(const int i) { smallest_id(i) = LLONG_MAX; });
  Kokkos::parallel_for(
      "clusters::tally", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(const int i) {
        Kokkos::atomic_fetch_min(&smallest_id(root(i)), id(i));
        Kokkos::atomic_fetch_add(&members(root(i)), 1);
      });
  ParticleClusters<memory_space> out{Kokkos::View<long long*, memory_space>("clusters.label", n),
                                     Kokkos::View<int*, memory_space>("clusters.size", n)};
  const auto label = out.label;
  const auto size = out.size;
  Kokkos::parallel_for(
      "clusters::label", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(const int i) {
        label(i) = smallest_id(root(i));
        size(i) = members(root(i));
      });
  return out;
}

namespace cluster_detail {
struct CountTally {
  int clusters = 0, clustered = 0, largest = 0;
  KOKKOS_INLINE_FUNCTION void add(const CountTally& o) {
    clusters += o.clusters;
    clustered += o.clustered;
    largest = o.largest > largest ? o.largest : largest;
  }
};
}  // namespace cluster_detail

// Clusters of two or more, their members and the largest, reduced on the device (integers).
template <class ExecSpace>
ClusterCounts count_clusters(const ParticleClusters<typename ExecSpace::memory_space>& c,
                             const Kokkos::View<const long long*, typename ExecSpace::memory_space>& id) {
  const int n = static_cast<int>(c.size.extent(0));
  const auto label = c.label;
  const auto size = c.size;
  const auto t = deterministic_reduce<ExecSpace, cluster_detail::CountTally>(
      "clusters::count", n, KOKKOS_LAMBDA(const int i) {
        cluster_detail::CountTally one;
        if (size(i) >= 2) {
          one.clustered = 1;
          one.clusters = label(i) == id(i) ? 1 : 0;  // one member per cluster holds its label
          one.largest = size(i);
        }
        return one;
      });
  ClusterCounts out;
  out.clusters = t.clusters;
  out.clustered = t.clustered;
  out.largest = n > 0 ? (t.largest > 1 ? t.largest : 1) : 0;
  out.particles = n;
  return out;
}

}  // namespace fluidize
