#include "kernels/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <stdexcept>

#include "core/backends.hpp"
#include "kernels/laws/separation_bound.hpp"
#include "kernels/parallel/csr_sort.hpp"

namespace fluidize {

CellGrid make_cell_grid(const Box& box, double min_width, int num_particles) {
  // The margin keeps rounding in the cell index from putting two points that are closer than
  // the cutoff two cells apart (relative rounding of (x - lo) / w is ~1e-16 times the cell count).
  constexpr double margin = 1e-9;
  const double max_cells = 32.0 * num_particles + 4096.0;
  const Vec3 length = box.hi - box.lo;
  double w = min_width * (1 + margin);
  if (!(w > 0) || !std::isfinite(w)) w = std::max({length.x, length.y, length.z, 1.0});
  CellGrid grid;
  grid.lo = box.lo;
  grid.periodic_y = box.periodic_y;
  for (;;) {
    int cells[3];
    double total = 1;
    for (int k = 0; k < 3; ++k) {
      const double l = length[k];
      double n = l > 0 ? std::floor(l / w) : 1.0;
      n = std::min(std::max(n, 1.0), 1e9);
      while (n > 1 && l / n < w) n -= 1;
      cells[k] = static_cast<int>(n);
      grid.width[k] = l > 0 ? l / n : w;
      total *= n;
    }
    grid.nx = cells[0];
    grid.ny = cells[1];
    grid.nz = cells[2];
    if (total <= max_cells) return grid;
    w *= 1.25;  // wider cells: fewer of them, same pairs
  }
}

namespace neighbor_detail {

using csr::exclusive_scan_in_place;
using csr::insertion_sort;
using csr::sort_rows;

// The largest value_of(i) over the particles, +infinity if any of them is not finite (0 for none):
// the broad phase's checks must see a NaN rather than skip it.
template <class ExecSpace, class ValueOf>
double largest_or_infinite(const char* label, int n, const ValueOf& value_of) {
  if (n == 0) return 0;
  const double invalid = std::numeric_limits<double>::infinity();
  double result = 0;
  Kokkos::parallel_reduce(
      label, Kokkos::RangePolicy<ExecSpace>(0, n),
      KOKKOS_LAMBDA(const int i, double& m) {
        const double d = value_of(i);
        const double v = kx::isfinite(d) ? d : invalid;
        if (v > m) m = v;
      },
      Kokkos::Max<double>(result));
  return result;
}

// Largest radius; a negative or non-finite radius turns the result into +infinity.
template <class ExecSpace, class RadiusView>
double max_radius(const RadiusView& radius) {
  const double invalid = std::numeric_limits<double>::infinity();
  return largest_or_infinite<ExecSpace>(
      "fluidize::neighbor_max_radius", static_cast<int>(radius.extent(0)), KOKKOS_LAMBDA(const int i) {
        const double r = radius(i);
        return r >= 0 ? r : invalid;
      });
}

// The partners j > i of particle i found through the cell grid; writes them to `out` (up to
// `capacity` of them) when it is not null and returns how many there are.
template <class PositionView, class RadiusView, class IntView, class Shapes>
struct PartnerSearch {
  PositionView position;
  RadiusView radius;
  IntView cell_offsets;
  IntView cell_particles;
  CellGrid grid;
  Box box;
  double skin;
  Shapes shapes;
  bool prune;  // shapes given: the separating-axis test as well

  // |r| (|r| - h_i - h_j) <= (skin + reach) |r|, kept multiplied by |r| as in the pair kernel; a
  // pair at r = 0 is kept.
  KOKKOS_INLINE_FUNCTION bool axis_gap_within_skin(int i, int j, Vec3 r, double r2) const {
    const double scaled_gap = r2 - kx::sqrt(stored_quadratic_form(shapes.support, i, r)) -
                              kx::sqrt(stored_quadratic_form(shapes.support, j, r));
    return scaled_gap <= (skin + shapes.reach) * kx::sqrt(r2);
  }

