#include "kernels/setup/periodic_tiling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace fluidize {

namespace {

template <class T>
void repeat(const std::vector<T>& from, std::vector<T>& to, int copies) {
  to.clear();
  to.reserve(from.size() * copies);
  for (int k = 0; k < copies; ++k) to.insert(to.end(), from.begin(), from.end());
}

}  // namespace

DemHostState tile_along_y(const DemHostState& s, double thickness, int copies) {
  if (copies < 1) throw std::invalid_argument("tile_along_y: copies must be >= 1");
  if (!(thickness > 0)) throw std::invalid_argument("tile_along_y: thickness must be > 0");
  const std::size_t n = s.id.size();
  long long stride = 0;
  for (long long id : s.id) stride = std::max(stride, id + 1);

  DemHostState t;
  t.step = s.step;
  t.time = s.time;
  t.iteration_cap_hits = s.iteration_cap_hits;
  t.deep_overlaps = s.deep_overlaps;
  t.list_builds = s.list_builds;
  t.id.reserve(n * copies);
  for (int k = 0; k < copies; ++k)
    for (long long id : s.id) t.id.push_back(id + k * stride);
  repeat(s.shape, t.shape, copies);
  repeat(s.position, t.position, copies);
  repeat(s.reference_position, t.reference_position, copies);
  for (int k = 1; k < copies; ++k)
    for (std::size_t i = 0; i < n; ++i) {
      t.position[3 * (k * n + i) + 1] += k * thickness;
      t.reference_position[3 * (k * n + i) + 1] += k * thickness;
    }
  repeat(s.velocity, t.velocity, copies);
  repeat(s.quaternion, t.quaternion, copies);
  repeat(s.angular_momentum, t.angular_momentum, copies);
  repeat(s.force, t.force, copies);
  repeat(s.torque, t.torque, copies);
  repeat(s.reference_quaternion, t.reference_quaternion, copies);
  repeat(s.wall_history, t.wall_history, copies);

  // A pair whose centres are more than half the period apart in y touches through the boundary.
  std::unordered_map<long long, double> y_of;
  for (std::size_t i = 0; i < n; ++i) y_of[s.id[i]] = s.position[3 * i + 1];
  std::vector<std::size_t> kept;
  for (std::size_t e = 0; e < s.history_first_id.size(); ++e)
    if (std::abs(y_of.at(s.history_second_id[e]) - y_of.at(s.history_first_id[e])) <= 0.5 * thickness) kept.push_back(e);
  for (int k = 0; k < copies; ++k)
    for (std::size_t e : kept) {
      t.history_first_id.push_back(s.history_first_id[e] + k * stride);
      t.history_second_id.push_back(s.history_second_id[e] + k * stride);
      for (int c = 0; c < 3; ++c) t.history_tangential.push_back(s.history_tangential[3 * e + c]);
      for (int c = 0; c < 2; ++c) t.history_warm_start.push_back(s.history_warm_start[2 * e + c]);
      for (int c = 0; c < 3; ++c) t.history_vdw_normal.push_back(s.history_vdw_normal[3 * e + c]);
    }
  return t;
}

}  // namespace fluidize
