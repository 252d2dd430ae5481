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
// is the same on any thread count and backend.
template <class ExecSpace, class PositionView>
Kokkos::View<int*, typename ExecSpace::memory_space> order_by_cell(const PositionView& position, const CellGrid& grid) {
  using IntView = Kokkos::View<int*, typename ExecSpace::memory_space>;
  const int n = static_cast<int>(position.extent(0));
  IntView offsets, old_index;
  csr::bin_by_key<ExecSpace>(
      n, grid.num_cells(), KOKKOS_LAMBDA(const int i) { return grid.cell_of(load3(position, i)); }, offsets,
      old_index);
  return old_index;
}

namespace particle_order_detail {
// Row k of `to` <- row old_index(k) of `from`. A functor: nvcc allows no if-constexpr in which an
// extended lambda would first capture a variable.
template <class View, class IndexView>
struct RowGather {
  View to;
  View from;
  IndexView old_index;
  KOKKOS_INLINE_FUNCTION void operator()(const int k) const {
    const int src = old_index(k);
    if constexpr (View::rank == 1) {
      to(k) = from(src);
    } else if constexpr (View::rank == 2) {
      for (int a = 0; a < static_cast<int>(to.extent(1)); ++a) to(k, a) = from(src, a);
    } else {
      for (int a = 0; a < static_cast<int>(to.extent(1)); ++a)
        for (int b = 0; b < static_cast<int>(to.extent(2)); ++b) to(k, a, b) = from(src, a, b);
    }
  }
};
}  // namespace particle_order_detail

// Applies the order to one per-particle array in place: row k becomes old row old_index(k). In
// place (through a copy) so that views other objects hold stay valid.
template <class ExecSpace, class View, class IndexView>
void reorder_rows(const View& v, const IndexView& old_index) {
  static_assert(View::rank >= 1 && View::rank <= 3, "reorder_rows: per-particle arrays have rank 1 to 3");
  View old_rows(Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(v.label()) + ".before_reorder"),
                v.layout());
  Kokkos::deep_copy(old_rows, v);
  Kokkos::parallel_for("fluidize::reorder_rows", Kokkos::RangePolicy<ExecSpace>(0, static_cast<int>(v.extent(0))),
                       particle_order_detail::RowGather<View, IndexView>{v, old_rows, old_index});
}

}  // namespace fluidize
