#pragma once
// Spatial order of the particles in memory. Insertion order is random in space, so the two
// particles of a pair, and the pairs one thread computes, were scattered over the whole arrays:
// every pair missed the cache, and on two threads half of them read lines the other core had just
// written. Relabelling the particles cell by cell at each list build keeps neighbours nearby in
// memory (BENCHMARKS.md: +30 % for spheres on two threads).
#include <Kokkos_Core.hpp>
#include <string>

#include "core/vec3.hpp"
#include "kernels/neighbor_list.hpp"
#include "kernels/parallel/csr_sort.hpp"

namespace fluidize {

// The new order as a map new index -> old index: particles grouped by the cell of `grid` their
// centre lies in (cells in CellGrid::index order), ascending old index within a cell, so the order
// is the same on any thread count and backend. The map is buffers.members, valid until the next
// sort with the same buffers.
template <class ExecSpace, class PositionView, class IntView>
IntView order_by_cell(const PositionView& position, const CellGrid& grid, csr::BinBuffers<IntView>& buffers) {
  const int n = static_cast<int>(position.extent(0));
  csr::bin_by_key<ExecSpace>(
      n, grid.num_cells(), KOKKOS_LAMBDA(const int i) { return grid.cell_of(load3(position, i)); }, buffers);
  return buffers.members;
}

namespace particle_order_detail {
// Row k of `into` <- row src of `from`, any rank from 1 to 3. A function, not a lambda: nvcc
// allows no if-constexpr in which an extended lambda would first capture a variable.
template <class View>
KOKKOS_INLINE_FUNCTION void copy_row(const View& into, const int k, const View& from, const int src) {
  static_assert(View::rank >= 1 && View::rank <= 3, "per-particle arrays have rank 1 to 3");
  if constexpr (View::rank == 1) {
    into(k) = from(src);
  } else if constexpr (View::rank == 2) {
    for (int a = 0; a < static_cast<int>(into.extent(1)); ++a) into(k, a) = from(src, a);
  } else {
    for (int a = 0; a < static_cast<int>(into.extent(1)); ++a)
      for (int b = 0; b < static_cast<int>(into.extent(2)); ++b) into(k, a, b) = from(src, a, b);
  }
}
}  // namespace particle_order_detail

// Several per-particle arrays reordered together, each with a saved copy kept between reorders:
// one kernel saves every row of every array, one gathers them back in the new order, and
// nothing is allocated after the first. A recursive list of (array, saved copy): device code has
// no std::tuple.
template <class... Views>
struct RowSet;

template <>
struct RowSet<> {
  KOKKOS_INLINE_FUNCTION void save(int) const {}
  KOKKOS_INLINE_FUNCTION void gather(int, int) const {}
};

template <class V, class... Rest>
struct RowSet<V, Rest...> {
  V field;
  V saved;
  RowSet<Rest...> rest;
  KOKKOS_INLINE_FUNCTION void save(const int i) const {
    particle_order_detail::copy_row(saved, i, field, i);
    rest.save(i);
  }
  KOKKOS_INLINE_FUNCTION void gather(const int k, const int src) const {
    particle_order_detail::copy_row(field, k, saved, src);
    rest.gather(k, src);
  }
};

inline RowSet<> make_row_set() { return {}; }

// The saved copies are allocated here, once, the size of each array.
template <class V, class... Rest>
RowSet<V, Rest...> make_row_set(const V& field, const Rest&... rest) {
  return {field, V(Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(field.label()) + ".saved"), field.layout()),
          make_row_set(rest...)};
}

namespace particle_order_detail {
template <class Rows>
struct SaveRows {
  Rows rows;
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const { rows.save(i); }
};
template <class Rows, class IndexView>
struct GatherRows {
  Rows rows;
  IndexView old_index;
  KOKKOS_INLINE_FUNCTION void operator()(const int k) const { rows.gather(k, old_index(k)); }
};
}  // namespace particle_order_detail

// Row k of every array of `rows` becomes its old row old_index(k), in place (views other objects
// hold stay valid).
template <class ExecSpace, class Rows, class IndexView>
void reorder_row_set(const Rows& rows, const IndexView& old_index) {
  const int n = static_cast<int>(old_index.extent(0));
  Kokkos::parallel_for("fluidize::save_rows", Kokkos::RangePolicy<ExecSpace>(0, n),
                       particle_order_detail::SaveRows<Rows>{rows});
  Kokkos::parallel_for("fluidize::gather_rows", Kokkos::RangePolicy<ExecSpace>(0, n),
                       particle_order_detail::GatherRows<Rows, IndexView>{rows, old_index});
}

}  // namespace fluidize
