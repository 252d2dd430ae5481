#pragma once
// The DEM time step for spheroids, reading like the physics:
//   kick (half) + drift (positions, free rotation) -> bin (rebuild the pair list on the skin
//   criterion, carrying contact history) -> detect + contact forces per pair -> walls + gather
//   per particle in a fixed order + kick (half).
// Each pair is computed once into a pair buffer and summed per particle without atomics, so the
// same input gives bitwise the same result on any thread count.
#include <Kokkos_Core.hpp>
#include <array>
#include <string>
#include <vector>

#include "core/domain.hpp"
#include "core/material.hpp"
#include "core/particles.hpp"
#include "kernels/box_walls.hpp"
#include "kernels/laws/contact_normal.hpp"
#include "kernels/laws/hertz_mindlin.hpp"
#include "kernels/laws/van_der_waals.hpp"
#include "kernels/neighbor_list.hpp"
#include "kernels/orientation_frames.hpp"
#include "kernels/pair_record.hpp"
#include "kernels/particle_order.hpp"
#include "kernels/step_timers.hpp"

namespace fluidize {

struct DemParameters {
  Box box;
  Material material;
  Vec3 gravity{0, 0, -9.81};
  double dt = 0;
  double skin = 0;  // Verlet skin [m]
  ContactNormal contact_normal = ContactNormal::geometric_potential;  // ellipsoid pairs only
  // Relabel the particles cell by cell at each pair-list build, for memory locality
  // (kernels/particle_order.hpp). Indices then change during a run: follow particles by id.
  bool spatial_sort = true;
  VanDerWaals vdw;  // particle-particle cohesion; hamaker = 0 (default) switches it off
  bool wall_cohesion = true;  // with vdw on, the flat walls attract too (sphere-plane law, no history)
  // Host backends: treat contacts and particles several at a time in SIMD lanes (core/lanes.hpp),
  // with the scalar code's bits; false runs the scalar code (the tests compare the two).
  bool host_simd = true;
  // Spheroid pair kernel: leave unread the pairs that the list's build-time gap, less how far the
  // particles moved and turned since, proves apart (the same trajectory; the tests compare).
  bool skip_apart_pairs = true;
};

// What a guard or a measurement needs after a step, reduced on the device.
struct DemDiagnostics {
  double kinetic_energy = 0;        // translational + rotational [J]
  double max_speed = 0;             // [m/s]
  int contacts = 0;                 // touching particle pairs
  int cohesive_pairs = 0;           // pairs held only by van der Waals (gap in (0, h_max))
  int wall_contacts = 0;
  // Vertical force the walls exert on the particles [N], floor alone and all walls together
  // (the side walls' share is friction): with the gas force, it closes the bed's momentum balance.
  double floor_force_z = 0;
  double wall_force_z = 0;
  double momentum_z = 0;            // sum of m v_z [kg m/s]
  double max_overlap_ratio = 0;     // largest overlap / smaller d_p over pairs and walls
  int outside_domain = 0;           // centres outside the box (counted, never dropped)
  long long iteration_cap_hits = 0; // cumulative narrow-phase pairs that hit the Newton cap
  long long deep_overlaps = 0;      // cumulative pairs with a centre inside the other particle
  double max_approach_speed = 0;    // largest normal approach speed of touching surfaces so far [m/s]
  int first_non_finite = -1;        // a particle with a non-finite x, v, f, q, L or torque, or -1
};

// Everything needed to continue a run bitwise: the particle state, the pair list's reference
// positions, and the contact history keyed by (id_i, id_j).
// The deepest contact of the last force evaluation, for a guard's message.
struct WorstOverlap {
  double ratio = 0;       // overlap / smaller d_p
  long long id_i = -1;    // particle ids; id_j = -1 for a wall
  long long id_j = -1;
};

struct DemHostState {
  long long step = 0;
  double time = 0;
  std::vector<long long> id;
  std::vector<int> shape;
  std::vector<double> position, velocity, quaternion, angular_momentum, force, torque;
  std::vector<double> reference_position;  // positions at the last pair-list build
  std::vector<double> reference_quaternion;  // orientations then (lists pruned by shape), else empty
  std::vector<long long> history_first_id, history_second_id;  // one entry per touching pair
  std::vector<double> history_tangential;  // 3 per entry
  std::vector<double> history_warm_start;  // 2 per entry (s_i, s_j)
  std::vector<double> history_vdw_normal;  // 3 per entry: warm start of the gap solve
  std::vector<double> wall_history;        // wall_count * 3 per particle
  long long iteration_cap_hits = 0, deep_overlaps = 0, list_builds = 0;
  double max_approach_speed = 0;  // [m/s], DemSolver::max_approach_speed
};

template <class ExecSpace>
class DemSolver {
 public:
  using memory_space = typename ExecSpace::memory_space;
  template <class T>
  using View = Kokkos::View<T, memory_space>;

