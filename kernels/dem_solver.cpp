#include "kernels/dem_solver.hpp"

#include <algorithm>
#include <climits>
#include <stdexcept>

#include "core/backends.hpp"
#include "core/quaternion.hpp"
#include "kernels/ellipsoid_pair_forces.hpp"
#include "kernels/kick_and_drift.hpp"
#include "kernels/laws/contact_geometry.hpp"
#include "kernels/laws/ellipsoid.hpp"
#include "kernels/laws/rigid_rotation.hpp"
#include "kernels/laws/wall_contact.hpp"
#include "kernels/laws/wall_load.hpp"
#include "kernels/parallel/deterministic_sum.hpp"
#include "kernels/particle_order.hpp"
#include "kernels/sphere_pair_forces.hpp"

namespace fluidize {

namespace {

// Particles per chunk of the per-particle loops (kick and drift, gather), which hand chunks out
// dynamically: on a shared machine the cores do not run at one speed, and a static split left
// one thread of two waiting a tenth of a sphere step at the barrier (BENCHMARKS.md).
constexpr int particles_per_chunk = 128;

// A stored GP root of the pair (i, j) as the root of (j, i): s -> 1 - s. The markers outside
// (0, 1) (-1: cold start; 0: a sphere pair's unused roots) stay as they are.
KOKKOS_INLINE_FUNCTION double mirrored_root(double s) { return (s > 0 && s < 1) ? 1 - s : s; }

bool all_spheres(const std::vector<Shape>& shapes) {
  for (const Shape& s : shapes)
    if (!is_sphere(s)) return false;
  return true;
}

}  // namespace

template <class ExecSpace>
DemSolver<ExecSpace>::DemSolver(const DemParameters& params, const std::vector<Shape>& shapes,
                                ParticleState<memory_space> particles)
    : params_(params),
      shapes_(shapes),
      particles_(particles),
      law_(params.material),
      closed_form_spheres_(all_spheres(shapes)) {
  if (!(params.dt > 0)) throw std::invalid_argument("DEM time step must be positive");
  if (!(params.skin > 0)) throw std::invalid_argument("Verlet skin must be positive");
  timers_.enabled = Kokkos::SpaceAccessibility<Kokkos::HostSpace, memory_space>::accessible;
  const int n = particles_.size();
  bounding_radius_ = View<double*>("bounding_radius", n);
  sweep_radius_ = View<double*>("sweep_radius", n);
  wall_history_ = View<double* [wall_count][3]>("wall_history", n);
  walls_with_history_ = View<int*>("walls_with_history", n);
  wall_touching_ = View<int*>("wall_touching", n);
  wall_overlap_ratio_ = View<double*>("wall_overlap_ratio", n);
  wall_force_z_ = View<double* [2]>("wall_force_z", n);
  coordination_ = View<int*>("coordination", n);
  external_force_ = View<double* [3]>("external_force", n);
  solve_flag_totals_ = View<long long[2]>("solve_flag_totals");
  step_solve_flags_ = View<long long>("step_solve_flags");
  max_approach_speed_ = View<double>("max_approach_speed");
  shape_A_ = View<double* [6]>("shape_A", n);
  shape_Q_ = View<double* [6]>("shape_Q", n);
  angular_velocity_ = View<double* [3]>("angular_velocity", n);
  {
    // Per pair of shapes what the pair kernels would otherwise divide out per pair and step (the
    // effective mass alone was 2 % of a spheroid step).
    const int ns = shapes_.size();
    shape_pairs_ = View<ShapePair*>("shape_pairs", ns * ns);
    auto host = Kokkos::create_mirror_view(shape_pairs_);
    for (int a = 0; a < ns; ++a)
      for (int b = 0; b < ns; ++b) {
        const Shape &sa = shapes_.host(a), &sb = shapes_.host(b);
        const double ra = sa.semi_axes.x, rb = sb.semi_axes.x;
        host(a * ns + b) = {ra * rb / (ra + rb), effective_mass(sa, sb),
                            params_.vdw.cutoff_factor(sa.semi_axes, sb.semi_axes)};
      }
    Kokkos::deep_copy(shape_pairs_, host);
  }
  update_bounding_radii();
  for (const Shape& s : shapes) max_bounding_radius_ = std::max(max_bounding_radius_, s.bounding_radius);
  if (params.vdw.hamaker > 0) max_bounding_radius_ += 0.5 * params.vdw.h_max;  // as update_bounding_radii
}

template <class ExecSpace>
void DemSolver<ExecSpace>::update_shape_frames() {
  const OrientationFrames<memory_space> frames = orientation_frames();
  auto q = particles_.quaternion;
  auto L = particles_.angular_momentum;
  auto shape = particles_.shape;
  auto table = shapes_.device;
  Kokkos::parallel_for(
      "dem::shape_frames", Kokkos::RangePolicy<ExecSpace>(0, particles_.size()),
      KOKKOS_LAMBDA(const int i) { frames.store(i, load_quat(q, i), load3(L, i), table(shape(i))); });
}

// The gather keeps these bits as it writes the histories; a restart, which sets the histories
// directly, derives them here.
template <class ExecSpace>
void DemSolver<ExecSpace>::mark_walls_with_history() {
  auto history = wall_history_;
  auto bits = walls_with_history_;
  Kokkos::parallel_for(
      "dem::walls_with_history", Kokkos::RangePolicy<ExecSpace>(0, particles_.size()), KOKKOS_LAMBDA(const int i) {
        int with_history = 0;
        for (int w = 0; w < wall_count; ++w)
          if (history(i, w, 0) != 0 || history(i, w, 1) != 0 || history(i, w, 2) != 0) with_history |= 1 << w;
        bits(i) = with_history;
      });
}

template <class ExecSpace>
Kokkos::View<double* [6], typename ExecSpace::memory_space> DemSolver<ExecSpace>::support_matrices(
    View<const double* [4]> orientation) const {
  View<double* [6]> support(Kokkos::view_alloc(Kokkos::WithoutInitializing, "support_matrices"), particles_.size());
  auto shape = particles_.shape;
  auto table = shapes_.device;
  Kokkos::parallel_for(
      "dem::support_matrices", Kokkos::RangePolicy<ExecSpace>(0, particles_.size()), KOKKOS_LAMBDA(const int i) {
        store_symmetric(support, i, ellipsoid_frame(load_quat(orientation, i), table(shape(i)).semi_axes).Q);
      });
  return support;
}

template <class ExecSpace>
OrientationFrames<typename ExecSpace::memory_space> DemSolver<ExecSpace>::orientation_frames() const {
  // The closed-form sphere kernel reads no frames, and the wall contacts build theirs from the
  // same quaternion when a sphere is near a wall.
  return {shape_A_, shape_Q_, angular_velocity_, !closed_form_spheres_};
}

template <class ExecSpace>
void DemSolver<ExecSpace>::update_bounding_radii() {
  auto radius = bounding_radius_;
  auto sweep = sweep_radius_;
  auto shape = particles_.shape;
  auto table = shapes_.device;
  // Half the van der Waals range on each side: the list then holds every pair within h_max.
  const double reach = params_.vdw.hamaker > 0 ? 0.5 * params_.vdw.h_max : 0.0;
  Kokkos::parallel_for(
      "dem::bounding_radius", Kokkos::RangePolicy<ExecSpace>(0, particles_.size()), KOKKOS_LAMBDA(const int i) {
        const Shape& s = table(shape(i));
        radius(i) = s.bounding_radius + reach;
        sweep(i) = is_sphere(s) ? 0.0 : s.bounding_radius;
      });
}

template <class ExecSpace>
CandidateShapes<typename ExecSpace::memory_space> DemSolver<ExecSpace>::candidate_shapes() const {
  // Closed-form sphere systems store no shape matrices, and their bounding spheres are exact.
  if (closed_form_spheres_) return {};
  return {shape_Q_, particles_.quaternion, sweep_radius_, cohesion_range()};
}

template <class ExecSpace>
void DemSolver<ExecSpace>::initialize() {
  update_shape_frames();
  rebuild_pairs_if_needed(true);
  compute_pair_forces();
  gather_forces_and_walls(false);
}

template <class ExecSpace>
void DemSolver<ExecSpace>::step() {
  kick_and_drift();
  rebuild_pairs_if_needed(false);
  compute_pair_forces();
  gather_forces_and_walls(true);
  ++step_;
  time_ = static_cast<double>(step_) * params_.dt;
}

// The first half of velocity Verlet for one particle after the other: half kick, drift and free
// rotation, and the frames the force evaluation reads, in one pass over the particles.
template <class ExecSpace>
void DemSolver<ExecSpace>::kick_and_drift() {
  PhaseTimer<ExecSpace> t(timers_, timers_.integration);
  KickAndDrift<memory_space> kernel;
  kernel.dt = params_.dt;
  kernel.half_dt = 0.5 * params_.dt;
  kernel.box = params_.box;
  kernel.frames = orientation_frames();
  kernel.x = particles_.position;
  kernel.v = particles_.velocity;
  kernel.L = particles_.angular_momentum;
  kernel.f = particles_.force;
  kernel.torque = particles_.torque;
  kernel.q = particles_.quaternion;
  kernel.shape = particles_.shape;
  kernel.table = shapes_.device;
  kernel.num_particles = particles_.size();
#if FLUIDIZE_HOST_LANES
  if constexpr (Kokkos::SpaceAccessibility<Kokkos::HostSpace, memory_space>::accessible) {
    if (params_.host_simd) {
      using Grouped = typename KickAndDrift<memory_space>::Grouped;
      using Policy = Kokkos::RangePolicy<ExecSpace, Grouped, Kokkos::Schedule<Kokkos::Dynamic>>;
      Kokkos::parallel_for("dem::kick_and_drift_lanes",
                           Policy(0, kernel.num_groups()).set_chunk_size(particles_per_chunk / lanes::width), kernel);
      return;
    }
  }
#endif
  Kokkos::parallel_for("dem::kick_and_drift", Kokkos::RangePolicy<ExecSpace>(0, kernel.num_particles), kernel);
}

template <class ExecSpace>
void DemSolver<ExecSpace>::rebuild_pairs_if_needed(bool force_rebuild) {
  PhaseTimer<ExecSpace> t(timers_, timers_.broad_phase);
  // Either way the list's sweeps are then this step's (zero after a build).
  sweeps_current_ = true;
  if (!force_rebuild && list_.num_particles() == particles_.size() &&
      !list_.needs_rebuild(particles_.position, particles_.quaternion))
    return;
  if (!params_.spatial_sort) {
    rebuild_pairs(particles_.position, candidate_shapes());
    return;
  }
  // The grid of the list build itself (its cells are the pair cutoff wide).
  const CellGrid grid = make_cell_grid(params_.box, 2 * max_bounding_radius_ + params_.skin, particles_.size());
  const View<int*> old_index = order_by_cell<ExecSpace>(particles_.position, grid, order_bins_);
  reorder_particles(old_index);
  rebuild_pairs(particles_.position, candidate_shapes(), old_index);
}

template <class ExecSpace>
void DemSolver<ExecSpace>::reorder_particles(View<const int*> old_index) {
  if (!reordered_rows_made_) {
    reordered_rows_ = make_row_set(particles_.id, particles_.shape, particles_.position, particles_.velocity,
                                   particles_.quaternion, particles_.angular_momentum, particles_.force, particles_.torque,
                                   wall_history_, walls_with_history_, wall_touching_, wall_overlap_ratio_, wall_force_z_,
                                   coordination_, external_force_);
    reordered_rows_made_ = true;
  }
  reorder_row_set<ExecSpace>(reordered_rows_, old_index);
  // Functions of the state above: recomputed, the same bits as moved.
  update_bounding_radii();
  update_shape_frames();
}

template <class ExecSpace>
void DemSolver<ExecSpace>::rebuild_pairs(View<const double* [3]> from_positions,
                                         const CandidateShapes<memory_space>& shapes, View<const int*> old_index) {
  // Keep the old list and its history so touching pairs carry their tangential spring. After a
  // reorder, old_index maps the particles to the indices the old list knew them by; a pair the
  // old half list held as (j, i) has its history seen from the other side.
  const auto old_offsets = list_.offsets;
  const auto old_second = list_.second;
  const auto old_tangential = pair_tangential_;
  const auto old_warm = pair_warm_start_;
  const auto old_vdw_normal = pair_vdw_normal_;
  const bool had_list = list_.num_particles() == particles_.size() && old_offsets.extent(0) > 0;

  list_.build(from_positions, bounding_radius_, params_.box, params_.skin, shapes);
  const int np = list_.num_pairs();
  pair_force_ = View<double* [3]>("pair_force", np);
  pair_torque_i_ = View<double* [3]>("pair_torque_i", np);
  pair_torque_j_ = View<double* [3]>("pair_torque_j", np);
  pair_tangential_ = View<double* [3]>("pair_tangential", np);
  pair_warm_start_ = View<double* [2]>("pair_warm_start", np);
  pair_vdw_normal_ = View<double* [3]>("pair_vdw_normal", np);
  pair_vdw_force_ = View<double* [3]>("pair_vdw_force", cohesion_range() > 0 ? np : 0);
  pair_cohesive_ = View<int*>("pair_cohesive", np);
  pair_overlap_ = View<double*>("pair_overlap", np);
  pair_touching_ = View<int*>("pair_touching", np);

  auto first = list_.first;
  auto second = list_.second;
  auto tangential = pair_tangential_;
  auto warm = pair_warm_start_;
  auto vdw_normal = pair_vdw_normal_;
  auto touching = pair_touching_;
  const bool reordered = old_index.extent(0) > 0;
  Kokkos::parallel_for(
      "dem::carry_history", Kokkos::RangePolicy<ExecSpace>(0, np), KOKKOS_LAMBDA(const int p) {
        warm(p, 0) = warm(p, 1) = -1;
        if (!had_list) return;
        const int a = reordered ? old_index(first(p)) : first(p);
        const int b = reordered ? old_index(second(p)) : second(p);
        const bool mirrored = b < a;
        const int owner = mirrored ? b : a, partner = mirrored ? a : b;
        for (int q = old_offsets(owner); q < old_offsets(owner + 1); ++q) {
          if (old_second(q) != partner) continue;
          // Seen from the other particle: the slip and the common normal change sign, and the GP
          // curve's parameter s becomes 1 - s, so the two roots swap. 0 - x, not -x: an empty
          // history must stay +0, as a restart (which stores only non-zero history) rebuilds it.
          for (int k = 0; k < 3; ++k) tangential(p, k) = mirrored ? 0.0 - old_tangential(q, k) : old_tangential(q, k);
          for (int k = 0; k < 3; ++k) vdw_normal(p, k) = mirrored ? 0.0 - old_vdw_normal(q, k) : old_vdw_normal(q, k);
          warm(p, 0) = mirrored ? mirrored_root(old_warm(q, 1)) : old_warm(q, 0);
          warm(p, 1) = mirrored ? mirrored_root(old_warm(q, 0)) : old_warm(q, 1);
          touching(p) = 1;  // so the pair kernel clears the carried history if it is apart now
          return;
        }
      });
}

template <class ExecSpace>
void DemSolver<ExecSpace>::compute_pair_forces() {
  PhaseTimer<ExecSpace> t(timers_, timers_.narrow_phase);
  if (closed_form_spheres_)
    compute_sphere_pair_forces();
  else
    compute_ellipsoid_pair_forces();
}

template <class ExecSpace>
PairKernelInputs<typename ExecSpace::memory_space> DemSolver<ExecSpace>::pair_kernel_inputs() const {
  PairKernelInputs<memory_space> in(law_);
  in.box = params_.box;
  in.dt = params_.dt;
  in.num_pairs = list_.num_pairs();
  in.first = list_.first;
  in.second = list_.second;
  in.x = particles_.position;
  in.v = particles_.velocity;
  in.omega = angular_velocity_;
  in.shape = particles_.shape;
  in.table = shapes_.device;
  in.shape_pairs = shape_pairs_;
  in.num_shapes = shapes_.size();
  in.record = {pair_force_,      pair_torque_i_,      pair_torque_j_, pair_tangential_,
               pair_warm_start_, pair_overlap_, pair_touching_};
  in.approach = {max_approach_speed_};
  return in;
}

template <class ExecSpace>
void DemSolver<ExecSpace>::compute_sphere_pair_forces() {
  SpherePairForces<memory_space> kernel(pair_kernel_inputs());
  kernel.vdw = params_.vdw;
  kernel.cohesive = pair_cohesive_;
  kernel.vdw_force = pair_vdw_force_;
#if FLUIDIZE_HOST_LANES
  if constexpr (Kokkos::SpaceAccessibility<Kokkos::HostSpace, memory_space>::accessible) {
    if (params_.host_simd) {
      using Chunked = typename SpherePairForces<memory_space>::Chunked;
      using Policy = Kokkos::RangePolicy<ExecSpace, Chunked, Kokkos::Schedule<Kokkos::Dynamic>>;
      Kokkos::parallel_for("dem::sphere_pair_forces_lanes", Policy(0, kernel.num_chunks()), kernel);
      return;
    }
  }
#endif
  Kokkos::parallel_for("dem::sphere_pair_forces",
                       Kokkos::RangePolicy<ExecSpace, Kokkos::Schedule<Kokkos::Dynamic>>(0, kernel.num_pairs), kernel);
}

template <class ExecSpace>
bool DemSolver<ExecSpace>::can_prove_apart() const {
  return list_.gap_bound.extent(0) == static_cast<std::size_t>(list_.num_pairs()) &&
         list_.surface_sweep.extent(0) == static_cast<std::size_t>(particles_.size());
}

// Apart beyond the van der Waals range; the margin (a millionth of the largest bounding radius)
// keeps rounding and the GP solve's tolerance on the apart side.
template <class ExecSpace>
ApartTest<typename ExecSpace::memory_space> DemSolver<ExecSpace>::apart_test() const {
  return {list_.gap_bound, list_.surface_sweep, cohesion_range() + 1e-6 * max_bounding_radius_};
}

template <class ExecSpace>
int DemSolver<ExecSpace>::pairs_proven_apart() const {
  if (!can_prove_apart()) return 0;
  const ApartTest<memory_space> test = apart_test();
  auto first = list_.first;
  auto second = list_.second;
  auto touching = pair_touching_;
  auto cohesive = pair_cohesive_;
  int count = 0;
  Kokkos::parallel_reduce(
      "dem::pairs_proven_apart", Kokkos::RangePolicy<ExecSpace>(0, list_.num_pairs()),
      KOKKOS_LAMBDA(const int p, int& n) {
        if (touching(p) == 0 && cohesive(p) == 0 && test.proves_apart(p, first(p), second(p))) ++n;
      },
      count);
  return count;
}

template <class ExecSpace>
void DemSolver<ExecSpace>::compute_ellipsoid_pair_forces() {
  EllipsoidPairForces<memory_space> kernel(pair_kernel_inputs());
  kernel.vdw = params_.vdw;
  kernel.exact_normal = params_.contact_normal == ContactNormal::minimum_translation;
  kernel.shape_A = shape_A_;
  kernel.shape_Q = shape_Q_;
  kernel.vdw_normal = pair_vdw_normal_;
  kernel.vdw_force = pair_vdw_force_;
  kernel.cohesive = pair_cohesive_;
  // The sweeps are this step's, so they serve one evaluation.
  kernel.skip_apart = params_.skip_apart_pairs && sweeps_current_ && can_prove_apart();
  kernel.apart_test = apart_test();
  sweeps_current_ = false;
  // The reduction counts narrow-phase iteration-cap hits (low 32 bits) and deep overlaps
  // (high bits) in the same pass, into a device scalar: nothing waits for it.
  const View<long long> packed_flags = step_solve_flags_;
  bool in_lanes = false;
#if FLUIDIZE_HOST_LANES
  if constexpr (Kokkos::SpaceAccessibility<Kokkos::HostSpace, memory_space>::accessible) {
    if (params_.host_simd) {
      using Chunked = typename EllipsoidPairForces<memory_space>::Chunked;
      using Policy = Kokkos::RangePolicy<ExecSpace, Chunked, Kokkos::Schedule<Kokkos::Dynamic>>;
      Kokkos::parallel_reduce("dem::pair_forces_lanes", Policy(0, kernel.num_chunks()), kernel, packed_flags);
      in_lanes = true;
    }
  }
#endif
  if (!in_lanes) {
    using OnePair = typename EllipsoidPairForces<memory_space>::OnePair;
    using Policy = Kokkos::RangePolicy<ExecSpace, OnePair, Kokkos::Schedule<Kokkos::Dynamic>>;
    Kokkos::parallel_reduce("dem::pair_forces", Policy(0, kernel.num_pairs), kernel, packed_flags);
  }
  const View<long long[2]> totals = solve_flag_totals_;
  if constexpr (Kokkos::SpaceAccessibility<Kokkos::HostSpace, memory_space>::accessible) {
    // A host backend's reduction has run to its end on return: add here, no launch (a one-item
    // kernel costs a fork and join of the thread team, 4 % of a small bed's step).
    totals(0) += packed_flags() & 0xffffffffLL;
    totals(1) += packed_flags() >> 32;
  } else {
    Kokkos::parallel_for(
        "dem::count_solve_flags", Kokkos::RangePolicy<ExecSpace>(0, 1), KOKKOS_LAMBDA(int) {
          totals(0) += packed_flags() & 0xffffffffLL;
          totals(1) += packed_flags() >> 32;
        });
  }
}

template <class ExecSpace>
double DemSolver<ExecSpace>::max_approach_speed() const {
  auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), max_approach_speed_);
  return host();
}

