#pragma once
// The pair kernel of spheroid systems (and of any system with cohesion): for each candidate
// pair, screen -> contact geometry -> contact law (+ van der Waals) -> per-pair buffers.
// On the host the geometry of the pairs that need a GP solve is found lanes::width at a time
// (kernels/laws/contact_geometry_lanes.hpp) over chunks of pairs; the lanes give the scalar solve's
// bits, so the two paths run the same trajectory.
#include "core/domain.hpp"
#include "core/lanes.hpp"
#include "core/mat3.hpp"
#include "kernels/laws/contact_geometry.hpp"
#include "kernels/laws/contact_geometry_lanes.hpp"
#include "kernels/laws/contact_load_lanes.hpp"
#include "kernels/laws/contact_normal.hpp"
#include "kernels/laws/van_der_waals.hpp"
#include "kernels/neighbor_list.hpp"
#include "kernels/pair_record.hpp"

namespace fluidize {

template <class MemorySpace>
struct EllipsoidPairForces : PairKernelInputs<MemorySpace> {
  using Inputs = PairKernelInputs<MemorySpace>;
  template <class T>
  using View = Kokkos::View<T, MemorySpace>;
  using Inputs::box, Inputs::dt, Inputs::law, Inputs::num_pairs, Inputs::first, Inputs::second, Inputs::x,
      Inputs::v, Inputs::omega, Inputs::shape, Inputs::table, Inputs::record, Inputs::approach, Inputs::shape_pair;

  explicit EllipsoidPairForces(const Inputs& inputs) : Inputs(inputs) {}

  VanDerWaals vdw;
  bool exact_normal = false;  // contact.normal: minimum_translation
  View<double*[6]> shape_A, shape_Q;
  View<double* [3]> vdw_normal;
  View<double* [3]> vdw_force;  // with cohesion: the van der Waals part of the force on the first
  View<int*> cohesive;
  // With skip_apart, pairs not active at the last evaluation that the list proves apart
  // (DemSolver::apart_test) are left unread.
  bool skip_apart = false;
  ApartTest<MemorySpace> apart_test;

  KOKKOS_INLINE_FUNCTION bool cohesion() const { return vdw.hamaker > 0 && vdw.h_max > 0; }
  KOKKOS_INLINE_FUNCTION double range() const {
    return cohesion() ? vdw.h_max : 0.0;
  }  // how far apart a pair still interacts
  KOKKOS_INLINE_FUNCTION EllipsoidFrame frame(int i) const {
    return {load_symmetric(shape_A, i), load_symmetric(shape_Q, i)};
  }

  enum Screen { apart, solve, no_solve };

  // Separating axis along the line of centres: the projections of the two ellipsoids on r have
  // half-widths sqrt(r^T Q r) / |r|; their gap is a lower bound of the surface gap. Two quadratic
  // forms reject most candidates of elongated shapes before any Newton solve. The gap is kept
  // multiplied by |r|, (r^2 - sqrt(r^T Q_i r) - sqrt(r^T Q_j r)), so the test runs for every
  // candidate without a division. A pair out of reach leaves its buffers cleared here.
  KOKKOS_FORCEINLINE_FUNCTION Screen screen(int p, Vec3& r) const {
    const bool was_touching = record.touching(p) != 0;
    const bool was_active = was_touching || cohesive(p) != 0;
    // Its buffers are already cleared, and nothing of the two particles needs loading.
    if (skip_apart && !was_active && apart_test.proves_apart(p, first(p), second(p))) return apart;
    const int i = first(p), j = second(p);
    const Shape& si = table(shape(i));
    const Shape& sj = table(shape(j));
    r = box.displacement(load3(x, i), load3(x, j));
    const bool both_spheres = is_sphere(si) && is_sphere(sj);
    // A pair that touched at the last step nearly always still does: it skips the axis test
    // (two square roots, 5 % of a settled spheroid bed's step), and where it has parted the GP
    // solve proves it apart and finish() clears what the test would have (same bits).
    if (was_touching && !both_spheres) return solve;
    const double reach = si.bounding_radius + sj.bounding_radius + range();
    const double r2 = norm2(r);
    const bool in_bounds = r2 < reach * reach;
    const double scaled_axis_gap = in_bounds && !both_spheres
                                       ? r2 - kx::sqrt(stored_quadratic_form(shape_Q, i, r)) -
                                             kx::sqrt(stored_quadratic_form(shape_Q, j, r))
                                       : 0.0;
    const bool out_of_reach =
        !in_bounds || (!both_spheres && scaled_axis_gap >= (cohesion() ? range() * kx::sqrt(r2) : 0.0));
    if (out_of_reach) {
      // Most candidates of elongated shapes end here, before any ContactGeometry is
      // zero-filled (that alone was a tenth of the kernel).
      if (was_active) {
        record.separated(p, true);
        cohesive(p) = 0;
        store3(vdw_normal, p, Vec3{});
        if (cohesion()) store3(vdw_force, p, Vec3{});
      }
      return apart;
    }
    return !both_spheres && scaled_axis_gap < 0 ? solve : no_solve;
  }

