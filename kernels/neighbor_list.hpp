#pragma once
// The DEM broad phase: particles binned into a uniform cell grid, then a half list of the
// pairs whose bounding spheres come within a Verlet skin of touching, stored as CSR, plus its
// transpose so that per-particle force sums gather pair forces in a fixed order (no
// floating-point atomics, the same sums on every thread count and backend).
#include <Kokkos_Core.hpp>

#include "core/domain.hpp"
#include "core/mat3.hpp"
#include "kernels/parallel/csr_sort.hpp"

namespace fluidize {

// A uniform grid over the box whose cells are at least as wide as the pair cutoff, so every
// partner of a particle lies in its own cell or an adjacent one.
struct CellGrid {
  Vec3 lo;
  Vec3 width;  // cell edge lengths
  int nx = 1, ny = 1, nz = 1;
  bool periodic_y = false;

  KOKKOS_INLINE_FUNCTION int num_cells() const { return nx * ny * nz; }
  KOKKOS_INLINE_FUNCTION int index(int ix, int iy, int iz) const { return ix + nx * (iy + ny * iz); }

  // Clamping keeps particles slightly outside the box (and non-finite positions) in the edge
  // cells; it is monotone, so two points closer than a cell width stay in adjacent cells.
  KOKKOS_INLINE_FUNCTION static int clamped(double t, int n) {
    if (!(t >= 0)) return 0;
    if (t >= n) return n - 1;
    return static_cast<int>(t);
  }

  KOKKOS_INLINE_FUNCTION void cell_coords(Vec3 p, int& ix, int& iy, int& iz) const {
    ix = clamped((p.x - lo.x) / width.x, nx);
    iz = clamped((p.z - lo.z) / width.z, nz);
    double ty = (p.y - lo.y) / width.y;
    // Wrapped in cell units, so y == hi.y (or a slightly unwrapped y) still bins correctly.
    if (periodic_y) ty -= ny * kx::floor(ty / ny);
    iy = clamped(ty, ny);
  }

  KOKKOS_INLINE_FUNCTION int cell_of(Vec3 p) const {
    int ix, iy, iz;
    cell_coords(p, ix, iy, iz);
    return index(ix, iy, iz);
  }

  // The distinct cells adjacent to cell c along one axis (c included); returns how many.
  // A periodic axis of 1 or 2 cells would otherwise visit a cell twice and duplicate pairs.
  KOKKOS_INLINE_FUNCTION static int adjacent(int c, int n, bool periodic, int out[3]) {
    if (periodic) {
      if (n == 1) {
        out[0] = c;
        return 1;
      }
      if (n == 2) {
        out[0] = c;
        out[1] = 1 - c;
        return 2;
      }
      out[0] = c == 0 ? n - 1 : c - 1;
      out[1] = c;
      out[2] = c == n - 1 ? 0 : c + 1;
      return 3;
    }
    int count = 0;
    for (int k = c > 0 ? c - 1 : 0; k <= c + 1 && k < n; ++k) out[count++] = k;
    return count;
  }
};

// The grid over `box` with cells no narrower than `min_width`. Cells are widened when the grid
// would hold far more cells than particles (a dilute system in a large box) to bound memory.
CellGrid make_cell_grid(const Box& box, double min_width, int num_particles);

// What a list of non-spherical particles prunes its candidates with (NeighborList::build): each
// particle's support matrix Q = A^-1 and orientation at the build, and how far a turn can move
// its surface. An elongated particle's bounding sphere holds many neighbours its body never
// comes near (at alpha 2.5 two thirds of the candidates), and the pair kernel tested them all
// every step.
template <class MemorySpace>
struct CandidateShapes {
  Kokkos::View<const double* [6], MemorySpace> support;      // Q = A^-1
  Kokkos::View<const double* [4], MemorySpace> orientation;  // the quaternion Q was built from
  Kokkos::View<const double*, MemorySpace> sweep_radius;     // largest semi-axis; 0 for a sphere
  double reach = 0;  // pairs still interact this far apart (the van der Waals range)
  bool enabled() const { return support.extent(0) > 0; }
};

// What a list built with shapes proves about a pair: its surface distance bound at the build
// (NeighborList::gap_bound), less how far both particles' surfaces can have moved since
// (NeighborList::surface_sweep), still above `beyond` (an interaction range, plus a margin for
// rounding).
template <class MemorySpace>
struct ApartTest {
  Kokkos::View<const double*, MemorySpace> gap_bound, surface_sweep;
  double beyond = 0;
  KOKKOS_INLINE_FUNCTION bool proves_apart(int p, int i, int j) const {
    return gap_bound(p) - surface_sweep(i) - surface_sweep(j) > beyond;
  }
};

template <class ExecSpace>
class NeighborList {
 public:
  using execution_space = ExecSpace;
  using memory_space = typename ExecSpace::memory_space;
  using PositionView = Kokkos::View<const double* [3], memory_space>;
  using RadiusView = Kokkos::View<const double*, memory_space>;

