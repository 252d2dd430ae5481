#pragma once
// The pair kernel of all-sphere systems: the closed-form contact of detect_sphere_contact written
// out, so that a pair carries no ContactGeometry (zero-filling it was a tenth of the sphere step).
// With cohesion, the van der Waals law of kernels/laws/van_der_waals.hpp in closed form too: the
// gap of two spheres is that of their centres less the radii, along the line of centres, with
// eta chi sigma = 2 R*; a central force, so no torque. On the host the contact law runs
// lanes::width contacts at a time (kernels/laws/contact_load_lanes.hpp) over chunks of pairs,
// with the scalar law's bits.
#include "core/domain.hpp"
#include "core/lanes.hpp"
#include "kernels/laws/contact_load_lanes.hpp"
#include "kernels/laws/van_der_waals.hpp"
#include "kernels/pair_record.hpp"

namespace fluidize {

template <class MemorySpace>
struct SpherePairForces : PairKernelInputs<MemorySpace> {
  using Inputs = PairKernelInputs<MemorySpace>;
  template <class T>
  using View = Kokkos::View<T, MemorySpace>;
  using Inputs::box, Inputs::dt, Inputs::law, Inputs::num_pairs, Inputs::first, Inputs::second, Inputs::x,
      Inputs::v, Inputs::omega, Inputs::shape, Inputs::table, Inputs::record, Inputs::approach, Inputs::shape_pair;

  explicit SpherePairForces(const Inputs& inputs) : Inputs(inputs) {}

  // Cohesion (off with the default hamaker = 0): the pairs held within h_max and the van der
  // Waals part of each pair's force, as the spheroid kernel keeps them.
  VanDerWaals vdw;
  View<int*> cohesive;
  View<double* [3]> vdw_force;

  KOKKOS_INLINE_FUNCTION bool cohesion() const { return vdw.hamaker > 0 && vdw.h_max > 0; }

  // A touching pair's geometry, or false (and the pair's buffers cleared) if it is apart.
  struct Touch {
    Vec3 r, normal, point;
    double overlap = 0, distance = 0;
  };
  KOKKOS_FORCEINLINE_FUNCTION bool touch(int p, Touch& t) const {
    const int i = first(p), j = second(p);
    const Shape& si = table(shape(i));
    const Shape& sj = table(shape(j));
    t.r = box.displacement(load3(x, i), load3(x, j));
    const double radius_i = si.semi_axes.x, radius_j = sj.semi_axes.x;
    const double reach = si.bounding_radius + sj.bounding_radius;
    const double distance2 = norm2(t.r);
    t.distance = kx::sqrt(distance2);
    t.overlap = radius_i + radius_j - t.distance;
    if (distance2 < reach * reach && t.overlap > 0 && t.distance > 0) {
      t.normal = t.r / t.distance;
      t.point = 0.5 * (radius_i * t.normal + (t.r - radius_j * t.normal));
      return true;
    }
    record.separated(p, record.touching(p) != 0);
    return false;
  }

  // The van der Waals force on i at gap h (-overlap in contact) along the unit normal i -> j.
  KOKKOS_INLINE_FUNCTION Vec3 attraction(int p, double gap, Vec3 normal) const {
    const ShapePair& c = shape_pair(p);
    return vdw.force_magnitude(gap, 2 * c.sphere_radius, table(shape(first(p))).semi_axes,
                               table(shape(second(p))).semi_axes, c.cutoff_pi) *
           normal;
  }

  // A touching pair's load with its van der Waals part added (the contact's, h = h_min).
  KOKKOS_INLINE_FUNCTION void add_attraction(int p, double overlap, Vec3 normal, PairLoad& load) const {
    const Vec3 f = attraction(p, -overlap, normal);
    load.force_i += f;
    cohesive(p) = 0;
    store3(vdw_force, p, f);
  }

  // A pair apart (its contact buffers already cleared): held by cohesion within h_max, else its
  // van der Waals buffers cleared if they were set (held, or touching at the last evaluation).
  KOKKOS_INLINE_FUNCTION void hold_apart(int p, Vec3 r, double distance, double overlap, bool was_touching) const {
    const bool was_cohesive = cohesive(p) != 0;
    const Vec3 f = distance > 0 && -overlap < vdw.h_max ? attraction(p, -overlap, r / distance) : Vec3{};
    const bool held = f.x != 0 || f.y != 0 || f.z != 0;
    if (!held && !was_cohesive && !was_touching) return;
    cohesive(p) = held ? 1 : 0;
    store3(vdw_force, p, f);
    record.store_load(p, {f, Vec3{}, Vec3{}, 0.0});
  }