  // The geometry of a screened pair that needs no GP solve: closed-form spheres, or a pair
  // within the van der Waals range whose line-of-centres gap shows it is not touching.
  KOKKOS_INLINE_FUNCTION ContactGeometry unsolved_geometry(int p, Vec3 r) const {
    const Shape& si = table(shape(first(p)));
    const Shape& sj = table(shape(second(p)));
    return is_sphere(si) && is_sphere(sj) ? detect_sphere_contact(r, si.semi_axes.x, sj.semi_axes.x)
                                          : ContactGeometry{};
  }

  KOKKOS_INLINE_FUNCTION ContactGeometry solved_geometry(int p, Vec3 r) const {
    return detect_contact(r, frame(first(p)), frame(second(p)), record.warm(p, 0), record.warm(p, 1));
  }

  // contact.normal: minimum_translation replaces a solved contact's GP normal and overlap.
  KOKKOS_INLINE_FUNCTION void refine(int p, Vec3 r, ContactGeometry& g) const {
    if (exact_normal && g.touching)
      refine_to_minimum_translation(g, r, load_symmetric(shape_Q, first(p)),
                                    load_symmetric(shape_Q, second(p)));
  }

  // Contact law and cohesion from the pair's geometry g; returns the narrow-phase flags of a
  // solved pair (iteration-cap hits in the low 32 bits, deep overlaps above). `load`, if given,
  // is the contact law's result for a touching g, with `spring` its updated history.
  KOKKOS_INLINE_FUNCTION long long finish(int p, Vec3 r, const ContactGeometry& g, bool solved,
                                          const PairLoad* load = nullptr, Vec3 spring = {}) const {
    const int i = first(p), j = second(p);
    const Shape& si = table(shape(i));
    const Shape& sj = table(shape(j));
    record.touching(p) = 0;
    cohesive(p) = 0;
    record.overlap(p) = 0;
    Vec3 f_i{}, t_i{}, t_j{};
    const long long flags =
        solved ? (g.hit_iteration_cap ? 1LL : 0LL) + (g.deep_overlap ? (1LL << 32) : 0LL) : 0LL;
    const bool both_spheres = is_sphere(si) && is_sphere(sj);
    const bool in_range = !both_spheres || norm(r) - si.semi_axes.x - sj.semi_axes.x < range() || g.touching;
    if (g.touching) {
      record.warm(p, 0) = g.s_i;
      record.warm(p, 1) = g.s_j;
      record.touching(p) = 1;
      record.overlap(p) = g.overlap;
      PairLoad scalar_load;
      if (!load) {
        spring = load3(record.tangential, p);
        scalar_load = contact_load(law, g.overlap, g.radius, g.normal, g.point, r, shape_pair(p).mass,
                                   load3(v, i), load3(v, j), load3(omega, i), load3(omega, j), spring, dt);
        load = &scalar_load;
        approach.note(scalar_load.approach_speed);  // lanes note their chunk's fastest at once
      }
      store3(record.tangential, p, spring);
      f_i = load->force_i;
      t_i = load->torque_i;
      t_j = load->torque_j;
    } else {
      store3(record.tangential, p, Vec3{});
      record.warm(p, 0) = record.warm(p, 1) = -1;
    }
    Vec3 next_normal{}, cohesion_force{};
    if (cohesion() && in_range) {
      const VdwPairResult w =
          van_der_waals_pair(vdw, r, frame(i), si.semi_axes, frame(j), sj.semi_axes, g, load3(vdw_normal, p),
                             shape_pair(p).cutoff_pi);
      if (w.active) {
        f_i += w.force_i;
        t_i += w.torque_i;
        t_j += w.torque_j;
        next_normal = w.normal;
        cohesion_force = w.force_i;
        cohesive(p) = g.touching ? 0 : 1;
      }
    }
    store3(vdw_normal, p, next_normal);
    if (cohesion()) store3(vdw_force, p, cohesion_force);
    record.store_load(p, {f_i, t_i, t_j, 0.0});
    return flags;
  }

