#pragma once
// Measurements of a poured packing: porosity in a region clear of walls, floor and free
// surface; coordination number; orientation order. Host code on exported state.
#include <string>
#include <vector>

#include "core/domain.hpp"
#include "core/shape.hpp"

namespace fluidize {

struct PackingInput {
  Box box;
  std::vector<Shape> shapes;
  std::vector<int> shape;          // per particle
  std::vector<double> position;    // 3 per particle
  std::vector<double> quaternion;  // 4 per particle
  std::vector<int> coordination;   // particle-particle contacts per particle
};

struct PackingMeasurement {
  bool valid = false;          // false when the bed is too shallow for a clear region
  std::string note;            // why not valid, or how it was measured
  double porosity = 0;         // void fraction in the measuring region [-]
  double porosity_standard_error = 0;  // sampling error of the jittered-lattice estimate
  double coordination_number = 0;      // mean contacts of particles centred in the region
  double order_parameter = 0;  // <P2(u . e_z)> of the symmetry axis: 1 vertical, -0.5 horizontal
  double nematic_order = 0;    // largest eigenvalue of <3/2 u u - 1/2 I>
  double bed_height = 0;       // free-surface height above the floor [m]
  double region_z_lo = 0, region_z_hi = 0, region_x_lo = 0, region_x_hi = 0;
  int particles_in_region = 0;
};

// The region: x at least 2 d_max from the side walls, z from 3 d_max above the floor to
// 3 d_max below the free surface; the surface is the first height, from the top, where a
// d_max-thick slice is at least half as full as the bed's median slice.
PackingMeasurement measure_packing(const PackingInput& input);

}  // namespace fluidize
