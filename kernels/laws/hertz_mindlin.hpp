#pragma once
// Hertz-Mindlin contact law of docs/model.md section 3 for one contact: Hertz normal spring with
// overlap-dependent damping, Mindlin-Deresiewicz tangential spring with a Coulomb limit, and a
// constant rolling-resistance torque. No loops, no state: the caller keeps the tangential history.
//
// Sign conventions: n points from i to j, v_rel is the velocity of j's material point at the
// contact relative to i's, w_rel = w_i - w_j. Everything returned acts on i; j gets the negative.
#include "core/material.hpp"
#include "core/vec3.hpp"

namespace fluidize {

struct ContactResponse {
  Vec3 force_i;                  // normal (elastic + damping, clipped) + tangential force on i
  Vec3 rolling_torque_i;         // rolling-resistance torque on i
  Vec3 tangential_displacement;  // delta_t to store for the next step (tangent plane, |.| <= delta_t,max)
  double normal_force = 0;       // |f_n| after clipping (>= 0)
  bool sliding = false;          // |delta_t| reached delta_t,max: Coulomb sliding
  Vec3 tangential_force_i;       // the tangential part of force_i (in the tangent plane)
};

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
  KOKKOS_FORCEINLINE_FUNCTION ContactResponse evaluate(double overlap, double radius, double effective_mass,
                                                  Vec3 n, Vec3 v_rel, Vec3 w_rel, Vec3 history,
                                                  double dt) const {
    ContactResponse out;
    // sqrt(R* delta) carries the whole overlap dependence of the contact stiffness; writing the
    // forces through it keeps them finite and NaN-free as delta -> 0.
    const double sqrt_r_delta = kx::sqrt(radius * overlap);
    const double elastic = (4.0 / 3.0) * effective_modulus * sqrt_r_delta * overlap;  // |f_cn|

    // Normal: repulsive magnitude along -n on i. Approach (v_n < 0) adds damping, separation
    // subtracts it. The sum is clipped at zero: a contact cannot pull (the dashpot would otherwise
    // glue the spheres together at the end of a rebound). With c_n = 0.3 this gives a restitution
    // coefficient of 0.4231 instead of 0.3352 unclipped, independent of impact speed and size
    // (tests/test_hertz_mindlin.cpp).
    const double v_n = dot(v_rel, n);
    const double gamma_n = normal_damping * kx::sqrt(8 * effective_mass * effective_modulus * sqrt_r_delta);
    const double f_n = max_with(0.0, elastic - gamma_n * v_n);
    out.normal_force = f_n;

    // Tangential: the Mindlin stick range and the Coulomb limit scale with the elastic |f_cn|, as in
    // docs/model.md section 3, not with the damped normal force. The stored spring is turned into the current
    // tangent plane with its length kept, then stretched by this step's slip of j relative to i.
    const Vec3 v_t = v_rel - v_n * n;
    Vec3 delta_t = in_tangent_plane(history, n) + dt * v_t;
    const double delta_t_max = slip_ratio * overlap;
    const double d = norm(delta_t);
    Vec3 f_t;
    if (d < delta_t_max) {
      const double stick = 1 - d / delta_t_max;  // remaining fraction of the stick range
      const double sqrt_stick = kx::sqrt(stick);
      const double f_elastic = friction * elastic * (1 - stick * sqrt_stick);
      // |f_cn| / delta_t,max = (4/3) E* sqrt(R* delta) / slip_ratio: no division by the overlap.
      const double stiffness = (4.0 / 3.0) * effective_modulus * sqrt_r_delta / slip_ratio;
      const double gamma_t =
          tangential_damping * kx::sqrt(6 * friction * effective_mass * stiffness * sqrt_stick);
      // The spring drags i along with j's material point; the dashpot resists the slip rate.
      f_t = gamma_t * v_t;
      if (d > 0) f_t += (f_elastic / d) * delta_t;
    } else {
      // Coulomb sliding: the spring stays at its full length delta_t,max along the slip.
      out.sliding = true;
      if (d > 0) {
        const Vec3 dir = delta_t / d;
        f_t = friction * elastic * dir;
        delta_t = delta_t_max * dir;
      }
    }
    out.tangential_force_i = f_t;
    out.tangential_displacement = delta_t;
    out.force_i = f_t - f_n * n;
    out.rolling_torque_i = -rolling_friction * f_n * rolling_direction(w_rel, dt);
    return out;
  }

  // history projected onto the plane normal to n and rescaled to its old length: the tangent
  // plane turns with the contact between steps, the stored elastic energy should not change.
  KOKKOS_FORCEINLINE_FUNCTION static Vec3 in_tangent_plane(Vec3 history, Vec3 n) {
    const Vec3 projected = history - dot(history, n) * n;
    const double p = norm(projected);
    if (!(p > 0)) return Vec3{};  // history along n (or zero): no tangent direction survives
    return (norm(history) / p) * projected;
  }

  // w_rel / |w_rel|, made continuous at rest: w dt / sqrt(|w dt|^2 + phi0^2) with phi0 the rest
  // angle. The bare unit vector is 0/0 at w_rel = 0 and flips the full torque mu_r |f_n| every
  // step for a particle at rest, so an explicit integrator chatters; below phi0 of relative rotation
  // per step the torque is viscous and vanishes with w_rel. Above ~10 phi0 it is within 0.5 % of
  // the unit vector. Written with dt in the numerator so dt = 0 needs no division.
  KOKKOS_FORCEINLINE_FUNCTION Vec3 rolling_direction(Vec3 w_rel, double dt) const {
    const Vec3 turn = dt * w_rel;
    const double scale = kx::sqrt(norm2(turn) + rolling_rest_angle * rolling_rest_angle);
    if (!(scale > 0)) return Vec3{};
    return turn / scale;
  }
};

}  // namespace fluidize