  // Everything but the load itself, which the caller stores.
  KOKKOS_FORCEINLINE_FUNCTION void mark_touching(int p, double overlap) const {
    // The GP roots of a sphere contact are never solved for: the history keeps them at 0.
    record.warm(p, 0) = record.warm(p, 1) = 0;
    record.touching(p) = 1;
    record.overlap(p) = overlap;
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int p) const {
    Touch t;
    const bool was_touching = record.touching(p) != 0;
    if (!touch(p, t)) {
      if (cohesion()) hold_apart(p, t.r, t.distance, t.overlap, was_touching);
      return;
    }
    const int i = first(p), j = second(p);
    const ShapePair& pair = shape_pair(p);
    Vec3 spring = load3(record.tangential, p);
    PairLoad load =
        contact_load(law, t.overlap, pair.sphere_radius, t.normal, t.point, t.r, pair.mass, load3(v, i), load3(v, j),
                     load3(omega, i), load3(omega, j), spring, dt);
    if (cohesion()) add_attraction(p, t.overlap, t.normal, load);
    store3(record.tangential, p, spring);
    approach.note(load.approach_speed);
    mark_touching(p, t.overlap);
    record.store_load(p, load);
  }

#if FLUIDIZE_HOST_LANES
  // Pairs [chunk * chunk_size, ...) on the host: first the distances of all, then the contact law
  // of the touching ones in groups of lanes::width. Which pairs of a bed touch follows no pattern,
  // and a branch per pair on it, mispredicted a third of the time, was the largest cost of the
  // sphere step; the first loops have none (the same expressions as touch(), so the same bits).
  static constexpr int chunk_size = 64;
  struct Chunked {};
  void operator()(Chunked, const int chunk) const {
    const int begin = chunk * chunk_size;
    const int end = begin + chunk_size < num_pairs ? begin + chunk_size : num_pairs;
    const int size = end - begin;
    // The loads, then the arithmetic in arrays (which the compiler runs in SIMD registers: the
    // square roots one after another were the latency of the pass), then the lists.
    double rx[chunk_size], ry[chunk_size], rz[chunk_size], contact[chunk_size], reach2[chunk_size];
    for (int n = 0; n < size; ++n) {
      const int p = begin + n;
      const Shape& si = table(shape(first(p)));
      const Shape& sj = table(shape(second(p)));
      const Vec3 r = box.displacement(load3(x, first(p)), load3(x, second(p)));
      rx[n] = r.x, ry[n] = r.y, rz[n] = r.z;
      contact[n] = si.semi_axes.x + sj.semi_axes.x;
      const double reach = si.bounding_radius + sj.bounding_radius;
      reach2[n] = reach * reach;
    }
    double distance[chunk_size], overlap[chunk_size];
    int touches[chunk_size];
    for (int n = 0; n < size; ++n) {
      const double distance2 = rx[n] * rx[n] + ry[n] * ry[n] + rz[n] * rz[n];  // as norm2
      distance[n] = kx::sqrt(distance2);
      overlap[n] = contact[n] - distance[n];
      touches[n] = (distance2 < reach2[n]) & (overlap[n] > 0) & (distance[n] > 0);
    }
    int touching[chunk_size + lanes::width], apart[chunk_size];
    int count = 0, num_apart = 0;
    for (int n = 0; n < size; ++n) {
      touching[count] = begin + n;
      apart[num_apart] = begin + n;
      count += touches[n];
      num_apart += 1 - touches[n];
    }
    for (int a = 0; a < num_apart; ++a) {
      const bool was_touching = record.touching(apart[a]) != 0;
      record.separated(apart[a], was_touching);
      if (cohesion()) {
        const int n = apart[a] - begin;
        hold_apart(apart[a], Vec3{rx[n], ry[n], rz[n]}, distance[n], overlap[n], was_touching);
      }
    }
    contact_lanes::ContactInput in[chunk_size / lanes::width];
    for (int c = 0; c < count; ++c) {
      const int p = touching[c], n = p - begin;
      const Shape& si = table(shape(first(p)));
      const Shape& sj = table(shape(second(p)));
      const Vec3 r{rx[n], ry[n], rz[n]};
      const Vec3 normal = r / distance[n];
      const Vec3 point = 0.5 * (si.semi_axes.x * normal + (r - sj.semi_axes.x * normal));
      const ShapePair& pair = shape_pair(p);
      contact_lanes::set_contact_lane(in[c / lanes::width], c % lanes::width, *this, p, r, overlap[n], pair.sphere_radius,
                                      pair.mass, normal, point);
    }
    // The last group's unused lanes repeat a contact of this chunk; their results are dropped.
    if (count % lanes::width)
      for (int k = count % lanes::width; k < lanes::width; ++k)
        contact_lanes::copy_lane(in[count / lanes::width], k, 0);
    lanes::Real fastest = simd::broadcast<lanes::Real>(0.0);  // approach speeds, noted once per chunk
    for (int g = 0; g * lanes::width < count; ++g) {
      const contact_lanes::LoadLanes load = contact_loads(law, in[g], dt);
      fastest = simd::max_with(fastest, load.approach_speed);  // idle lanes repeat a contact of the chunk
      for (int k = 0; k < lanes::width && g * lanes::width + k < count; ++k) {
        const int p = touching[g * lanes::width + k];
        store3(record.tangential, p, lanes::lane(in[g].tangential, k));
        mark_touching(p, in[g].overlap[k]);
        PairLoad pair_load{lanes::lane(load.force_i, k), lanes::lane(load.torque_i, k), lanes::lane(load.torque_j, k),
                           load.approach_speed[k]};
        if (cohesion()) add_attraction(p, in[g].overlap[k], lanes::lane(in[g].normal, k), pair_load);
        record.store_load(p, pair_load);
      }
    }
    approach.note(contact_lanes::fastest(fastest));
  }
  int num_chunks() const { return (num_pairs + chunk_size - 1) / chunk_size; }
#endif
};

}  // namespace fluidize
