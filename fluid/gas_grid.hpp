#pragma once
// The gas grid: a uniform staggered (MAC) grid over the particle box. x is the width, y the
// thickness (periodic with the particles, and possibly a single cell: the seed's 2-D gas over 3-D
// particles is ny = 1), z the height. Pressure and porosity live at cell centres, the velocity
// component along axis d on the faces normal to d, so the pressure-velocity coupling has no
// checkerboard mode.
//
// Faces normal to d are numbered by the cell above them along d: face m lies between cells m - 1
// and m. Along x: m = 0 and m = nx are the side walls. Along z: m = 0 is the distributor (inflow),
// m = nz the open top (fixed pressure). Along y: periodic, ny faces (face 0 is also face ny), or
// walls at m = 0 and m = ny when the box is not periodic.
#include <Kokkos_Core.hpp>

#include "core/vec3.hpp"

namespace fluidize {

enum class FaceKind : int { interior, wall, inflow, outflow };

struct GasGrid {
  Vec3 lo;     // the box's lower corner [m]
  Vec3 h;      // cell edges [m]
  int nx = 1, ny = 1, nz = 1;
  bool periodic_y = true;

  KOKKOS_INLINE_FUNCTION int num_cells() const { return nx * ny * nz; }
  KOKKOS_INLINE_FUNCTION double cell_volume() const { return h.x * h.y * h.z; }
  KOKKOS_INLINE_FUNCTION int cell(int i, int j, int k) const { return i + nx * (j + ny * k); }
  KOKKOS_INLINE_FUNCTION void cell_coords(int c, int& i, int& j, int& k) const {
    i = c % nx;
    j = (c / nx) % ny;
    k = c / (nx * ny);
  }
  KOKKOS_INLINE_FUNCTION int cells_along(int d) const { return d == 0 ? nx : (d == 1 ? ny : nz); }
  KOKKOS_INLINE_FUNCTION double spacing(int d) const { return d == 0 ? h.x : (d == 1 ? h.y : h.z); }
  KOKKOS_INLINE_FUNCTION bool periodic(int d) const { return d == 1 && periodic_y; }

  // Faces normal to d: extents (fx, fy, fz) and a flat index.
  KOKKOS_INLINE_FUNCTION int face_count_along(int d) const { return cells_along(d) + (periodic(d) ? 0 : 1); }
  KOKKOS_INLINE_FUNCTION void face_extents(int d, int& fx, int& fy, int& fz) const {
    fx = d == 0 ? face_count_along(0) : nx;
    fy = d == 1 ? face_count_along(1) : ny;
    fz = d == 2 ? face_count_along(2) : nz;
  }
  KOKKOS_INLINE_FUNCTION int num_faces(int d) const {
    int fx, fy, fz;
    face_extents(d, fx, fy, fz);
    return fx * fy * fz;
  }
  KOKKOS_INLINE_FUNCTION int face(int d, int i, int j, int k) const {
    int fx, fy, fz;
    face_extents(d, fx, fy, fz);
    return i + fx * (j + fy * k);
  }
  KOKKOS_INLINE_FUNCTION void face_coords(int d, int f, int& i, int& j, int& k) const {
    int fx, fy, fz;
    face_extents(d, fx, fy, fz);
    (void)fz;
    i = f % fx;
    j = (f / fx) % fy;
    k = f / (fx * fy);
  }

  // What a face normal to d at position m along d is.
  KOKKOS_INLINE_FUNCTION FaceKind face_kind(int d, int m) const {
    if (periodic(d)) return FaceKind::interior;
    const int n = cells_along(d);
    if (m > 0 && m < n) return FaceKind::interior;
    if (d == 2) return m == 0 ? FaceKind::inflow : FaceKind::outflow;
    return FaceKind::wall;
  }

  // Cell index along d on the low side of face m (wrapped when periodic; -1 outside).
  KOKKOS_INLINE_FUNCTION int cell_below_face(int d, int m) const {
    if (periodic(d)) return m == 0 ? cells_along(d) - 1 : m - 1;
    return m - 1;
  }
  // The face above cell m along d (m + 1, wrapped when periodic).
  KOKKOS_INLINE_FUNCTION int face_above_cell(int d, int m) const {
    return periodic(d) ? (m + 1) % cells_along(d) : m + 1;
  }

  // Neighbouring cell index along d (wrapped when periodic); -1 beyond a non-periodic end.
  KOKKOS_INLINE_FUNCTION int neighbor_index(int d, int m, int step) const {
    const int n = cells_along(d);
    int t = m + step;
    if (periodic(d)) return ((t % n) + n) % n;
    return (t < 0 || t >= n) ? -1 : t;
  }

  // Momentum-coupling faces of a cell along d: the interior faces among its two (a face that is a
  // wall, the distributor or the open top carries no momentum equation). Returns how many (0..2)
  // and writes their positions m along d.
  KOKKOS_INLINE_FUNCTION int coupling_faces(int d, int m, int out[2]) const {
    int count = 0;
    const int lower = m, upper = face_above_cell(d, m);
    if (face_kind(d, lower) == FaceKind::interior) out[count++] = lower;
    if (upper != lower && face_kind(d, upper) == FaceKind::interior) out[count++] = upper;
    return count;
  }
};

}  // namespace fluidize
