#pragma once
// Particle-fluid forces of docs/model.md section 6 for one particle: drag laws and the pressure-gradient force.
// SI units: velocities [m/s], lengths [m], rho_f [kg/m^3], mu_f [Pa s], forces [N].
//
// All drag forces use the formulation of docs/model.md section 5 (the seed's): the gas feels -grad p - F_pf with
// F_pf holding both drag and -V_p grad p, so a drag law here is the force beyond buoyancy in the
// local pressure gradient. For a packed bed that means n f_d = eps (-dp/dx)_Ergun, and
// n (f_d + f_gradp) = (-dp/dx)_Ergun (tests/test_drag_laws.cpp).
//
// The correlations are written through Re * C_d, which stays finite as Re -> 0: the forces reach
// their Stokes-like limits smoothly and are exactly zero, never NaN, at zero slip.
#include "core/constants.hpp"
#include "core/vec3.hpp"
#include "fluid/sphericity.hpp"

namespace fluidize {

struct DragInput {
  Vec3 slip;            // u_gas - v_particle [m/s]
  double porosity = 1;  // eps of the particle's gas cell, 0 < eps <= 1
  double d_p = 0;       // volume-equivalent diameter [m], 2 (r_e^2 r_p)^(1/3)
  double rho_f = 0;     // gas density [kg/m^3]
  double mu_f = 0;      // gas dynamic viscosity [Pa s]
  double r_e = 0;       // equatorial semi-axis [m] (spheres: r_e = r_p = d_p / 2)
  double r_p = 0;       // polar semi-axis, along `axis` [m]
  Vec3 axis{0, 0, 1};   // unit symmetry axis in the space frame
};

// Re = rho_f d_p eps |u - v| / mu_f (docs/model.md section 6: the interstitial slip times eps, i.e. superficial).
KOKKOS_INLINE_FUNCTION double particle_reynolds(const DragInput& in) {
  return in.rho_f * in.d_p * in.porosity * norm(in.slip) / in.mu_f;
}

// Di Felice (1994) voidage exponent chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2); its Re -> 0
// limit 3.7 is taken at Re = 0 itself (the exponential is below 1e-300 for Re < 1e-36 anyway).
KOKKOS_INLINE_FUNCTION double di_felice_exponent(double re) {
  if (!(re > 0)) return 3.7;
  const double t = 1.5 - kx::log10(re);
  return 3.7 - 0.65 * kx::exp(-0.5 * t * t);
}

// Re * C_d0 of Hoelzer & Sommerfeld (2008); at Re = 0 it is 8/sqrt(phi_par) + 16/sqrt(phi)
// (24 for a sphere: Stokes). phi is clamped to <= 1 so that a sphere's phi = 1 + 1 ulp cannot turn
// (-log10 phi)^0.2 into NaN. That term has an infinite slope at phi = 1: phi = 1 - 1 ulp raises the
// Newton term by 5e-4, and alpha = 1.01 (phi = 1 - 1.8e-5) by 9 %. spheroid_sphericity is exactly 1
// for r_e == r_p, so spheres are exact; near-spheres carry this rounding jitter (far below the
// correlation's own scatter).
KOKKOS_INLINE_FUNCTION double hoelzer_sommerfeld_re_cd(double re, double phi, double phi_perp,
                                                       double phi_par) {
  const double minus_log_phi = kx::fmax(-kx::log10(phi), 0.0);
  const double newton = 0.42 * kx::pow(10.0, 0.4 * kx::pow(minus_log_phi, 0.2)) / phi_perp;
  const double sqrt_phi = kx::sqrt(kx::fmin(phi, 1.0));
  return 8 / kx::sqrt(phi_par) + 16 / sqrt_phi + 3 * kx::sqrt(re) / (sqrt_phi * kx::sqrt(sqrt_phi)) +
         newton * re;
}

// C_d0 = 8/(Re sqrt(phi_par)) + 16/(Re sqrt(phi)) + 3/(sqrt(Re) phi^(3/4))
//        + 0.42 10^(0.4 (-log10 phi)^0.2) / phi_perp.
KOKKOS_INLINE_FUNCTION double hoelzer_sommerfeld_cd(double re, double phi, double phi_perp, double phi_par) {
  return hoelzer_sommerfeld_re_cd(re, phi, phi_perp, phi_par) / re;
}

// Re * C_d of Schiller & Naumann: 24 (1 + 0.15 Re^0.687) below Re = 1000, 0.44 Re above.
KOKKOS_INLINE_FUNCTION double schiller_naumann_re_cd(double re) {
  return re < 1000 ? 24 * (1 + 0.15 * kx::pow(re, 0.687)) : 0.44 * re;
}
KOKKOS_INLINE_FUNCTION double schiller_naumann_cd(double re) { return schiller_naumann_re_cd(re) / re; }

// Re * C_d of Di Felice (1994) for spheres, C_d = (0.63 + 4.8 / sqrt(Re))^2 (Stokes limit 23.04/Re).
KOKKOS_INLINE_FUNCTION double di_felice_re_cd(double re) {
  const double root = 0.63 * kx::sqrt(re) + 4.8;
  return root * root;
}

// f = 0.125 C_d rho_f pi d_p^2 eps^2 |w| w eps^(-chi) with w the slip; since rho_f d_p eps |w| = Re mu_f
// this is (pi/8) mu_f d_p eps^(1-chi) (Re C_d) w, which has no 1/Re left in it.
KOKKOS_INLINE_FUNCTION Vec3 voidage_corrected_drag(const DragInput& in, double re, double re_cd) {
  const double chi = di_felice_exponent(re);
  return (0.125 * pi * in.mu_f * in.d_p * kx::pow(in.porosity, 1 - chi) * re_cd) * in.slip;
}

// Hoelzer-Sommerfeld drag with the orientation-dependent phi_perp and phi_par of the current slip
// direction and the Di Felice voidage correction (docs/model.md section 6). Cost: one R_C and one AGM iteration
// (a handful of square roots each) besides the pow/exp of the correlation.
KOKKOS_INLINE_FUNCTION Vec3 hoelzer_sommerfeld_drag(const DragInput& in) {
  const double speed = norm(in.slip);
  // Zero slip: any orientation will do, the force is proportional to the slip.
  const double cos_beta = speed > 0 ? dot(in.axis, in.slip) / speed : 1.0;
  const double phi = spheroid_sphericity(in.r_e, in.r_p);
  const double phi_perp = crosswise_sphericity(in.r_e, in.r_p, cos_beta);
  const double phi_par = lengthwise_sphericity(in.r_e, in.r_p, cos_beta);
  const double re = particle_reynolds(in);
  return voidage_corrected_drag(in, re, hoelzer_sommerfeld_re_cd(re, phi, phi_perp, phi_par));
}

// Di Felice (1994) for spheres of diameter d_p (r_e, r_p, axis unused).
KOKKOS_INLINE_FUNCTION Vec3 di_felice_sphere_drag(const DragInput& in) {
  const double re = particle_reynolds(in);
  return voidage_corrected_drag(in, re, di_felice_re_cd(re));
}

// Gidaspow (1994): Ergun below eps = 0.8, Wen & Yu at and above, for spheres of diameter d_p.
// The exchange coefficient beta [kg/(m^3 s)] acts on a unit volume of mixture, so one particle gets
// f = beta V_p / (1 - eps) w; the (1 - eps) of beta is cancelled analytically, which keeps the
// Wen-Yu branch finite at eps = 1, where it is the single-sphere Schiller-Naumann drag.
//   Ergun:  beta / (1 - eps) = 150 (1 - eps) mu_f / (eps d_p^2) + 1.75 rho_f |w| / d_p
//   Wen-Yu: beta / (1 - eps) = 0.75 C_d eps rho_f |w| eps^(-2.65) / d_p
//                            = 0.75 (Re C_d) eps^(-2.65) mu_f / d_p^2
// with Re = rho_f d_p eps |w| / mu_f as above (Gidaspow's eps Re_s). The switch at 0.8 is the
// model's own discontinuity.
KOKKOS_INLINE_FUNCTION Vec3 ergun_wen_yu_drag(const DragInput& in) {
  const double eps = in.porosity;
  const double d = in.d_p;
  const double volume = pi * d * d * d / 6;
  double beta_per_solid;
  if (eps < 0.8) {
    beta_per_solid = 150 * (1 - eps) * in.mu_f / (eps * d * d) + 1.75 * in.rho_f * norm(in.slip) / d;
  } else {
    const double re = particle_reynolds(in);
    beta_per_solid = 0.75 * schiller_naumann_re_cd(re) * kx::pow(eps, -2.65) * in.mu_f / (d * d);
  }
  return (volume * beta_per_solid) * in.slip;
}

enum class DragLaw : int { hoelzer_sommerfeld, di_felice, ergun_wen_yu };

KOKKOS_INLINE_FUNCTION Vec3 drag_force(DragLaw law, const DragInput& in) {
  if (law == DragLaw::di_felice) return di_felice_sphere_drag(in);
  if (law == DragLaw::ergun_wen_yu) return ergun_wen_yu_drag(in);
  return hoelzer_sommerfeld_drag(in);
}

// The fixed-bed pressure gradient -dp/dz - rho_f g [Pa/m] the law predicts for a uniform bed of
// porosity eps of spheroids (semi-axes r_e, r_e, r_p) at superficial velocity U: the drag per unit
// volume over eps (the gas carries (1 - s) grad p), orientations uniform in cos(beta) (16 points).
inline double fixed_bed_pressure_gradient(DragLaw law, double r_e, double r_p, double eps, double U, double rho_f,
                                          double mu_f) {
  DragInput in;
  in.porosity = eps;
  in.d_p = 2 * kx::cbrt(r_e * r_e * r_p);
  in.rho_f = rho_f;
  in.mu_f = mu_f;
  in.r_e = r_e;
  in.r_p = r_p;
  in.slip = {0, 0, U / eps};
  double force = 0;
  constexpr int samples = 16;
  for (int k = 0; k < samples; ++k) {
    const double c = (k + 0.5) / samples;
    in.axis = {kx::sqrt(1 - c * c), 0, c};
    force += norm(drag_force(law, in)) / samples;
  }
  const double volume = 4 * pi / 3 * r_e * r_e * r_p;
  return (1 - eps) / volume * force / eps;
}

// f_gradp = -V_p grad p [N], volume [m^3], grad_p [Pa/m].
KOKKOS_INLINE_FUNCTION Vec3 pressure_gradient_force(double volume, Vec3 grad_p) { return (-volume) * grad_p; }

}  // namespace fluidize
