#pragma once
// The first half of a velocity-Verlet step for every particle: half kick of v and L, drift,
// rotation (a uniform turn for spheres, the free-body splitting otherwise), and the shape
// frames and angular velocity the force evaluation reads. On the host, groups of lanes::width
// particles of one kind (all spheres or none) run in SIMD lanes with the scalar bits
// (kernels/laws/rotation_lanes.hpp).
#include "core/domain.hpp"
#include "core/particles.hpp"
#include "kernels/laws/rigid_rotation.hpp"
#include "kernels/laws/rotation_lanes.hpp"
#include "kernels/orientation_frames.hpp"

namespace fluidize {

// v + dt/2 f/m, the half kick of velocity Verlet.
KOKKOS_FORCEINLINE_FUNCTION Vec3 half_kick(Vec3 v, Vec3 f, double half_dt, double mass) {
  const double inv_m = 1.0 / mass;
  return v + (half_dt * inv_m) * f;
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
    const Vec3 vi = half_kick(load3(v, i), load3(f, i), half_dt, s.mass);
    const Vec3 Li = load3(L, i) + half_dt * load3(torque, i);
    store3(v, i, vi);
    store3(L, i, Li);
    store3(x, i, box.wrap(load3(x, i) + dt * vi));
    Quat qi = load_quat(q, i);
    if (is_sphere(s)) {
      // Isotropic inertia: free rotation is a uniform turn about L, one rotation (and one
      // sincos) instead of the five of the splitting.
      const double l = norm(Li);
      if (l > 0) qi = axis_angle(Li / l, l / s.inertia.x * dt) * qi;
    } else {
      qi = rotate_free(qi, Li, s.inertia, dt);
    }
    qi = normalized(qi);
    store_quat(q, i, qi);
    frames.store(i, qi, Li, s);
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
    using lanes::Real;
    lanes::Vec3 x0, v0, f0, L0, t0, inertia, semi_axes;
    lanes::Quat q0;
    Real mass;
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
    const Real inverse_mass = 1.0 / mass;
    const lanes::Vec3 vi = v0 + (half_dt * inverse_mass) * f0;
    const lanes::Vec3 Li = L0 + half_dt * t0;
    const lanes::Vec3 xi = x0 + dt * vi;
    lanes::Mask small = lanes::Mask{} - 1;
    lanes::Quat qi = q0;
    lanes::Vec3 w;
    if (spheres) {
      const Real l = lanes::sqrt(dot(Li, Li));
      const lanes::Quat turned = lanes::axis_angle((1.0 / l) * Li, l / inertia.x * dt, small) * q0;
      const lanes::Mask turning = l > 0;
      small |= ~turning;  // a lane at rest does not turn: its polynomial is never needed
      qi = lanes::select(turning, turned, q0);
    } else {
      qi = lanes::rotate_free(q0, Li, inertia, dt, small);
    }
    if (lanes::any(~small)) return false;
    qi = lanes::normalized(qi);
    w = spheres ? (1.0 / inertia.x) * Li : lanes::angular_velocity_space(qi, Li, inertia);
    lanes::Symmetric A, Q;
    if (frames.store_shape_matrices) lanes::ellipsoid_frame(qi, semi_axes, A, Q);
    for (int k = 0; k < lanes::width; ++k) {
      const int i = begin + k;
      store3(v, i, lanes::lane(vi, k));
      store3(L, i, lanes::lane(Li, k));
      store3(x, i, box.wrap(lanes::lane(xi, k)));
      q(i, 0) = qi.w[k], q(i, 1) = qi.x[k], q(i, 2) = qi.y[k], q(i, 3) = qi.z[k];
      store3(frames.angular_velocity, i, lanes::lane(w, k));
      if (frames.store_shape_matrices) {
        frames.A(i, 0) = A.xx[k], frames.A(i, 1) = A.yy[k], frames.A(i, 2) = A.zz[k];
        frames.A(i, 3) = A.xy[k], frames.A(i, 4) = A.xz[k], frames.A(i, 5) = A.yz[k];
        frames.Q(i, 0) = Q.xx[k], frames.Q(i, 1) = Q.yy[k], frames.Q(i, 2) = Q.zz[k];
        frames.Q(i, 3) = Q.xy[k], frames.Q(i, 4) = Q.xz[k], frames.Q(i, 5) = Q.yz[k];
      }
    }
    return true;
  }
#endif
};

}  // namespace fluidize
