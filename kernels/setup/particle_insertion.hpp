#pragma once
// Random insertion of particles without overlap (the seed's poured packing starts here).
// Host code: it runs once, and uses the same exact contact test as the time loop.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/domain.hpp"
#include "core/quaternion.hpp"
#include "core/shape.hpp"

namespace fluidize {

struct InsertionRequest {
  std::vector<Shape> shapes;
  std::vector<int> counts;   // particles of each shape
  Box box;
  double region_bottom = 0;  // z range for centres [m]
  double region_top = 0;     // 0: as tall as needed for a loose random fill, within the box
  double initial_speed = 0;  // magnitude of a random initial velocity [m/s]
  int max_attempts_per_particle = 1000;
  std::uint64_t seed = 1;
};

struct InsertedParticle {
  int shape = 0;
  Vec3 position;
  Quat orientation;
  Vec3 velocity;
};

struct InsertionResult {
  std::vector<InsertedParticle> particles;
  double region_bottom = 0, region_top = 0;  // the region actually used
  long long attempts = 0;
};

// The z range of the inserted centres: from region_bottom (at least the largest bounding radius
// above the floor) to region_top, or when that is 0 as tall as a loose random fill needs, within
// the box. Random sequential insertion jams near a solid fraction of 0.38; 0.2 inserts quickly.
// top <= bottom when the box is too low.
struct InsertionRegion {
  double bottom = 0, top = 0;
};
inline InsertionRegion insertion_region(const std::vector<Shape>& shapes, const std::vector<int>& counts,
                                        const Box& box, double region_bottom, double region_top) {
  double solid_volume = 0, largest = 0;
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    solid_volume += counts[k] * shapes[k].volume;
    largest = std::max(largest, shapes[k].bounding_radius);
  }
  const double footprint = (box.hi.x - box.lo.x) * box.length_y();
  InsertionRegion r;
  r.bottom = std::max(region_bottom, box.lo.z + largest);
  r.top = region_top > 0 ? region_top : std::min(r.bottom + solid_volume / (0.2 * footprint), box.hi.z - largest);
  return r;
}

// Throws std::runtime_error naming the setting to change when the region cannot hold them.
InsertionResult insert_particles(const InsertionRequest& request);

// Uniformly distributed random rotation from three uniform numbers in [0, 1) (Shoemake).
Quat uniform_random_rotation(double u1, double u2, double u3);

}  // namespace fluidize
