#pragma once
// contact_load (kernels/pair_record.hpp) with HertzMindlin::evaluate for lanes::width contacts
// in SIMD lanes. Both sides of each case of the law are computed and one is selected per lane;
// each lane performs the scalar law's operations in the scalar law's order, so it returns the
// scalar bits (tested). Host only (core/lanes.hpp).
#include <initializer_list>

#include "core/lanes.hpp"
#include "kernels/pair_record.hpp"

#if FLUIDIZE_HOST_LANES
namespace fluidize {

namespace contact_lanes {

// What contact_load takes per contact, in lanes; tangential is read and updated.
struct ContactInput {
  lanes::Real overlap, radius, effective_mass;
  lanes::Vec3 normal, point, r, v_i, v_j, w_i, w_j, tangential;
};

inline void copy_lane(lanes::Vec3& a, int to, int from) {
  a.x[to] = a.x[from], a.y[to] = a.y[from], a.z[to] = a.z[from];
}
// Lane `to` of c becomes a copy of lane `from`: unused lanes then compute a real contact.
inline void copy_lane(ContactInput& c, int to, int from) {
  c.overlap[to] = c.overlap[from], c.radius[to] = c.radius[from],
  c.effective_mass[to] = c.effective_mass[from];
  for (lanes::Vec3* a : {&c.normal, &c.point, &c.r, &c.v_i, &c.v_j, &c.w_i, &c.w_j, &c.tangential})
    copy_lane(*a, to, from);
}

// Lane k of c: pair p of a pair kernel's inputs, with the contact geometry the kernel found
// (r = c_j - c_i); the two particles' velocities and the pair's spring are loaded here.
template <class MemorySpace>
inline void set_contact_lane(ContactInput& c, int k, const PairKernelInputs<MemorySpace>& in, int p, Vec3 r,
                             double overlap, double radius, double effective_mass, Vec3 normal, Vec3 point) {
  const int i = in.first(p), j = in.second(p);
  c.overlap[k] = overlap, c.radius[k] = radius, c.effective_mass[k] = effective_mass;
  lanes::set_lane(c.normal, k, normal);
  lanes::set_lane(c.point, k, point);
  lanes::set_lane(c.r, k, r);
  lanes::set_lane(c.v_i, k, load3(in.v, i));
  lanes::set_lane(c.v_j, k, load3(in.v, j));
  lanes::set_lane(c.w_i, k, load3(in.omega, i));
  lanes::set_lane(c.w_j, k, load3(in.omega, j));
  lanes::set_lane(c.tangential, k, load3(in.record.tangential, p));
}

struct LoadLanes {
  lanes::Vec3 force_i, torque_i, torque_j;
};

// HertzMindlin::in_tangent_plane
inline lanes::Vec3 in_tangent_plane(const lanes::Vec3& history, const lanes::Vec3& n) {
  const lanes::Vec3 projected = history - dot(history, n) * n;
  const lanes::Real p = lanes::sqrt(dot(projected, projected));
  return lanes::select(p > 0, (lanes::sqrt(dot(history, history)) / p) * projected, lanes::Vec3{});
}

// HertzMindlin::rolling_direction
inline lanes::Vec3 rolling_direction(const HertzMindlin& law, const lanes::Vec3& w_rel, double dt) {
  const lanes::Vec3 turn = dt * w_rel;
  const lanes::Real scale = lanes::sqrt(dot(turn, turn) + law.rolling_rest_angle * law.rolling_rest_angle);
  return lanes::select(scale > 0, (1.0 / scale) * turn, lanes::Vec3{});
}

}  // namespace contact_lanes

inline contact_lanes::LoadLanes contact_loads(const HertzMindlin& law, contact_lanes::ContactInput& c,
                                              double dt) {
  using lanes::Mask;
  using lanes::Real;
  using lanes::select;
  using V = lanes::Vec3;
  const V arm_i = c.point;
  const V arm_j = c.point - c.r;
  const V v_rel = c.v_j + cross(c.w_j, arm_j) - c.v_i - cross(c.w_i, arm_i);
  const V w_rel = c.w_i - c.w_j;
  const V& n = c.normal;

  const Real sqrt_r_delta = lanes::sqrt(c.radius * c.overlap);
  const Real elastic = (4.0 / 3.0) * law.effective_modulus * sqrt_r_delta * c.overlap;
  const Real v_n = dot(v_rel, n);
  const Real gamma_n =
      law.normal_damping * lanes::sqrt(8 * c.effective_mass * law.effective_modulus * sqrt_r_delta);
  const Real f_n = lanes::max_with(lanes::broadcast(0), elastic - gamma_n * v_n);

  const V v_t = v_rel - v_n * n;
  const V delta_t = contact_lanes::in_tangent_plane(c.tangential, n) + dt * v_t;
  const Real delta_t_max = law.slip_ratio * c.overlap;
  const Real d = lanes::sqrt(dot(delta_t, delta_t));
  const Mask sticking = d<delta_t_max, stretched = d> 0;
  // Sticking (a sliding lane's values here are discarded, NaN included).
  const Real stick = 1 - d / delta_t_max;
  const Real sqrt_stick = lanes::sqrt(stick);
  const Real f_elastic = law.friction * elastic * (1 - stick * sqrt_stick);
  const Real stiffness = (4.0 / 3.0) * law.effective_modulus * sqrt_r_delta / law.slip_ratio;
  const Real gamma_t =
      law.tangential_damping * lanes::sqrt(6 * law.friction * c.effective_mass * stiffness * sqrt_stick);
  const V damped = gamma_t * v_t;
  const V f_stick = select(stretched, damped + (f_elastic / d) * delta_t, damped);
  // Coulomb sliding: the spring at its full length along the slip.
  const V dir = (1.0 / d) * delta_t;
  const V f_slide = select(stretched, law.friction * elastic * dir, V{});
  const V delta_slide = select(stretched, delta_t_max * dir, delta_t);

  const V f_t = select(sticking, f_stick, f_slide);
  c.tangential = select(sticking, delta_t, delta_slide);
  const V force_i = f_t - f_n * n;
  const V rolling_torque_i = -law.rolling_friction * f_n * contact_lanes::rolling_direction(law, w_rel, dt);
  return {force_i, cross(arm_i, force_i) + rolling_torque_i, cross(arm_j, -force_i) - rolling_torque_i};
}

}  // namespace fluidize
#endif
