#pragma once
// Torque-free rotation of a rigid body over one step, for the velocity-Verlet scheme on the
// space-frame angular momentum L (docs/contact-algorithms.md 7; Dullweber, Leimkuhler &
// McLachlan, J. Chem. Phys. 107 (1997) 5840; NO_SQUISH, Miller et al., J. Chem. Phys. 116 (2002) 8649).
// The integrator does: L += dt/2 T; q = rotate_free(q, L, I, dt); L += dt/2 T_new.
//
// The free-body Hamiltonian sum_k L_k^2 / (2 I_k) is split into its three body-axis terms; each
// alone is an exact rotation about one body axis at a constant rate. Composing them
// symmetrically, x(dt/2) y(dt/2) z(dt) y(dt/2) x(dt/2), is time-reversible and second order, keeps
// L exactly fixed in space and |q| = 1, and keeps the energy error bounded.
#include "core/quaternion.hpp"

namespace fluidize {

// Turns the body by `angle` about its own axis k: q <- q (cos angle/2, sin angle/2 e_k). A vector
// fixed in space, seen from the body, turns the other way: l_body rotates by -angle about e_k.
KOKKOS_INLINE_FUNCTION void turn_about_body_axis(Quat& q, Vec3& l_body, int k, double angle) {
  const SinCos half = small_angle_sincos(0.5 * angle);
  Vec3 axis;
  axis[k] = half.sin;
  q = q * Quat{half.cos, axis.x, axis.y, axis.z};
  const int a = (k + 1) % 3;
  const int b = (k + 2) % 3;
  const SinCos full = small_angle_sincos(angle);
  const double c = full.cos;
  const double sn = full.sin;
  const double la = l_body[a];
  const double lb = l_body[b];
  l_body[a] = c * la + sn * lb;
  l_body[b] = -sn * la + c * lb;
}

// Free rotation over dt with the space-frame angular momentum fixed; returns the new unit
// quaternion (body -> space).
KOKKOS_INLINE_FUNCTION Quat rotate_free(Quat q, Vec3 angular_momentum_space, Vec3 inertia_body, double dt) {
  Vec3 l_body = rotate_inverse(q, angular_momentum_space);
  const double h = 0.5 * dt;
  // The rate about body axis k is L_k / I_k, constant while only that axis turns.
  turn_about_body_axis(q, l_body, 0, h * l_body.x / inertia_body.x);
  turn_about_body_axis(q, l_body, 1, h * l_body.y / inertia_body.y);
  turn_about_body_axis(q, l_body, 2, dt * l_body.z / inertia_body.z);
  turn_about_body_axis(q, l_body, 1, h * l_body.y / inertia_body.y);
  turn_about_body_axis(q, l_body, 0, h * l_body.x / inertia_body.x);
  return normalized(q);
}

// w = R I^-1 R^T L.
KOKKOS_INLINE_FUNCTION Vec3 angular_velocity_space(Quat q, Vec3 angular_momentum_space, Vec3 inertia_body) {
  const Vec3 l_body = rotate_inverse(q, angular_momentum_space);
  return rotate(q, Vec3{l_body.x / inertia_body.x, l_body.y / inertia_body.y, l_body.z / inertia_body.z});
}

}  // namespace fluidize
