#include "apps/dem_checkpoint.hpp"

#include <stdexcept>

#include "core/quaternion.hpp"

namespace fluidize {

namespace {

std::vector<int> to_int(const std::vector<long long>& v) { return {v.begin(), v.end()}; }

}  // namespace

// 2: two narrow-phase warm-start roots per contact (1 had only s_i).
// 3: the van der Waals gap solve's warm-start normal per pair.
constexpr long long checkpoint_format = 4;

Checkpoint to_checkpoint(const DemHostState& s) {
  Checkpoint c;
  c.int_attributes["format_version"] = checkpoint_format;
  c.int_attributes["step"] = s.step;
  c.real_attributes["time"] = s.time;
  c.int_attributes["iteration_cap_hits"] = s.iteration_cap_hits;
  c.int_attributes["deep_overlaps"] = s.deep_overlaps;
  c.int_attributes["list_builds"] = s.list_builds;
  c.real_attributes["max_approach_speed"] = s.max_approach_speed;
  c.int_arrays["id"] = s.id;
  c.int_arrays["shape"] = {s.shape.begin(), s.shape.end()};
  c.real_arrays["position"] = s.position;
  c.real_arrays["velocity"] = s.velocity;
  c.real_arrays["quaternion"] = s.quaternion;
  c.real_arrays["angular_momentum"] = s.angular_momentum;
  c.real_arrays["force"] = s.force;
  c.real_arrays["torque"] = s.torque;
  c.real_arrays["reference_position"] = s.reference_position;
  c.real_arrays["reference_quaternion"] = s.reference_quaternion;
  c.int_arrays["history_first_id"] = s.history_first_id;
  c.int_arrays["history_second_id"] = s.history_second_id;
  c.real_arrays["history_tangential"] = s.history_tangential;
  c.real_arrays["history_warm_start"] = s.history_warm_start;
  c.real_arrays["history_vdw_normal"] = s.history_vdw_normal;
  c.real_arrays["wall_history"] = s.wall_history;
  return c;
}

DemHostState from_checkpoint(const Checkpoint& c) {
  DemHostState s;
  s.step = checkpoint_entry(c.int_attributes, "step");
  s.time = checkpoint_entry(c.real_attributes, "time");
  s.iteration_cap_hits = checkpoint_entry(c.int_attributes, "iteration_cap_hits");
  s.deep_overlaps = checkpoint_entry(c.int_attributes, "deep_overlaps");
  s.list_builds = checkpoint_entry(c.int_attributes, "list_builds");
  // Older checkpoints did not monitor it: the restart starts monitoring afresh.
  const auto approach = c.real_attributes.find("max_approach_speed");
  s.max_approach_speed = approach == c.real_attributes.end() ? 0.0 : approach->second;
  s.id = checkpoint_entry(c.int_arrays, "id");
  s.shape = to_int(checkpoint_entry(c.int_arrays, "shape"));
  s.position = checkpoint_entry(c.real_arrays, "position");
  s.velocity = checkpoint_entry(c.real_arrays, "velocity");
  s.quaternion = checkpoint_entry(c.real_arrays, "quaternion");
  s.angular_momentum = checkpoint_entry(c.real_arrays, "angular_momentum");
  s.force = checkpoint_entry(c.real_arrays, "force");
  s.torque = checkpoint_entry(c.real_arrays, "torque");
  s.reference_position = checkpoint_entry(c.real_arrays, "reference_position");
  s.history_first_id = checkpoint_entry(c.int_arrays, "history_first_id");
  s.history_second_id = checkpoint_entry(c.int_arrays, "history_second_id");
  s.history_tangential = checkpoint_entry(c.real_arrays, "history_tangential");
  s.history_warm_start = checkpoint_entry(c.real_arrays, "history_warm_start");
  s.wall_history = checkpoint_entry(c.real_arrays, "wall_history");
  const auto version = c.int_attributes.find("format_version");
  const long long format = version == c.int_attributes.end() ? 1 : version->second;
  if (format > checkpoint_format)
    throw std::runtime_error("checkpoint: format " + std::to_string(format) + " is newer than this Fluidize reads (" +
                             std::to_string(checkpoint_format) + ")");
  if (format >= 3) {
    s.history_vdw_normal = checkpoint_entry(c.real_arrays, "history_vdw_normal");
  } else {  // no cohesion history: the gap solves start cold
    s.history_vdw_normal.assign(3 * s.history_first_id.size(), 0.0);
  }
  // Before format 4 the list had no orientation reference: the restart takes the current one
  // (a valid list, not the interrupted run's bits).
  if (format >= 4) s.reference_quaternion = checkpoint_entry(c.real_arrays, "reference_quaternion");
  if (format == 1) {  // only s_i was kept: the s_j solve starts cold
    std::vector<double> both;
    for (double w : s.history_warm_start) both.insert(both.end(), {w, -1.0});
    s.history_warm_start = both;
  }
  const std::size_t n = s.id.size();
  if (s.position.size() != 3 * n || s.quaternion.size() != 4 * n || s.shape.size() != n ||
      (!s.reference_quaternion.empty() && s.reference_quaternion.size() != 4 * n))
    throw std::runtime_error("checkpoint: particle arrays disagree in length");
  if (s.history_second_id.size() != s.history_first_id.size() ||
      s.history_tangential.size() != 3 * s.history_first_id.size() ||
      s.history_warm_start.size() != 2 * s.history_first_id.size() ||
      s.history_vdw_normal.size() != 3 * s.history_first_id.size())
    throw std::runtime_error("checkpoint: contact history arrays disagree in length");
  return s;
}

std::vector<int> host_coordination(const DemSolver<Kokkos::DefaultExecutionSpace>& solver) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.coordination());
  return {h.data(), h.data() + h.extent(0)};
}

ParticleSnapshot make_snapshot(const DemHostState& s, const std::vector<Shape>& shapes,
                               const std::vector<int>& coordination) {
  ParticleSnapshot snap;
  snap.time = s.time;
  snap.step = s.step;
  snap.id = s.id;
  snap.shape = s.shape;
  snap.position = s.position;
  snap.quaternion = s.quaternion;
  snap.velocity = s.velocity;
  snap.force = s.force;
  snap.torque = s.torque;
  snap.coordination = coordination;
  const std::size_t n = s.id.size();
  snap.semi_axes.resize(3 * n);
  snap.angular_velocity.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const Shape& sh = shapes[s.shape[i]];
    const Quat q{s.quaternion[4 * i], s.quaternion[4 * i + 1], s.quaternion[4 * i + 2], s.quaternion[4 * i + 3]};
    const Vec3 L{s.angular_momentum[3 * i], s.angular_momentum[3 * i + 1], s.angular_momentum[3 * i + 2]};
    const Vec3 Lb = rotate_inverse(q, L);
    const Vec3 w = rotate(q, Vec3{Lb.x / sh.inertia.x, Lb.y / sh.inertia.y, Lb.z / sh.inertia.z});
    for (int k = 0; k < 3; ++k) {
      snap.semi_axes[3 * i + k] = sh.semi_axes[k];
      snap.angular_velocity[3 * i + k] = w[k];
    }
  }
  return snap;
}

}  // namespace fluidize
