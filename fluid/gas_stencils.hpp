#pragma once
// Device helpers of the staggered gas grid: neighbouring face values with the boundary
// conditions applied, the porosity a face carries in the continuity fluxes, and the momentum
// fluxes through the control volume around a face.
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

// The continuity flux eps u through the e-face at f (porosity `eps` of the time it belongs to).
template <class E, class V>
KOKKOS_INLINE_FUNCTION double continuity_flux(const GasGrid& g, const E& eps, const V& ue, int e, const int f[3]) {
  return face_porosity(g, eps, e, f) * ue(g.face(e, f[0], f[1], f[2]));
}

// div(eps u) of cell c from the continuity fluxes through its faces (a single periodic cell along
// an axis has one face there, hence no flux across it).
template <class E, class V>
KOKKOS_INLINE_FUNCTION double flux_divergence(const GasGrid& g, const E& eps, const FaceTriple<V>& vel, const int c[3]) {
  double divergence = 0;
  for (int d = 0; d < 3; ++d) {
    int hi[3] = {c[0], c[1], c[2]};
    hi[d] = g.face_above_cell(d, c[d]);
    const int f_lo = g.face(d, c[0], c[1], c[2]), f_hi = g.face(d, hi[0], hi[1], hi[2]);
    if (f_lo == f_hi) continue;
    divergence += (continuity_flux(g, eps, vel[d], d, hi) - continuity_flux(g, eps, vel[d], d, c)) / g.spacing(d);
  }
  return divergence;
}

// Flux of the d-velocity through side `step` (+1 or -1) along e of the control volume around the
// interior d-face c: the continuity flux eps u_e at that side (interpolated from the faces that
// meet there) times the upwind value of u_d. Upwind values beyond a wall or the distributor are
// the boundary's (zero); beyond the open top, the face's own. Summed over all momentum faces,
// these fluxes cancel pairwise: the advection term conserves momentum.
template <class E, class V>
KOKKOS_INLINE_FUNCTION double momentum_flux(const GasGrid& g, const E& eps, const FaceTriple<V>& vel, int d,
                                            const int c[3], int e, int step) {
  const V& ud = vel[d];
  const double phi = ud(g.face(d, c[0], c[1], c[2]));
  double mass = 0, neighbor = 0;
  if (e == d) {
    int nb[3] = {c[0], c[1], c[2]};
    const int n = g.face_count_along(d);
    nb[d] = g.periodic(d) ? ((c[d] + step) % n + n) % n : c[d] + step;
    mass = 0.5 * (continuity_flux(g, eps, ud, d, c) + continuity_flux(g, eps, ud, d, nb));
    neighbor = ud(g.face(d, nb[0], nb[1], nb[2]));
  } else {
    int below[3] = {c[0], c[1], c[2]}, above[3] = {c[0], c[1], c[2]};
    below[d] = g.cell_below_face(d, c[d]);
    if (step > 0) {
      below[e] = g.face_above_cell(e, below[e]);
      above[e] = g.face_above_cell(e, above[e]);
    }
    mass = 0.5 * (continuity_flux(g, eps, vel[e], e, below) + continuity_flux(g, eps, vel[e], e, above));
    const int n = g.cells_along(e);
    int m = c[e] + step;
    if (g.periodic(e)) m = ((m % n) + n) % n;
    if (m < 0 || m >= n) {
      neighbor = (e == 2 && m >= n) ? phi : 0.0;
    } else {
      int s[3] = {c[0], c[1], c[2]};
      s[e] = m;
      neighbor = ud(g.face(d, s[0], s[1], s[2]));
    }
  }
  const double upwind = step > 0 ? (mass > 0 ? phi : neighbor) : (mass > 0 ? neighbor : phi);
  return mass * upwind;
}

}  // namespace fluidize::gas_detail
