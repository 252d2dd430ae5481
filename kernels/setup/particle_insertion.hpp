#pragma once
// Random insertion of particles without overlap (the seed's poured packing starts here).
// Host code: it runs once, and uses the same exact contact test as the time loop.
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

// Throws std::runtime_error naming the setting to change when the region cannot hold them.
InsertionResult insert_particles(const InsertionRequest& request);

// Uniformly distributed random rotation from three uniform numbers in [0, 1) (Shoemake).
Quat uniform_random_rotation(double u1, double u2, double u3);

}  // namespace fluidize