  // One pair (device, and host builds without lanes). Tagged, as the chunked form is: Kokkos 3.4
  // cannot deduce a reduction's type from an overloaded untagged operator().
  struct OnePair {};
  KOKKOS_INLINE_FUNCTION void operator()(OnePair, const int p, long long& flags) const {
    Vec3 r;
    const Screen s = screen(p, r);
    if (s == apart) return;
    ContactGeometry g = s == solve ? solved_geometry(p, r) : unsolved_geometry(p, r);
    if (s == solve) refine(p, r, g);
    flags += finish(p, r, g, s == solve);
  }

#if FLUIDIZE_HOST_LANES
  // Pairs [chunk * chunk_size, ...) on the host: screened one by one, then the GP solves of those
  // that need one in groups of lanes::width, with the contact law of each group's touching pairs
  // in lanes too, and the bookkeeping (and cohesion) pair by pair.
  // 256 rather than 64: fewer part-filled lane groups and scheduler claims (+3.5 % on a settled
  // spheroid bed; 512 gained nothing more).
  static constexpr int chunk_size = 256;
  struct Chunked {};
  void operator()(Chunked, const int chunk, long long& flags) const {
    const int begin = chunk * chunk_size;
    const int end = begin + chunk_size < num_pairs ? begin + chunk_size : num_pairs;
    int to_solve[chunk_size];
    Vec3 r[chunk_size];
    int count = 0;
    for (int p = begin; p < end; ++p) {
      Vec3 rp;
      const Screen s = screen(p, rp);
      if (s == apart) continue;
      if (s == solve) {
        to_solve[count] = p;
        r[count++] = rp;
        continue;
      }
      ContactGeometry g = unsolved_geometry(p, rp);
      flags += finish(p, rp, g, false);
    }
    // Out of the loop: ContactGeometry's initialisers would zero-fill it once per group.
    ContactGeometry g[lanes::width];
    lanes::Real fastest = simd::broadcast<lanes::Real>(0.0);  // approach speeds, noted once per chunk
    for (int first_lane = 0; first_lane < count; first_lane += lanes::width) {
      const int n = count - first_lane < lanes::width ? count - first_lane : lanes::width;
      const int* pairs = to_solve + first_lane;
      int is[lanes::width], js[lanes::width];
      double warm_i[lanes::width], warm_j[lanes::width];
      for (int k = 0; k < n; ++k) {
        is[k] = first(pairs[k]), js[k] = second(pairs[k]);
        warm_i[k] = record.warm(pairs[k], 0), warm_j[k] = record.warm(pairs[k], 1);
      }
      const int deep_lanes = detect_contacts(
          n, load_lanes(r + first_lane, n), load_symmetric_lanes(shape_A, is, n),
          load_symmetric_lanes(shape_A, js, n), load_lanes(warm_i, n), load_lanes(warm_j, n), g);
      // The contact law of the touching lanes side by side too; other lanes repeat one of them.
      contact_lanes::ContactInput c;
      int touching = -1;
      for (int k = 0; k < n; ++k) {
        if ((deep_lanes >> k) & 1) g[k] = solved_geometry(pairs[k], r[first_lane + k]);
        refine(pairs[k], r[first_lane + k], g[k]);
        if (!g[k].touching) continue;
        contact_lanes::set_contact_lane(c, k, *this, pairs[k], r[first_lane + k], g[k].overlap, g[k].radius,
                                        shape_pair(pairs[k]).mass,
                                        g[k].normal, g[k].point);
        touching = k;
      }
      if (touching >= 0) {
        for (int k = 0; k < lanes::width; ++k)
          if (k >= n || !g[k].touching) contact_lanes::copy_lane(c, k, touching);
        const contact_lanes::LoadLanes loads = contact_loads(law, c, dt);
        fastest = simd::max_with(fastest, loads.approach_speed);  // idle lanes repeat a touching one
        for (int k = 0; k < n; ++k) {
          const PairLoad load{lanes::lane(loads.force_i, k), lanes::lane(loads.torque_i, k),
                              lanes::lane(loads.torque_j, k), loads.approach_speed[k]};
          flags += finish(pairs[k], r[first_lane + k], g[k], true, &load, lanes::lane(c.tangential, k));
        }
      } else {
        for (int k = 0; k < n; ++k) flags += finish(pairs[k], r[first_lane + k], g[k], true);
      }
    }
    approach.note(contact_lanes::fastest(fastest));
  }
  int num_chunks() const { return (num_pairs + chunk_size - 1) / chunk_size; }
#endif
};

}  // namespace fluidize
