#pragma once
// Hertz-Mindlin contact law of docs/model.md section 3 for one contact: Hertz normal spring with
// overlap-dependent damping, Mindlin-Deresiewicz tangential spring with a Coulomb limit, and a
// constant rolling-resistance torque. No loops, no state: the caller keeps the tangential history.
// Written once for one contact (double) and for a lane of contacts (core/simd.hpp): both sides of
// the stick/slip case are computed and one is selected.
//
// Sign conventions: n points from i to j, v_rel is the velocity of j's material point at the
// contact relative to i's, w_rel = w_i - w_j. Everything returned acts on i; j gets the negative.
#include "core/material.hpp"
#include "core/simd.hpp"
#include "core/vec3.hpp"

namespace fluidize {

// What the law puts on i, for one contact (V = Vec3) or a lane of contacts (V = lanes::Vec3).
template <class V>
struct ContactResponseOf {
  V force_i;                  // normal (elastic + damping, clipped) + tangential force on i
  V rolling_torque_i;         // rolling-resistance torque on i
  V tangential_displacement;  // delta_t to store for the next step (tangent plane, |.| <= delta_t,max)
  V tangential_force_i;       // the tangential part of force_i (in the tangent plane)
  simd::real_of<V> normal_force;  // |f_n| after clipping (>= 0)
  simd::real_of<V> normal_velocity;  // v_rel . n: negative while the surfaces approach
  simd::mask_of<V> sliding;       // |delta_t| reached delta_t,max: Coulomb sliding
};
using ContactResponse = ContactResponseOf<Vec3>;

struct HertzMindlin {
  double effective_modulus = 0;   // E* = E / (2 (1 - nu^2)) [Pa]
  double friction = 0;            // mu_s [-]
  double rolling_friction = 0;    // mu_r [m]
  double normal_damping = 0;      // c_n [-]
  double tangential_damping = 0;  // c_t [-]
  double slip_ratio = 0;          // delta_t,max / delta_n = mu_s (2 - nu) / (2 (1 - nu)) [-]
  // Relative rotation per step [rad] below which rolling resistance fades out linearly; see
  // rolling_direction.
  double rolling_rest_angle = 1e-9;

  explicit HertzMindlin(const Material& m)
      : effective_modulus(m.effective_modulus()),
        friction(m.friction),
        rolling_friction(m.rolling_friction),
        normal_damping(m.normal_damping),
        tangential_damping(m.tangential_damping),
        slip_ratio(m.friction * (2 - m.poisson_ratio) / (2 * (1 - m.poisson_ratio))) {}

