#pragma once
// The flat walls of the box the particles may touch, in a fixed order (the index into the wall
// history), as (point on the plane, unit normal into the domain) with a flag per wall saying
// whether it exists.
#include "core/domain.hpp"

namespace fluidize {

enum WallIndex : int { wall_x_lo = 0, wall_x_hi, wall_y_lo, wall_y_hi, wall_z_lo, wall_z_hi, wall_count };

struct WallSet {
  Vec3 point[wall_count];
  Vec3 normal[wall_count];
  int active[wall_count];
};

inline WallSet make_walls(const Box& box) {
  WallSet w{};
  w.point[wall_x_lo] = box.lo, w.normal[wall_x_lo] = {1, 0, 0};
  w.point[wall_x_hi] = box.hi, w.normal[wall_x_hi] = {-1, 0, 0};
  w.point[wall_y_lo] = box.lo, w.normal[wall_y_lo] = {0, 1, 0};
  w.point[wall_y_hi] = box.hi, w.normal[wall_y_hi] = {0, -1, 0};
  w.point[wall_z_lo] = box.lo, w.normal[wall_z_lo] = {0, 0, 1};
  w.point[wall_z_hi] = box.hi, w.normal[wall_z_hi] = {0, 0, -1};
  w.active[wall_x_lo] = w.active[wall_x_hi] = 1;
  w.active[wall_y_lo] = w.active[wall_y_hi] = box.periodic_y ? 0 : 1;
  w.active[wall_z_lo] = 1;
  w.active[wall_z_hi] = box.lid ? 1 : 0;
  return w;
}

}  // namespace fluidize