template <class ExecSpace>
std::array<long long, 2> DemSolver<ExecSpace>::solve_flag_totals() const {
  auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solve_flag_totals_);
  return {host(0), host(1)};
}

// With finish_kick, each particle's second half kick follows its force sum in the same pass.
template <class ExecSpace>
void DemSolver<ExecSpace>::gather_forces_and_walls(bool finish_kick) {
  PhaseTimer<ExecSpace> t(timers_, timers_.forces);
  const double half_dt = 0.5 * params_.dt;
  const WallSet walls = make_walls(params_.box);
  const Vec3 g = params_.gravity;
  const double dt = params_.dt;
  const HertzMindlin law = law_;
  auto offsets = list_.offsets;
  auto reverse_offsets = list_.reverse_offsets;
  auto reverse_pair = list_.reverse_pair;
  auto pair_force = pair_force_;
  auto pair_torque_i = pair_torque_i_;
  auto pair_torque_j = pair_torque_j_;
  auto pair_touching = pair_touching_;
  auto x = particles_.position;
  auto v = particles_.velocity;
  auto f = particles_.force;
  auto torque = particles_.torque;
  auto L = particles_.angular_momentum;
  auto shape = particles_.shape;
  auto table = shapes_.device;
  auto wall_history = wall_history_;
  auto walls_with_history = walls_with_history_;
  auto wall_touching = wall_touching_;
  auto wall_overlap_ratio = wall_overlap_ratio_;
  auto wall_force_z = wall_force_z_;
  auto coordination = coordination_;
  auto shape_A = shape_A_;
  auto shape_Q = shape_Q_;
  auto omega = angular_velocity_;
  auto external = external_force_;
  // Wall cohesion: the sphere-plane van der Waals law for every particle within h_max of a wall,
  // touching or not; it has no history, so it adds nothing to a checkpoint.
  const VanDerWaals vdw = params_.vdw;
  const bool wall_cohesion = params_.wall_cohesion && vdw.hamaker > 0 && vdw.h_max > 0;
  const double wall_range = wall_cohesion ? vdw.h_max : 0.0;
  const ApproachMonitor<memory_space> approach{max_approach_speed_};
  // Each particle's sum is the same whichever thread makes it, so the chunks may go anywhere.
  Kokkos::parallel_for(
      "dem::walls_and_gather",
      Kokkos::RangePolicy<ExecSpace, Kokkos::Schedule<Kokkos::Dynamic>>(0, particles_.size())
          .set_chunk_size(particles_per_chunk),
      KOKKOS_LAMBDA(const int i) {
        const Shape& s = table(shape(i));
        Vec3 fi = s.mass * g + load3(external, i);
        Vec3 ti{};
        int contacts = 0;
        // Pair sums in a fixed order: own pairs, then pairs where i is the second member.
        for (int p = offsets(i); p < offsets(i + 1); ++p) {
          fi += load3(pair_force, p);
          ti += load3(pair_torque_i, p);
          contacts += pair_touching(p);
        }
        for (int k = reverse_offsets(i); k < reverse_offsets(i + 1); ++k) {
          const int p = reverse_pair(k);
          fi -= load3(pair_force, p);
          ti += load3(pair_torque_j, p);
          contacts += pair_touching(p);
        }
        coordination(i) = contacts;

        const Vec3 c = load3(x, i);
        const Vec3 wi = load3(omega, i);
        const bool sphere = is_sphere(s);
        int touching_walls = 0;
        double worst = 0;
        double floor_z = 0, walls_z = 0;
        // Most particles are out of every wall's reach and hold no history at any; for them the
        // loop below would add +0 loads (no sum changes) and write nothing, and reading the
        // histories to learn that was the larger part of its cost: the bits say it.
        const int had_history = walls_with_history(i);
        bool near_walls = had_history != 0;
        for (int w = 0; w < wall_count; ++w)
          near_walls |= walls.active[w] && dot(c - walls.point[w], walls.normal[w]) < s.bounding_radius + wall_range;
        int with_history = 0;
        for (int w = 0; near_walls && w < wall_count; ++w) {
          Vec3 from_wall{};
          const Vec3 history{wall_history(i, w, 0), wall_history(i, w, 1), wall_history(i, w, 2)};
          Vec3 updated{};
          if (walls.active[w] && dot(c - walls.point[w], walls.normal[w]) < s.bounding_radius + wall_range) {
            // A sphere needs no frame at a wall (closed-form systems store none), in any system,
            // so a sphere moves alike with or without spheroids beside it.
            const WallContact wc =
                sphere ? sphere_wall_contact(c, s.semi_axes.x, walls.point[w], walls.normal[w])
                          : detect_wall_contact(c, EllipsoidFrame{load_symmetric(shape_A, i), load_symmetric(shape_Q, i)},
                                                walls.point[w], walls.normal[w]);
            const WallLoad load = wall_load(law, vdw, wall_cohesion, wc, s, load3(v, i), wi, history, dt);
            from_wall = load.force;
            updated = load.tangential;
            if (load.touching) {
              approach.note(load.approach_speed);
              ti += load.contact_torque;
              ++touching_walls;
              worst = max_with(worst, load.overlap_ratio);
            }
            if (wall_cohesion) ti += load.cohesion_torque;
          }
          fi += from_wall;
          walls_z += from_wall.z;
          if (w == wall_z_lo) floor_z = from_wall.z;
          // Written only when it changes: most particles touch no wall, and rewriting their zeros
          // was a fifth of the gather's memory traffic.
          if (updated.x != history.x || updated.y != history.y || updated.z != history.z)
            for (int k = 0; k < 3; ++k) wall_history(i, w, k) = updated[k];
          if (updated.x != 0 || updated.y != 0 || updated.z != 0) with_history |= 1 << w;
        }
        if (with_history != had_history) walls_with_history(i) = with_history;
        wall_touching(i) = touching_walls;
        wall_overlap_ratio(i) = worst;
        wall_force_z(i, 0) = floor_z;
        wall_force_z(i, 1) = walls_z;
        store3(f, i, fi);
        store3(torque, i, ti);
        if (finish_kick) {
          store3(v, i, half_kick(load3(v, i), fi, half_dt, s.mass));
          store3(L, i, load3(L, i) + half_dt * ti);
        }
      });
}