  KOKKOS_INLINE_FUNCTION int partners(int i, int* out, int capacity) const {
    const Vec3 p_i = load3(position, i);
    const double ri = radius(i);
    int ix, iy, iz;
    grid.cell_coords(p_i, ix, iy, iz);
    int cx[3], cy[3], cz[3];
    const int nx = CellGrid::adjacent(ix, grid.nx, false, cx);
    const int ny = CellGrid::adjacent(iy, grid.ny, grid.periodic_y, cy);
    const int nz = CellGrid::adjacent(iz, grid.nz, false, cz);
    int count = 0;
    for (int a = 0; a < nz; ++a)
      for (int b = 0; b < ny; ++b)
        for (int c = 0; c < nx; ++c) {
          const int cell = grid.index(cx[c], cy[b], cz[a]);
          // Cell members ascend: walk down from the top and stop at the first j <= i.
          for (int k = cell_offsets(cell + 1) - 1; k >= cell_offsets(cell); --k) {
            const int j = cell_particles(k);
            if (j <= i) break;
            const double cutoff = ri + radius(j) + skin;
            const Vec3 r = box.displacement(p_i, load3(position, j));
            const double r2 = norm2(r);
            if (r2 < cutoff * cutoff && (!prune || axis_gap_within_skin(i, j, r, r2))) {
              if (out != nullptr && count < capacity) out[count] = j;
              ++count;
            }
          }
        }
    return count;
  }
};

// Each pair's separation_lower_bound at the build.
template <class ExecSpace, class PositionView, class IntView, class Support>
Kokkos::View<double*, typename ExecSpace::memory_space> gap_bounds(const PositionView& position, const IntView& first,
                                                                  const IntView& second, const Support& support,
                                                                  const Box& box) {
  Kokkos::View<double*, typename ExecSpace::memory_space> bound(
      Kokkos::ViewAllocateWithoutInitializing("fluidize::pair_gap_bound"), first.extent(0));
  const double coincident = -std::numeric_limits<double>::infinity();
  Kokkos::parallel_for(
      "fluidize::neighbor_gap_bounds", Kokkos::RangePolicy<ExecSpace>(0, static_cast<int>(first.extent(0))),
      KOKKOS_LAMBDA(const int p) {
        const int i = first(p), j = second(p);
        const Vec3 r = box.displacement(load3(position, i), load3(position, j));
        bound(p) = separation_lower_bound(r, load_symmetric(support, i), load_symmetric(support, j), coincident);
      });
  return bound;
}

// The half list: partners counted per particle, scanned into offsets, then filled and sorted.
template <class ExecSpace, class Search, class IntView>
int build_pairs(const Search& search, int n, IntView& offsets, IntView& first, IntView& second) {
  using Policy = Kokkos::RangePolicy<ExecSpace>;
  offsets = IntView("fluidize::pair_offsets", n + 1);
  const IntView row_offsets = offsets;
  Kokkos::parallel_for(
      "fluidize::neighbor_count_pairs", Policy(0, n),
      KOKKOS_LAMBDA(const int i) { row_offsets(i) = search.partners(i, nullptr, 0); });
  const int num_pairs = exclusive_scan_in_place<ExecSpace>(row_offsets);
  first = IntView(Kokkos::ViewAllocateWithoutInitializing("fluidize::pair_first"), num_pairs);
  second = IntView(Kokkos::ViewAllocateWithoutInitializing("fluidize::pair_second"), num_pairs);
  const IntView pair_first = first;
  const IntView pair_second = second;
  int mismatched_rows = 0;
  Kokkos::parallel_reduce(
      "fluidize::neighbor_fill_pairs", Policy(0, n),
      KOKKOS_LAMBDA(const int i, int& mismatches) {
        const int begin = row_offsets(i);
        const int size = row_offsets(i + 1) - begin;
        // The same search as the count; a differing count (never expected) must not go unseen.
        if (search.partners(i, pair_second.data() + begin, size) != size) ++mismatches;
        for (int k = begin; k < begin + size; ++k) pair_first(k) = i;
        insertion_sort(pair_second.data() + begin, size);
      },
      mismatched_rows);
  if (mismatched_rows != 0)
    throw std::logic_error("NeighborList: the pair fill disagreed with the pair count in " +
                           std::to_string(mismatched_rows) + " rows");
  return num_pairs;
}

// The transpose: pairs counted per second member, scanned, filled with atomic cursors and
// sorted per row, so each row lists its pair indices in ascending order.
template <class ExecSpace, class IntView>
void build_transpose(const IntView& second, int n, IntView& reverse_offsets, IntView& reverse_pair) {
  using Policy = Kokkos::RangePolicy<ExecSpace>;
  const int num_pairs = static_cast<int>(second.extent(0));
  reverse_offsets = IntView("fluidize::reverse_offsets", n + 1);
  reverse_pair = IntView(Kokkos::ViewAllocateWithoutInitializing("fluidize::reverse_pair"), num_pairs);
  IntView cursor("fluidize::reverse_cursor", n);
  const IntView offsets = reverse_offsets;
  const IntView pairs = reverse_pair;
  Kokkos::parallel_for(
      "fluidize::neighbor_count_reverse", Policy(0, num_pairs),
      KOKKOS_LAMBDA(const int p) { Kokkos::atomic_add(&offsets(second(p)), 1); });
  exclusive_scan_in_place<ExecSpace>(offsets);
  Kokkos::parallel_for(
      "fluidize::neighbor_fill_reverse", Policy(0, num_pairs), KOKKOS_LAMBDA(const int p) {
        const int j = second(p);
        pairs(offsets(j) + Kokkos::atomic_fetch_add(&cursor(j), 1)) = p;
      });
  sort_rows<ExecSpace>(offsets, pairs);
}

// Each particle's |dx| + R 2 sin(theta/2) since the reference (a move and the farthest a turn
// moves a surface point), into sweep; returns the largest, a non-finite one counting as infinite.
template <class ExecSpace, class PositionView, class ReferenceView, class OrientationView,
          class ReferenceOrientationView, class RadiusView, class SweepView>
double max_sweep(const PositionView& position, const ReferenceView& reference, const OrientationView& orientation,
                 const ReferenceOrientationView& reference_orientation, const RadiusView& sweep_radius,
                 const Box& box, const SweepView& sweep) {
  return largest_or_infinite<ExecSpace>(
      "fluidize::neighbor_max_sweep", static_cast<int>(position.extent(0)), KOKKOS_LAMBDA(const int i) {
        const double move = kx::sqrt(norm2(box.displacement(load3(reference, i), load3(position, i))));
        double c = 0;  // q_build . q = cos(theta/2) (up to sign)
        for (int k = 0; k < 4; ++k) c += reference_orientation(i, k) * orientation(i, k);
        const double sin_half = kx::sqrt(max_with(0.0, 1 - c * c));
        sweep(i) = move + 2 * sweep_radius(i) * sin_half;
        return sweep(i);
      });
}

// Largest squared displacement (minimum image) since the reference; non-finite counts as infinite.
template <class ExecSpace, class PositionView, class ReferenceView>
double max_displacement_squared(const PositionView& position, const ReferenceView& reference, const Box& box) {
  return largest_or_infinite<ExecSpace>(
      "fluidize::neighbor_max_displacement", static_cast<int>(position.extent(0)), KOKKOS_LAMBDA(const int i) {
        return norm2(box.displacement(load3(reference, i), load3(position, i)));
      });
}

}  // namespace neighbor_detail

template <class ExecSpace>
void NeighborList<ExecSpace>::build(PositionView position, RadiusView radius, const Box& box, double skin,
                                    const CandidateShapes<memory_space>& shapes) {
  using IntView = Kokkos::View<int*, memory_space>;
  const int n = static_cast<int>(position.extent(0));
  if (radius.extent(0) != position.extent(0)) {
    std::ostringstream msg;
    msg << "NeighborList::build: " << position.extent(0) << " positions but " << radius.extent(0) << " radii";
    throw std::invalid_argument(msg.str());
  }
  if (!(skin >= 0) || !std::isfinite(skin)) {
    std::ostringstream msg;
    msg << "NeighborList::build: skin must be finite and >= 0, got " << skin;
    throw std::invalid_argument(msg.str());
  }
  const double r_max = neighbor_detail::max_radius<ExecSpace>(radius);
  if (!std::isfinite(r_max)) throw std::invalid_argument("NeighborList::build: a radius is negative or not finite");
  const double cutoff = 2 * r_max + skin;
  if (box.periodic_y && box.length_y() < 2 * cutoff) {
    std::ostringstream msg;
    msg << "NeighborList::build: periodic thickness L_y = " << box.length_y()
        << " is below 2 * (2 * max radius + skin) = " << 2 * cutoff << " (max radius " << r_max << ", skin "
        << skin << "); the minimum image would be ambiguous";
    throw std::invalid_argument(msg.str());
  }

  grid_ = make_cell_grid(box, cutoff, n);
  const CellGrid grid = grid_;
  csr::bin_by_key<ExecSpace>(
      n, grid.num_cells(), KOKKOS_LAMBDA(const int i) { return grid.cell_of(load3(position, i)); }, cell_bins_);

  const bool prune = shapes.enabled();
  if (prune && (shapes.support.extent(0) != position.extent(0) || shapes.orientation.extent(0) != position.extent(0) ||
                shapes.sweep_radius.extent(0) != position.extent(0)))
    throw std::invalid_argument("NeighborList::build: the candidate shapes do not have one row per particle");
  const neighbor_detail::PartnerSearch<PositionView, RadiusView, IntView, CandidateShapes<memory_space>> search{
      position, radius, cell_bins_.offsets, cell_bins_.members, grid_, box, skin, shapes, prune};
  num_pairs_ = neighbor_detail::build_pairs<ExecSpace>(search, n, offsets, first, second);
  neighbor_detail::build_transpose<ExecSpace>(second, n, reverse_offsets, reverse_pair);
  gap_bound = prune ? neighbor_detail::gap_bounds<ExecSpace>(position, first, second, shapes.support, box)
                    : Kokkos::View<double*, memory_space>{};

  if (reference_position_.extent(0) != position.extent(0))
    reference_position_ = Kokkos::View<double* [3], memory_space>(
        Kokkos::ViewAllocateWithoutInitializing("fluidize::neighbor_reference_position"), n);
  Kokkos::deep_copy(reference_position_, position);
  if (prune) {
    if (reference_orientation_.extent(0) != position.extent(0))
      reference_orientation_ = Kokkos::View<double* [4], memory_space>(
          Kokkos::ViewAllocateWithoutInitializing("fluidize::neighbor_reference_orientation"), n);
    Kokkos::deep_copy(reference_orientation_, shapes.orientation);
    sweep_radius_ = shapes.sweep_radius;
    surface_sweep = Kokkos::View<double*, memory_space>("fluidize::surface_sweep", n);
  } else {
    reference_orientation_ = {};
    sweep_radius_ = {};
    surface_sweep = {};
  }
  box_ = box;
  skin_ = skin;
  num_particles_ = n;
  ++builds_;
}

template <class ExecSpace>
bool NeighborList<ExecSpace>::needs_rebuild(PositionView position, OrientationView orientation) const {
  if (builds_ == 0 || static_cast<int>(position.extent(0)) != num_particles_) return true;
  if (reference_orientation_.extent(0) > 0) {
    if (orientation.extent(0) != position.extent(0))
      throw std::invalid_argument("NeighborList::needs_rebuild: a list built with shapes needs the orientations");
    return neighbor_detail::max_sweep<ExecSpace>(position, reference_position_, orientation, reference_orientation_,
                                                 sweep_radius_, box_, surface_sweep) > 0.5 * skin_;
  }
  const double max_d2 = neighbor_detail::max_displacement_squared<ExecSpace>(position, reference_position_, box_);
  return max_d2 > 0.25 * skin_ * skin_;
}

#define FLUIDIZE_INSTANTIATE(Space) template class NeighborList<Space>;
FLUIDIZE_FOR_EACH_BACKEND(FLUIDIZE_INSTANTIATE)
#undef FLUIDIZE_INSTANTIATE

}  // namespace fluidize
