// Export and import of the full DEM state (checkpoint/restart). Host copies only here, never
// in the physics loops.
#include <map>
#include <stdexcept>
#include <utility>

#include "core/backends.hpp"
#include "kernels/dem_solver.hpp"
#include "kernels/parallel/host_arrays.hpp"

namespace fluidize {


template <class ExecSpace>
DemHostState DemSolver<ExecSpace>::export_state() const {
  DemHostState s;
  s.step = step_;
  s.time = time_;
  s.id = to_host_vector(particles_.id);
  s.shape = to_host_vector(particles_.shape);
  s.position = to_host_vector(particles_.position);
  s.velocity = to_host_vector(particles_.velocity);
  s.quaternion = to_host_vector(particles_.quaternion);
  s.angular_momentum = to_host_vector(particles_.angular_momentum);
  s.force = to_host_vector(particles_.force);
  s.torque = to_host_vector(particles_.torque);
  s.reference_position = to_host_vector(list_.reference_position());
  if (list_.reference_orientation().extent(0) > 0) s.reference_quaternion = to_host_vector(list_.reference_orientation());
  s.wall_history = to_host_vector(wall_history_);
  const std::array<long long, 2> flags = solve_flag_totals();
  s.iteration_cap_hits = flags[0];
  s.deep_overlaps = flags[1];
  s.list_builds = list_.builds();
  s.max_approach_speed = max_approach_speed();

  const auto first = to_host_vector(list_.first);
  const auto second = to_host_vector(list_.second);
  const auto tangential = to_host_vector(pair_tangential_);
  const auto warm = to_host_vector(pair_warm_start_);
  const auto vdw_normal = to_host_vector(pair_vdw_normal_);
  auto nonzero3 = [](const std::vector<double>& v, std::size_t p) {
    return v[3 * p] != 0 || v[3 * p + 1] != 0 || v[3 * p + 2] != 0;
  };
  for (std::size_t p = 0; p < first.size(); ++p) {
    const bool has_history =
        warm[2 * p] >= 0 || warm[2 * p + 1] >= 0 || nonzero3(tangential, p) || nonzero3(vdw_normal, p);
    if (!has_history) continue;
    s.history_first_id.push_back(s.id[first[p]]);
    s.history_second_id.push_back(s.id[second[p]]);
    for (int k = 0; k < 3; ++k) s.history_tangential.push_back(tangential[3 * p + k]);
    for (int k = 0; k < 3; ++k) s.history_vdw_normal.push_back(vdw_normal[3 * p + k]);
    s.history_warm_start.push_back(warm[2 * p]);
    s.history_warm_start.push_back(warm[2 * p + 1]);
  }
  return s;
}

template <class ExecSpace>
WorstOverlap DemSolver<ExecSpace>::worst_overlap() const {
  WorstOverlap w;
  const auto id = to_host_vector(particles_.id);
  const auto first = to_host_vector(list_.first);
  const auto second = to_host_vector(list_.second);
  const auto shape = to_host_vector(particles_.shape);
  const auto overlap = to_host_vector(pair_overlap_);
  for (std::size_t p = 0; p < overlap.size(); ++p) {
    const double ratio =
        overlap_ratio(overlap[p], shapes_.host(shape[first[p]]), shapes_.host(shape[second[p]]));
    if (ratio > w.ratio) w = {ratio, id[first[p]], id[second[p]]};
  }
  const auto wall_ratio = to_host_vector(wall_overlap_ratio_);
  for (std::size_t i = 0; i < wall_ratio.size(); ++i)
    if (wall_ratio[i] > w.ratio) w = {wall_ratio[i], id[i], -1};
  return w;
}

template <class ExecSpace>
void DemSolver<ExecSpace>::restart_from(const DemHostState& s) {
  const int n = particles_.size();
  if (static_cast<int>(s.id.size()) != n)
    throw std::runtime_error("restart: the checkpoint holds " + std::to_string(s.id.size()) +
                             " particles, the case " + std::to_string(n));
  from_host_vector(particles_.id, s.id, "id");
  from_host_vector(particles_.shape, s.shape, "shape");
  for (int shape : s.shape)
    if (shape < 0 || shape >= shapes_.size())
      throw std::runtime_error("restart: shape index " + std::to_string(shape) + " is not in the case's shape table");
  from_host_vector(particles_.position, s.position, "position");
  from_host_vector(particles_.velocity, s.velocity, "velocity");
  from_host_vector(particles_.quaternion, s.quaternion, "quaternion");
  from_host_vector(particles_.angular_momentum, s.angular_momentum, "angular_momentum");
  from_host_vector(particles_.force, s.force, "force");
  from_host_vector(particles_.torque, s.torque, "torque");
  from_host_vector(wall_history_, s.wall_history, "wall_history");
  mark_walls_with_history();
  update_bounding_radii();
  update_shape_frames();

  // The pair list is rebuilt from the positions of its last build, so it is the very list the
  // interrupted run had, and the skin criterion fires at the same step.
  View<double* [3]> reference("reference_position", n);
  from_host_vector(reference, s.reference_position, "reference_position");
  CandidateShapes<memory_space> shapes = candidate_shapes();
  if (shapes.enabled() && !s.reference_quaternion.empty()) {
    // The shapes as they were at that build: the same pruned list, the same rebuild step.
    View<double* [4]> orientation("reference_quaternion", n);
    from_host_vector(orientation, s.reference_quaternion, "reference_quaternion");
    shapes.orientation = orientation;
    shapes.support = support_matrices(orientation);
  }
  rebuild_pairs(reference, shapes);
  list_.set_builds(static_cast<int>(s.list_builds));

  std::map<std::pair<long long, long long>, std::size_t> entry_of;
  for (std::size_t e = 0; e < s.history_first_id.size(); ++e)
    entry_of[{s.history_first_id[e], s.history_second_id[e]}] = e;
  const auto first = to_host_vector(list_.first);
  const auto second = to_host_vector(list_.second);
  std::vector<double> tangential(3 * first.size(), 0.0), warm(2 * first.size(), -1.0),
      vdw_normal(3 * first.size(), 0.0);
  std::vector<int> touching(first.size(), 0);  // pairs with history: the pair kernel clears them if apart
  std::size_t matched = 0;
  for (std::size_t p = 0; p < first.size(); ++p) {
    const auto it = entry_of.find({s.id[first[p]], s.id[second[p]]});
    if (it == entry_of.end()) continue;
    for (int k = 0; k < 3; ++k) {
      tangential[3 * p + k] = s.history_tangential[3 * it->second + k];
      vdw_normal[3 * p + k] = s.history_vdw_normal[3 * it->second + k];
    }
    warm[2 * p] = s.history_warm_start[2 * it->second];
    warm[2 * p + 1] = s.history_warm_start[2 * it->second + 1];
    touching[p] = 1;
    ++matched;
  }
  if (matched != entry_of.size())
    throw std::runtime_error("restart: " + std::to_string(entry_of.size() - matched) +
                             " contacts of the checkpoint are not in the rebuilt pair list (inconsistent checkpoint)");
  from_host_vector(pair_tangential_, tangential, "contact history");
  from_host_vector(pair_warm_start_, warm, "contact warm start");
  from_host_vector(pair_vdw_normal_, vdw_normal, "van der Waals warm start");
  from_host_vector(pair_touching_, touching, "contact flags");
  step_ = s.step;
  time_ = s.time;
  auto flags = Kokkos::create_mirror_view(solve_flag_totals_);
  flags(0) = s.iteration_cap_hits;
  flags(1) = s.deep_overlaps;
  Kokkos::deep_copy(solve_flag_totals_, flags);
  Kokkos::deep_copy(max_approach_speed_, s.max_approach_speed);
}

#define FLUIDIZE_INSTANTIATE(Space)                                      \
  template DemHostState DemSolver<Space>::export_state() const;          \
  template WorstOverlap DemSolver<Space>::worst_overlap() const;         \
  template void DemSolver<Space>::restart_from(const DemHostState&);
FLUIDIZE_FOR_EACH_BACKEND(FLUIDIZE_INSTANTIATE)
#undef FLUIDIZE_INSTANTIATE

}  // namespace fluidize