namespace {

// What the diagnostics take from each particle, in one pass: sums (in index order, so their
// bits do not depend on the thread count), extremes and counts.
struct ParticleTally {
  double kinetic_energy = 0, floor_force_z = 0, wall_force_z = 0, momentum_z = 0;
  double max_speed = 0, max_wall_overlap = 0;
  int wall_contacts = 0, outside = 0;
  int first_non_finite = INT_MAX;  // the lowest index with a non-finite state
  KOKKOS_INLINE_FUNCTION void add(const ParticleTally& o) {
    kinetic_energy += o.kinetic_energy;
    floor_force_z += o.floor_force_z;
    wall_force_z += o.wall_force_z;
    momentum_z += o.momentum_z;
    max_speed = kx::fmax(max_speed, o.max_speed);
    max_wall_overlap = kx::fmax(max_wall_overlap, o.max_wall_overlap);
    wall_contacts += o.wall_contacts;
    outside += o.outside;
    first_non_finite = o.first_non_finite < first_non_finite ? o.first_non_finite : first_non_finite;
  }
};

// And from each pair of the list.
struct PairTally {
  int contacts = 0, cohesive = 0;
  double max_overlap = 0;
  KOKKOS_INLINE_FUNCTION void add(const PairTally& o) {
    contacts += o.contacts;
    cohesive += o.cohesive;
    max_overlap = kx::fmax(max_overlap, o.max_overlap);
  }
};

}  // namespace