  // overlap > 0; radius = R*; effective_mass = m_ij (1/m_ij = 1/m_i + 1/m_j, a wall: m_i);
  // history = last step's delta_t, possibly out of the current tangent plane; dt >= 0.
  template <class V, class R = simd::real_of<V>>
  KOKKOS_FORCEINLINE_FUNCTION ContactResponseOf<V> evaluate(R overlap, R radius, R effective_mass, V n, V v_rel,
                                                            V w_rel, V history, double dt) const {
    ContactResponseOf<V> out;
    // sqrt(R* delta) carries the whole overlap dependence of the contact stiffness; writing the
    // forces through it keeps them finite and NaN-free as delta -> 0.
    const R sqrt_r_delta = simd::sqrt(radius * overlap);
    const R elastic = (4.0 / 3.0) * effective_modulus * sqrt_r_delta * overlap;  // |f_cn|

    // Normal: repulsive magnitude along -n on i. Approach (v_n < 0) adds damping, separation
    // subtracts it. The sum is clipped at zero: a contact cannot pull (the dashpot would otherwise
    // glue the spheres together at the end of a rebound). With c_n = 0.3 this gives a restitution
    // coefficient of 0.4231 instead of 0.3352 unclipped, independent of impact speed and size
    // (tests/test_hertz_mindlin.cpp).
    const R v_n = dot(v_rel, n);
    const R gamma_n = normal_damping * simd::sqrt(8 * effective_mass * effective_modulus * sqrt_r_delta);
    const R f_n = simd::max_with(simd::broadcast<R>(0.0), elastic - gamma_n * v_n);
    out.normal_force = f_n;
    out.normal_velocity = v_n;

    // Tangential: the Mindlin stick range and the Coulomb limit scale with the elastic |f_cn|, as in
    // docs/model.md section 3, not with the damped normal force. The stored spring is turned into
    // the current tangent plane with its length kept, then stretched by this step's slip of j
    // relative to i.
    const V v_t = v_rel - v_n * n;
    const V delta_t = in_tangent_plane(history, n) + dt * v_t;
    const R delta_t_max = slip_ratio * overlap;
    const R d = simd::sqrt(dot(delta_t, delta_t));
    const auto sticking = d < delta_t_max;
    const auto stretched = d > 0;
    // Sticking (a sliding contact's values here are discarded, NaN included): the spring drags i
    // along with j's material point, the dashpot resists the slip rate.
    const R stick = 1 - d / delta_t_max;  // remaining fraction of the stick range
    const R sqrt_stick = simd::sqrt(stick);
    const R f_elastic = friction * elastic * (1 - stick * sqrt_stick);
    // |f_cn| / delta_t,max = (4/3) E* sqrt(R* delta) / slip_ratio: no division by the overlap.
    const R stiffness = (4.0 / 3.0) * effective_modulus * sqrt_r_delta / slip_ratio;
    const R gamma_t = tangential_damping * simd::sqrt(6 * friction * effective_mass * stiffness * sqrt_stick);
    const V damped = gamma_t * v_t;
    const V f_stick = simd::select(stretched, damped + (f_elastic / d) * delta_t, damped);
    // Coulomb sliding: the spring stays at its full length delta_t,max along the slip.
    const V dir = (1.0 / d) * delta_t;
    const V f_slide = simd::select(stretched, friction * elastic * dir, V{});
    const V delta_slide = simd::select(stretched, delta_t_max * dir, delta_t);

    const V f_t = simd::select(sticking, f_stick, f_slide);
    out.sliding = simd::mask_not(sticking);
    out.tangential_force_i = f_t;
    out.tangential_displacement = simd::select(sticking, delta_t, delta_slide);
    out.force_i = f_t - f_n * n;
    out.rolling_torque_i = -rolling_friction * f_n * rolling_direction(w_rel, dt);
    return out;
  }

  // history projected onto the plane normal to n and rescaled to its old length: the tangent
  // plane turns with the contact between steps, the stored elastic energy should not change.
  // History along n (or zero): no tangent direction survives.
  template <class V>
  KOKKOS_FORCEINLINE_FUNCTION static V in_tangent_plane(V history, V n) {
    const V projected = history - dot(history, n) * n;
    const simd::real_of<V> p = simd::sqrt(dot(projected, projected));
    return simd::select(p > 0, (simd::sqrt(dot(history, history)) / p) * projected, V{});
  }

  // w_rel / |w_rel|, made continuous at rest: w dt / sqrt(|w dt|^2 + phi0^2) with phi0 the rest
  // angle. The bare unit vector is 0/0 at w_rel = 0 and flips the full torque mu_r |f_n| every
  // step for a particle at rest, so an explicit integrator chatters; below phi0 of relative rotation
  // per step the torque is viscous and vanishes with w_rel. Above ~10 phi0 it is within 0.5 % of
  // the unit vector. Written with dt in the numerator so dt = 0 needs no division.
  template <class V>
  KOKKOS_FORCEINLINE_FUNCTION V rolling_direction(V w_rel, double dt) const {
    const V turn = dt * w_rel;
    const simd::real_of<V> scale = simd::sqrt(dot(turn, turn) + rolling_rest_angle * rolling_rest_angle);
    return simd::select(scale > 0, (1.0 / scale) * turn, V{});
  }
};

}  // namespace fluidize
