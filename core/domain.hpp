#pragma once
// The simulation box: walls at x = lo.x, hi.x and z = lo.z (floor), an optional lid at
// z = hi.z, and periodic in the thickness direction y (the seed's quasi-2-D bed).
#include "core/vec3.hpp"

namespace fluidize {

struct Box {
  Vec3 lo;
  Vec3 hi;
  bool periodic_y = true;  // false: walls at y = lo.y and hi.y too
  bool lid = false;        // a wall at z = hi.z

  KOKKOS_INLINE_FUNCTION double length_y() const { return hi.y - lo.y; }

  // Displacement b - a with the minimum image in y when periodic.
  KOKKOS_INLINE_FUNCTION Vec3 displacement(Vec3 a, Vec3 b) const {
    Vec3 d = b - a;
    if (periodic_y) {
      const double ly = hi.y - lo.y;
      if (d.y > 0.5 * ly) d.y -= ly;
      if (d.y < -0.5 * ly) d.y += ly;
    }
    return d;
  }

  // Position wrapped into [lo.y, hi.y) when periodic.
  KOKKOS_INLINE_FUNCTION Vec3 wrap(Vec3 p) const {
    // Almost every position is inside already, and the division below was most of a drift.
    if (periodic_y && !(p.y >= lo.y && p.y < hi.y)) {
      const double ly = hi.y - lo.y;
      // floor, not a loop: a non-finite position must not hang (the run's guard reports it).
      p.y -= ly * kx::floor((p.y - lo.y) / ly);
      if (p.y >= hi.y || p.y < lo.y) p.y = lo.y;  // round-off of the line above
    }
    return p;
  }
};

}  // namespace fluidize