template <class ExecSpace>
DemDiagnostics DemSolver<ExecSpace>::diagnostics() {
  const int n = particles_.size();
  const Box box = params_.box;
  auto x = particles_.position;
  auto v = particles_.velocity;
  auto q = particles_.quaternion;
  auto L = particles_.angular_momentum;
  auto f = particles_.force;
  auto torque = particles_.torque;
  auto shape = particles_.shape;
  auto table = shapes_.device;
  auto wall_touching = wall_touching_;
  auto wall_overlap_ratio = wall_overlap_ratio_;
  auto wall_force_z = wall_force_z_;
  const ParticleTally pt = deterministic_reduce<ExecSpace, ParticleTally>(
      "dem::particle_diagnostics", n, KOKKOS_LAMBDA(const int i) {
        ParticleTally t;
        const Shape& s = table(shape(i));
        const Vec3 vi = load3(v, i);
        const Vec3 w = angular_velocity_space(load_quat(q, i), load3(L, i), s.inertia);
        t.kinetic_energy = 0.5 * s.mass * norm2(vi) + 0.5 * dot(w, load3(L, i));
        t.floor_force_z = wall_force_z(i, 0);
        t.wall_force_z = wall_force_z(i, 1);
        t.momentum_z = s.mass * vi.z;
        t.max_speed = norm(vi);
        t.max_wall_overlap = wall_overlap_ratio(i);
        t.wall_contacts = wall_touching(i);
        const Vec3 p = load3(x, i);
        const bool inside = p.x >= box.lo.x && p.x <= box.hi.x && p.z >= box.lo.z && p.z <= box.hi.z &&
                            (box.periodic_y || (p.y >= box.lo.y && p.y <= box.hi.y));
        t.outside = inside ? 0 : 1;
        bool finite = kx::isfinite(q(i, 3));
        for (int k = 0; k < 3; ++k)
          finite = finite && kx::isfinite(x(i, k)) && kx::isfinite(v(i, k)) && kx::isfinite(f(i, k)) &&
                   kx::isfinite(L(i, k)) && kx::isfinite(torque(i, k)) && kx::isfinite(q(i, k));
        if (!finite) t.first_non_finite = i;
        return t;
      });
  auto touching = pair_touching_;
  auto cohesive = pair_cohesive_;
  auto overlap = pair_overlap_;
  auto first = list_.first;
  auto second = list_.second;
  const PairTally pairs = deterministic_reduce<ExecSpace, PairTally>(
      "dem::pair_diagnostics", list_.num_pairs(), KOKKOS_LAMBDA(const int p) {
        PairTally t;
        t.contacts = touching(p);
        t.cohesive = cohesive(p);
        t.max_overlap = overlap_ratio(overlap(p), table(shape(first(p))), table(shape(second(p))));
        return t;
      });
  DemDiagnostics d;
  d.kinetic_energy = pt.kinetic_energy;
  d.max_speed = pt.max_speed;
  d.floor_force_z = pt.floor_force_z;
  d.wall_force_z = pt.wall_force_z;
  d.momentum_z = pt.momentum_z;
  d.wall_contacts = pt.wall_contacts;
  d.outside_domain = pt.outside;
  d.first_non_finite = pt.first_non_finite < n ? pt.first_non_finite : -1;
  d.contacts = pairs.contacts;
  d.cohesive_pairs = pairs.cohesive;
  d.max_overlap_ratio = pairs.max_overlap > pt.max_wall_overlap ? pairs.max_overlap : pt.max_wall_overlap;
  const std::array<long long, 2> flags = solve_flag_totals();
  d.iteration_cap_hits = flags[0];
  d.deep_overlaps = flags[1];
  d.max_approach_speed = max_approach_speed();
  return d;
}

#define FLUIDIZE_INSTANTIATE(Space) template class DemSolver<Space>;
FLUIDIZE_FOR_EACH_BACKEND(FLUIDIZE_INSTANTIATE)
#undef FLUIDIZE_INSTANTIATE

}  // namespace fluidize
