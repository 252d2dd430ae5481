#pragma once
// The first half of a velocity-Verlet step for every particle: half kick of v and L, drift,
// rotation (a uniform turn for spheres, the free-body splitting otherwise), and the shape
// frames and angular velocity the force evaluation reads. Written once (first_half) for one
// particle and for a lane of particles; on the host, groups of lanes::width particles of one kind
// (all spheres or none) run in SIMD lanes, with the scalar bits.
#include "core/domain.hpp"
#include "core/particles.hpp"
#include "kernels/laws/rigid_rotation.hpp"
#include "kernels/orientation_frames.hpp"

namespace fluidize {

// v + dt/2 f/m, the half kick of velocity Verlet.
template <class V, class R>
KOKKOS_FORCEINLINE_FUNCTION V half_kick(V v, V f, double half_dt, R mass) {
  const R inv_m = 1.0 / mass;
  return v + (half_dt * inv_m) * f;
}

template <class V, class Q>
struct FirstHalfOf {
  V v, L, x, w;  // x before the periodic wrap
  Q q;
};

// One particle (Vec3, Quat) or a lane of particles of one kind (`sphere` for all or none);
// `small`: rigid_rotation.hpp.
template <class V, class Q, class R, class M>
KOKKOS_FORCEINLINE_FUNCTION FirstHalfOf<V, Q> first_half(V v, V f, V L, V torque, V x, Q q, R mass, V inertia,
                                                         bool sphere, double dt, double half_dt, M& small) {
  FirstHalfOf<V, Q> out;
  out.v = half_kick(v, f, half_dt, mass);
  out.L = L + half_dt * torque;
  out.x = x + dt * out.v;
  if (sphere) {
    // Isotropic inertia: free rotation is a uniform turn about L, one rotation (and one sincos)
    // instead of the five of the splitting. A body at rest does not turn.
    const R l = simd::sqrt(dot(out.L, out.L));
    const auto turning = l > 0;
    const Q turned = hamilton_product(axis_angle((1.0 / l) * out.L, l / inertia.x * dt, small), q);
    small = small | simd::mask_not(turning);
    out.q = simd::select(turning, turned, q);
  } else {
    out.q = rotate_free(q, out.L, inertia, dt, small);
  }
  out.q = normalized_quaternion(out.q);
  out.w = angular_velocity_of(out.q, out.L, inertia, sphere);
  return out;
}

template <class MemorySpace>
struct KickAndDrift {
  template <class T>
  using View = Kokkos::View<T, MemorySpace>;

  double dt = 0, half_dt = 0;
  Box box;
  OrientationFrames<MemorySpace> frames;
  View<double*[3]> x, v, L, f, torque;
  View<double* [4]> q;
  View<int*> shape;
  View<Shape*> table;
  int num_particles = 0;

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const Shape& s = table(shape(i));
    bool small = true;
    const FirstHalfOf<Vec3, Quat> r = first_half(load3(v, i), load3(f, i), load3(L, i), load3(torque, i), load3(x, i),
                                                 load_quat(q, i), s.mass, s.inertia, is_sphere(s), dt, half_dt, small);
    store3(v, i, r.v);
    store3(L, i, r.L);
    store3(x, i, box.wrap(r.x));
    store_quat(q, i, r.q);
    frames.store_with(i, r.q, r.w, s);
  }

#if FLUIDIZE_HOST_LANES
  struct Grouped {};
  int num_groups() const { return (num_particles + lanes::width - 1) / lanes::width; }

  // Particles [group * width, ...): in lanes when the group is whole and of one kind, and every
  // turn is within the sin/cos polynomial's range; one by one otherwise.
  void operator()(Grouped, const int group) const {
    const int begin = group * lanes::width;
    int spheres = 0;
    for (int k = 0; k < lanes::width && begin + k < num_particles; ++k)
      spheres += is_sphere(table(shape(begin + k)));
    if (begin + lanes::width > num_particles || (spheres != 0 && spheres != lanes::width) ||
        !in_lanes(begin, spheres != 0))
      for (int i = begin; i < begin + lanes::width && i < num_particles; ++i) (*this)(i);
  }

  // Returns false, having stored nothing, where a lane's turn is beyond the polynomial.
  bool in_lanes(int begin, bool spheres) const {
    lanes::Vec3 x0, v0, f0, L0, t0, inertia, semi_axes;
    lanes::Quat q0;
    lanes::Real mass;
    for (int k = 0; k < lanes::width; ++k) {
      const int i = begin + k;
      const Shape& s = table(shape(i));
      lanes::set_lane(x0, k, load3(x, i)), lanes::set_lane(v0, k, load3(v, i)),
          lanes::set_lane(f0, k, load3(f, i));
      lanes::set_lane(L0, k, load3(L, i)), lanes::set_lane(t0, k, load3(torque, i));
      lanes::set_lane(inertia, k, s.inertia), lanes::set_lane(semi_axes, k, s.semi_axes);
      q0.w[k] = q(i, 0), q0.x[k] = q(i, 1), q0.y[k] = q(i, 2), q0.z[k] = q(i, 3);
      mass[k] = s.mass;
    }
    lanes::Mask small = lanes::Mask{} - 1;
    const FirstHalfOf<lanes::Vec3, lanes::Quat> r =
        first_half(v0, f0, L0, t0, x0, q0, mass, inertia, spheres, dt, half_dt, small);
    if (lanes::any(~small)) return false;
    const lanes::LaneRows<16> out(r.v.x, r.v.y, r.v.z, r.L.x, r.L.y, r.L.z, r.x.x, r.x.y, r.x.z, r.q.w, r.q.x, r.q.y,
                                  r.q.z, r.w.x, r.w.y, r.w.z);
    for (int k = 0; k < lanes::width; ++k) {
      const int i = begin + k;
      store3(v, i, out.vec3(0, k));
      store3(L, i, out.vec3(3, k));
      store3(x, i, box.wrap(out.vec3(6, k)));
      q(i, 0) = out(9, k), q(i, 1) = out(10, k), q(i, 2) = out(11, k), q(i, 3) = out(12, k);
      store3(frames.angular_velocity, i, out.vec3(13, k));
    }
    if (frames.store_shape_matrices) {
      SymmetricEntries<lanes::Real> A, Q;
      frame_entries(r.q, semi_axes, A, Q);
      const lanes::LaneRows<12> entries(A.xx, A.yy, A.zz, A.xy, A.xz, A.yz, Q.xx, Q.yy, Q.zz, Q.xy, Q.xz, Q.yz);
      for (int k = 0; k < lanes::width; ++k) frames.store_entries(begin + k, entries, k);
    }
    return true;
  }
#endif
};

}  // namespace fluidize