  DemSolver(const DemParameters& params, const std::vector<Shape>& shapes, ParticleState<memory_space> particles);

  // Forces at the current state, so the first kick has them; call once before the first step
  // (restart_from does it too).
  void initialize();
  void step();
  void restart_from(const DemHostState& state);

  DemDiagnostics diagnostics();
  DemHostState export_state() const;
  WorstOverlap worst_overlap() const;

  ParticleState<memory_space>& particles() { return particles_; }
  const ParticleState<memory_space>& particles() const { return particles_; }
  const ShapeTable<memory_space>& shapes() const { return shapes_; }
  const DemParameters& parameters() const { return params_; }
  const StepTimers& timers() const { return timers_; }
  void reset_timers() {
    const bool enabled = timers_.enabled;
    timers_ = StepTimers{};
    timers_.enabled = enabled;
  }
  // Phase timing fences after each phase; on by default on host backends, off on devices.
  void set_phase_timing(bool on) { timers_.enabled = on; }
  int num_candidate_pairs() const { return list_.num_pairs(); }
  // Candidates neither touching nor cohesive that the list proves apart at the latest rebuild
  // check: the spheroid pair kernel's next evaluation leaves them unread (0 for closed-form
  // spheres, whose kernel tests every candidate).
  int pairs_proven_apart() const;
  View<int*> coordination() const { return coordination_; }
  // A force per particle [N] (n x 3, zero at start) that every force evaluation adds, e.g. the
  // particle-fluid force, held fixed over the DEM sub-steps of a gas step. Write into it.
  View<double* [3]> external_force() const { return external_force_; }
  // The largest normal approach speed of touching surfaces (pairs and walls) since the start of
  // the run, kept through restarts [m/s]; reads a device scalar back.
  double max_approach_speed() const;
  long long step_count() const { return step_; }
  double time() const { return time_; }
  int list_builds() const { return list_.builds(); }
  // The pair list and what the last force evaluation left per pair (analysis and output).
  PairState<memory_space> pair_state() const {
    return {list_.num_pairs(), list_.first,  list_.second,   list_.offsets, list_.reverse_offsets,
            list_.reverse_pair, pair_touching_, pair_cohesive_, pair_force_,  pair_vdw_force_};
  }

  // The phases of step(), public only because nvcc allows no device lambda in a private
  // member function; call step() rather than these.
  void kick_and_drift();
  void rebuild_pairs_if_needed(bool force_rebuild);
  // old_index: after reorder_particles, the map new index -> index the current list knows.
  // shapes: what the list prunes with (candidate_shapes(), or a restart's reference state).
  void rebuild_pairs(View<const double* [3]> from_positions, const CandidateShapes<memory_space>& shapes,
                     View<const int*> old_index = {});
  CandidateShapes<memory_space> candidate_shapes() const;
  // Q = A^-1 of every particle at the given orientations.
  View<double* [6]> support_matrices(View<const double* [4]> orientation) const;
  void reorder_particles(View<const int*> old_index);
  PairKernelInputs<memory_space> pair_kernel_inputs() const;
  // How far apart two particles still interact: the van der Waals h_max with cohesion, else 0.
  double cohesion_range() const { return params_.vdw.hamaker > 0 && params_.vdw.h_max > 0 ? params_.vdw.h_max : 0.0; }
  bool can_prove_apart() const;
  ApartTest<memory_space> apart_test() const;
  void compute_pair_forces();
  void compute_sphere_pair_forces();
  void compute_ellipsoid_pair_forces();
  void gather_forces_and_walls(bool finish_kick);
  void update_bounding_radii();
  void update_shape_frames();
  void mark_walls_with_history();
  OrientationFrames<memory_space> orientation_frames() const;

