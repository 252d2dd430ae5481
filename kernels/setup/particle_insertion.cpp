#include "kernels/setup/particle_insertion.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "core/constants.hpp"
#include "kernels/laws/contact_geometry.hpp"
#include "kernels/laws/ellipsoid.hpp"
#include "kernels/laws/wall_contact.hpp"

namespace fluidize {

Quat uniform_random_rotation(double u1, double u2, double u3) {
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  const double t1 = 2 * pi * u2, t2 = 2 * pi * u3;
  return {b * std::cos(t2), a * std::sin(t1), a * std::cos(t1), b * std::sin(t2)};
}

namespace {

// Cells of the size of the largest particle, hashed, for the overlap checks of insertion.
class InsertionGrid {
 public:
  InsertionGrid(const Box& box, double cell) : box_(box), cell_(cell) {
    ny_ = std::max(1, static_cast<int>(std::floor(box.length_y() / cell)));
  }
  long long key(int ix, int iy, int iz) const {
    return (static_cast<long long>(ix) * 1000003LL + iy) * 1000033LL + iz;
  }
  void cell_of(Vec3 p, int& ix, int& iy, int& iz) const {
    ix = static_cast<int>(std::floor((p.x - box_.lo.x) / cell_));
    iy = std::min(ny_ - 1, static_cast<int>(std::floor((p.y - box_.lo.y) / (box_.length_y() / ny_))));
    iz = static_cast<int>(std::floor((p.z - box_.lo.z) / cell_));
  }
  void add(Vec3 p, int index) {
    int ix, iy, iz;
    cell_of(p, ix, iy, iz);
    cells_[key(ix, iy, iz)].push_back(index);
  }
  template <class F>
  bool any_neighbour(Vec3 p, F&& f) const {
    int ix, iy, iz;
    cell_of(p, ix, iy, iz);
    const int y_span = box_.periodic_y ? std::min(ny_, 3) : 3;
    for (int dx = -1; dx <= 1; ++dx)
      for (int k = 0; k < y_span; ++k)
        for (int dz = -1; dz <= 1; ++dz) {
          int cy = iy + k - 1;
          if (box_.periodic_y) cy = ((cy % ny_) + ny_) % ny_;
          const auto it = cells_.find(key(ix + dx, cy, iz + dz));
          if (it == cells_.end()) continue;
          for (int j : it->second)
            if (f(j)) return true;
        }
    return false;
  }

 private:
  Box box_;
  double cell_;
  int ny_ = 1;
  std::unordered_map<long long, std::vector<int>> cells_;
};

bool touches_a_wall(const Box& box, Vec3 c, const EllipsoidFrame& frame, double bounding_radius) {
  struct Plane { Vec3 point, normal; bool active; };
  const Plane planes[] = {{box.lo, {1, 0, 0}, true},          {box.hi, {-1, 0, 0}, true},
                          {box.lo, {0, 1, 0}, !box.periodic_y}, {box.hi, {0, -1, 0}, !box.periodic_y},
                          {box.lo, {0, 0, 1}, true},          {box.hi, {0, 0, -1}, box.lid}};
  for (const Plane& p : planes) {
    if (!p.active || dot(c - p.point, p.normal) >= bounding_radius) continue;
    if (detect_wall_contact(c, frame, p.point, p.normal).touching) return true;
  }
  return false;
}

}  // namespace

InsertionResult insert_particles(const InsertionRequest& req) {
  if (req.shapes.size() != req.counts.size()) throw std::invalid_argument("insertion: shapes and counts differ in size");
  InsertionResult result;
  std::vector<int> order;
  double largest = 0;
  for (std::size_t k = 0; k < req.shapes.size(); ++k) {
    order.insert(order.end(), req.counts[k], static_cast<int>(k));
    largest = std::max(largest, req.shapes[k].bounding_radius);
  }
  const Box& box = req.box;
  const InsertionRegion region = insertion_region(req.shapes, req.counts, box, req.region_bottom, req.region_top);
  result.region_bottom = region.bottom;
  result.region_top = region.top;
  if (result.region_top <= result.region_bottom) {
    std::ostringstream os;
    os << "insertion: the region for particle centres is empty (z from " << result.region_bottom << " to "
       << result.region_top << " m); increase domain.height";
    throw std::runtime_error(os.str());
  }

  std::mt19937_64 rng(req.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::shuffle(order.begin(), order.end(), rng);

  std::vector<EllipsoidFrame> frames;
  frames.reserve(order.size());
  result.particles.reserve(order.size());
  InsertionGrid grid(box, 2 * largest);
  for (std::size_t n = 0; n < order.size(); ++n) {
    const Shape& s = req.shapes[order[n]];
    bool placed = false;
    for (int attempt = 0; attempt < req.max_attempts_per_particle && !placed; ++attempt) {
      ++result.attempts;
      const Vec3 c{box.lo.x + s.bounding_radius + uniform(rng) * (box.hi.x - box.lo.x - 2 * s.bounding_radius),
                   box.lo.y + uniform(rng) * box.length_y(),
                   result.region_bottom + uniform(rng) * (result.region_top - result.region_bottom)};
      const Quat q = uniform_random_rotation(uniform(rng), uniform(rng), uniform(rng));
      const EllipsoidFrame frame = ellipsoid_frame(q, s.semi_axes);
      if (touches_a_wall(box, c, frame, s.bounding_radius)) continue;
      const bool overlaps = grid.any_neighbour(c, [&](int j) {
        const InsertedParticle& other = result.particles[j];
        const Vec3 r = box.displacement(c, other.position);
        const double reach = s.bounding_radius + req.shapes[other.shape].bounding_radius;
        if (norm2(r) >= reach * reach) return false;
        const ContactGeometry g = detect_contact(r, frame, frames[j], -1.0);
        return g.touching || g.deep_overlap;
      });
      if (overlaps) continue;
      Vec3 v{};
      if (req.initial_speed > 0) {
        const double cos_t = 2 * uniform(rng) - 1, phi = 2 * pi * uniform(rng);
        const double sin_t = std::sqrt(1 - cos_t * cos_t);
        v = req.initial_speed * Vec3{sin_t * std::cos(phi), sin_t * std::sin(phi), cos_t};
      }
      grid.add(c, static_cast<int>(result.particles.size()));
      result.particles.push_back({order[n], c, q, v});
      frames.push_back(frame);
      placed = true;
    }
    if (!placed) {
      std::ostringstream os;
      os << "insertion: placed only " << n << " of " << order.size() << " particles without overlap in z from "
         << result.region_bottom << " to " << result.region_top << " m after " << req.max_attempts_per_particle
         << " attempts for the next one; raise insertion.region_top or domain.height (or "
            "insertion.max_attempts_per_particle)";
      throw std::runtime_error(os.str());
    }
  }
  return result;
}

}  // namespace fluidize