  // Half list of candidate pairs (i < j) with |r_ij| < radius(i) + radius(j) + skin, minimum
  // image in y when box.periodic_y. Pairs sorted by i, then j: the same arrays on any thread
  // count. Throws std::invalid_argument if a periodic thickness is below
  // 2 * (2 * max radius + skin), where the minimum image would be ambiguous. Every build
  // allocates fresh views, so copies of the previous ones (e.g. to carry contact history
  // across a rebuild) keep the old list intact.
  //
  // With shapes, a pair is kept only if also its separating-axis gap along the line of centres,
  // |r| - h_i(r^) - h_j(r^) with h(u) = sqrt(u^T Q u) the support function, is at most skin +
  // reach. That gap bounds the surface distance from below, and with u held fixed it can shrink
  // by at most |dx| + R 2 sin(theta/2) per particle (a move dx and a turn theta; h is
  // R-Lipschitz), so a pruned pair cannot come within reach of touching while every particle's
  // |dx| + R 2 sin(theta/2) stays below skin / 2: needs_rebuild checks exactly that.
  using OrientationView = Kokkos::View<const double* [4], memory_space>;
  void build(PositionView position, RadiusView radius, const Box& box, double skin,
             const CandidateShapes<memory_space>& shapes = {});

  // True when some particle moved (minimum image) more than skin / 2 since the last build, or
  // when there was no build yet or the particle count changed. A list built with shapes counts
  // a particle's turn too, as R 2 sin(theta/2) = 2 R sqrt(1 - (q_build . q)^2), added to its move,
  // and records that sweep per particle in surface_sweep.
  bool needs_rebuild(PositionView position, OrientationView orientation = {}) const;

  int num_pairs() const { return num_pairs_; }
  int num_particles() const { return num_particles_; }
  int builds() const { return builds_; }
  double skin() const { return skin_; }
  const CellGrid& grid() const { return grid_; }
  // Particles of cell c are cell_particles()[cell_offsets()(c), cell_offsets()(c+1)), ascending.
  Kokkos::View<const int*, memory_space> cell_offsets() const { return cell_bins_.offsets; }
  Kokkos::View<const int*, memory_space> cell_particles() const { return cell_bins_.members; }
  // Positions at the last build, the skin criterion's reference (checkpoints save it).
  Kokkos::View<const double* [3], memory_space> reference_position() const { return reference_position_; }
  // Orientations at the last build of a list built with shapes (else empty); checkpoints save it.
  Kokkos::View<const double* [4], memory_space> reference_orientation() const { return reference_orientation_; }
  // A restart rebuilds from the checkpointed reference positions, then restores the count.
  void set_builds(int builds) { builds_ = builds; }

  Kokkos::View<int*, memory_space> offsets;  // n + 1: pairs of i are [offsets(i), offsets(i+1))
  Kokkos::View<int*, memory_space> first;    // i of each pair
  Kokkos::View<int*, memory_space> second;   // j of each pair (j > i)
  // Transpose: the pairs in which particle j is the second member, in ascending pair index, so
  // force on a particle = sum over its own pairs, then over its reverse pairs.
  Kokkos::View<int*, memory_space> reverse_offsets;  // n + 1
  Kokkos::View<int*, memory_space> reverse_pair;     // pair indices
  // A list built with shapes: a lower bound of each pair's surface distance at the build
  // (kernels/laws/separation_bound.hpp; -infinity at r = 0), and per particle how far a point of its
  // surface can have moved since the build (|dx| + R 2 sin(theta/2), zero at the build, updated
  // by needs_rebuild). The bound less the two sweeps still bounds the distance: the pair kernel
  // skips the pairs it keeps apart. Both empty without shapes.
  Kokkos::View<double*, memory_space> gap_bound;
  Kokkos::View<double*, memory_space> surface_sweep;

 private:
  csr::BinBuffers<Kokkos::View<int*, memory_space>> cell_bins_;  // reused by every build
  Kokkos::View<double* [3], memory_space> reference_position_;  // positions at the last build
  Kokkos::View<double* [4], memory_space> reference_orientation_;  // with shapes: orientations then
  Kokkos::View<const double*, memory_space> sweep_radius_;         // with shapes
  CellGrid grid_;
  Box box_;
  double skin_ = 0;
  int num_particles_ = 0;
  int num_pairs_ = 0;
  int builds_ = 0;
};

}  // namespace fluidize