 private:

  DemParameters params_;
  ShapeTable<memory_space> shapes_;
  ParticleState<memory_space> particles_;
  HertzMindlin law_;
  // Every shape a sphere and no cohesion: the closed-form pair kernel, and no stored frames.
  bool closed_form_spheres_ = false;
  View<ShapePair*> shape_pairs_;  // per (shape_i, shape_j)
  NeighborList<ExecSpace> list_;
  View<double*> bounding_radius_;
  View<double*> sweep_radius_;  // largest semi-axis, 0 for spheres: how far a turn moves the surface
  double max_bounding_radius_ = 0;  // over the shapes, with the van der Waals reach
  // Shape matrices A = R diag(a^-2..) R^T and Q = A^-1 per particle, computed once per step
  // rather than once per pair (not kept up to date for closed-form spheres).
  View<double* [6]> shape_A_;
  View<double* [6]> shape_Q_;
  View<double* [3]> angular_velocity_;  // w = R I^-1 R^T L at the force evaluation

  // Per-pair buffers, indexed like the pair list.
  View<double* [3]> pair_force_;      // force on the first particle
  View<double* [3]> pair_torque_i_;
  View<double* [3]> pair_torque_j_;
  View<double* [3]> pair_tangential_; // contact history: tangential displacement
  View<double* [2]> pair_warm_start_; // contact history: the GP roots s_i, s_j; < 0 cold
  View<double* [3]> pair_vdw_normal_; // last common normal of an active van der Waals pair, else 0
  View<double* [3]> pair_vdw_force_;  // with cohesion: the van der Waals part of pair_force_
  View<int*> pair_cohesive_;          // van der Waals active without mechanical contact
  View<double*> pair_overlap_;  // delta_n of touching pairs [m]; divided by d_p only for diagnostics
  View<int*> pair_touching_;

  View<double* [wall_count][3]> wall_history_;
  View<int*> walls_with_history_;  // per particle: bit w set where wall_history_(i, w) is not zero
  View<int*> wall_touching_;
  View<double*> wall_overlap_ratio_;
  View<double* [2]> wall_force_z_;  // per particle: floor's z force, all walls' z force
  View<int*> coordination_;
  View<double* [3]> external_force_;  // per particle, added to every force evaluation (the gas's)
  // Every array above that a reorder moves, with its saved copy (made at the first reorder).
  using ReorderedRows = RowSet<View<long long*>, View<int*>, View<double* [3]>, View<double* [3]>, View<double* [4]>,
                               View<double* [3]>, View<double* [3]>, View<double* [3]>, View<double* [wall_count][3]>,
                               View<int*>, View<int*>, View<double*>, View<double* [2]>, View<int*>, View<double* [3]>>;
  ReorderedRows reordered_rows_;
  csr::BinBuffers<View<int*>> order_bins_;  // the cell sort of each reorder, reused
  bool reordered_rows_made_ = false;

  // The list's per-particle sweeps are those of the current positions (a rebuild check ran since
  // the last force evaluation), so the pair kernel may skip the pairs they prove apart.
  bool sweeps_current_ = false;
  long long step_ = 0;
  double time_ = 0;
  // Narrow-phase iteration-cap hits [0] and deep overlaps [1] since the start, kept on the device
  // (the pair kernel's reduction lands in step_solve_flags_ and a one-thread kernel adds it), so a
  // step reads nothing back for them; read at diagnostics and export.
  View<long long[2]> solve_flag_totals_;
  View<long long> step_solve_flags_;
  std::array<long long, 2> solve_flag_totals() const;
  // The largest normal approach speed of a touching pair or wall contact since the start [m/s],
  // on the device like the counters.
  View<double> max_approach_speed_;
  StepTimers timers_;
};

}  // namespace fluidize
