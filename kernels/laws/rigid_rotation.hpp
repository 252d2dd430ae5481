#pragma once
// Torque-free rotation of a rigid body over one step, for the velocity-Verlet scheme on the
// space-frame angular momentum L (docs/contact-algorithms.md section 7; Dullweber, Leimkuhler &
// McLachlan, J. Chem. Phys. 107 (1997) 5840; NO_SQUISH, Miller et al., J. Chem. Phys. 116 (2002) 8649).
// The integrator does: L += dt/2 T; q = rotate_free(q, L, I, dt); L += dt/2 T_new.
//
// The free-body Hamiltonian sum_k L_k^2 / (2 I_k) is split into its three body-axis terms; each
// alone is an exact rotation about one body axis at a constant rate. Composing them
// symmetrically, x(dt/2) y(dt/2) z(dt) y(dt/2) x(dt/2), is time-reversible and second order, keeps
// L exactly fixed in space and |q| = 1, and keeps the energy error bounded.
//
// Written once for one body (Quat, Vec3) and for a lane of bodies (lanes::Quat, lanes::Vec3;
// core/simd.hpp). `small` collects whether every turn stayed within the sin/cos polynomial's
// range: a lane beyond it is redone by the caller with the scalar form, which calls libm there.
#include "core/quaternion.hpp"

namespace fluidize {

// Turns the body by `angle` about its own axis k: q <- q (cos angle/2, sin angle/2 e_k). A vector
// fixed in space, seen from the body, turns the other way: l_body rotates by -angle about e_k.
template <int k, class Q, class V, class R, class M>
KOKKOS_FORCEINLINE_FUNCTION void turn_about_body_axis(Q& q, V& l_body, R angle, M& small) {
  const auto half = small_angle_sincos(0.5 * angle, small);
  const R zero = simd::broadcast<R>(0.0);
  q = hamilton_product(q, Q{half.cos, k == 0 ? half.sin : zero, k == 1 ? half.sin : zero, k == 2 ? half.sin : zero});
  R* l[3] = {&l_body.x, &l_body.y, &l_body.z};
  R& la = *l[(k + 1) % 3];
  R& lb = *l[(k + 2) % 3];
  const auto full = small_angle_sincos(angle, small);
  const R c = full.cos, sn = full.sin;
  const R a_old = la, b_old = lb;
  la = c * a_old + sn * b_old;
  lb = -sn * a_old + c * b_old;
}

// Free rotation over dt with the space-frame angular momentum fixed; returns the new unit
// quaternion (body -> space).
template <class Q, class V, class M>
KOKKOS_FORCEINLINE_FUNCTION Q rotate_free(Q q, V angular_momentum_space, V inertia_body, double dt, M& small) {
  V l_body = transpose_times(rotation_of(q), angular_momentum_space);
  const double h = 0.5 * dt;
  // The rate about body axis k is L_k / I_k, constant while only that axis turns.
  turn_about_body_axis<0>(q, l_body, h * l_body.x / inertia_body.x, small);
  turn_about_body_axis<1>(q, l_body, h * l_body.y / inertia_body.y, small);
  turn_about_body_axis<2>(q, l_body, dt * l_body.z / inertia_body.z, small);
  turn_about_body_axis<1>(q, l_body, h * l_body.y / inertia_body.y, small);
  turn_about_body_axis<0>(q, l_body, h * l_body.x / inertia_body.x, small);
  return normalized_quaternion(q);
}
KOKKOS_INLINE_FUNCTION Quat rotate_free(Quat q, Vec3 angular_momentum_space, Vec3 inertia_body, double dt) {
  bool small = true;
  return rotate_free(q, angular_momentum_space, inertia_body, dt, small);
}

// w = R I^-1 R^T L.
template <class Q, class V>
KOKKOS_FORCEINLINE_FUNCTION V angular_velocity_space(const Q& q, const V& angular_momentum_space, const V& inertia_body) {
  const auto r = rotation_of(q);
  const V l_body = transpose_times(r, angular_momentum_space);
  return times(r, V{l_body.x / inertia_body.x, l_body.y / inertia_body.y, l_body.z / inertia_body.z});
}

// w of a body, or of a lane of bodies of one kind: L / I for isotropic inertia, without the two
// rotations (which agree to rounding).
template <class Q, class V>
KOKKOS_FORCEINLINE_FUNCTION V angular_velocity_of(const Q& q, const V& L, const V& inertia, bool sphere) {
  return sphere ? (1.0 / inertia.x) * L : angular_velocity_space(q, L, inertia);
}

}  // namespace fluidize
