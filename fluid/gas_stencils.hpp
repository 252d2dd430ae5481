#pragma once
// Device helpers of the staggered gas grid: neighbouring face values with the boundary
// conditions applied, velocity components interpolated to another component's faces, and the
// porosity a face carries in the continuity fluxes.
#include <Kokkos_Core.hpp>

#include "fluid/gas_grid.hpp"

namespace fluidize::gas_detail {

// Three face arrays, one per velocity component, addressable by the axis.
template <class V>
struct FaceTriple {
  V x, y, z;
  KOKKOS_INLINE_FUNCTION const V& operator[](int d) const { return d == 0 ? x : (d == 1 ? y : z); }
};

// The d-velocity at the face (c[0], c[1], c[2]) of the d-face array shifted by `step` cells along e.
// Along d the neighbour is the next face (boundary faces hold their boundary values). Across a
// wall or the distributor a ghost value mirrors the face (no slip half a cell away); beyond the
// open top the velocity has zero gradient.
template <class V>
KOKKOS_INLINE_FUNCTION double shifted_face_value(const GasGrid& g, const V& ud, int d, const int c[3], int e,
                                                 int step) {
  int s[3] = {c[0], c[1], c[2]};
  const double phi = ud(g.face(d, c[0], c[1], c[2]));
  if (e == d) {
    const int n = g.face_count_along(d);
    int m = c[d] + step;
    if (g.periodic(d)) m = ((m % n) + n) % n;
    if (m < 0 || m >= n) return phi;  // only reached for a boundary face itself; not used there
    s[d] = m;
    return ud(g.face(d, s[0], s[1], s[2]));
  }
  const int n = g.cells_along(e);
  int m = c[e] + step;
  if (g.periodic(e)) {
    m = ((m % n) + n) % n;
  } else if (m < 0 || m >= n) {
    return (e == 2 && m >= n) ? phi : -phi;
  }
  s[e] = m;
  return ud(g.face(d, s[0], s[1], s[2]));
}

// Component e of the velocity at the interior d-face c: the mean of the four e-faces of the two
// cells beside it.
template <class V>
KOKKOS_INLINE_FUNCTION double cross_component(const GasGrid& g, const V& ue, int d, const int c[3], int e) {
  int below[3] = {c[0], c[1], c[2]};
  below[d] = g.cell_below_face(d, c[d]);
  double sum = 0;
  for (int side = 0; side < 2; ++side) {
    int f[3] = {side == 0 ? below[0] : c[0], side == 0 ? below[1] : c[1], side == 0 ? below[2] : c[2]};
    const int m = f[e];
    sum += ue(g.face(e, f[0], f[1], f[2]));
    f[e] = g.face_above_cell(e, m);
    sum += ue(g.face(e, f[0], f[1], f[2]));
  }
  return 0.25 * sum;
}

// The porosity of the d-face c in the continuity flux eps u: the mean of the two cells beside an
// interior face, the one cell's value at the distributor and the open top, 0 at a wall.
template <class V>
KOKKOS_INLINE_FUNCTION double face_porosity(const GasGrid& g, const V& eps, int d, const int c[3]) {
  const FaceKind kind = g.face_kind(d, c[d]);
  if (kind == FaceKind::wall) return 0;
  int below[3] = {c[0], c[1], c[2]};
  below[d] = g.cell_below_face(d, c[d]);
  if (kind == FaceKind::inflow) return eps(g.cell(c[0], c[1], c[2]));
  if (kind == FaceKind::outflow) return eps(g.cell(below[0], below[1], below[2]));
  return 0.5 * (eps(g.cell(below[0], below[1], below[2])) + eps(g.cell(c[0], c[1], c[2])));
}

}  // namespace fluidize::gas_detail
