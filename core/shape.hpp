#pragma once
// A particle shape: body-frame semi-axes and density, with everything derived from them.
// Particles carry only a shape index; mass, inertia and bounding radius come from here.
#include "core/constants.hpp"
#include "core/vec3.hpp"

namespace fluidize {

struct Shape {
  Vec3 semi_axes;            // (a, b, c) along body x, y, z [m]; a spheroid is (r_e, r_e, r_p)
  double density = 0;        // [kg/m^3]
  double volume = 0;         // [m^3]
  double mass = 0;           // [kg]
  Vec3 inertia;              // principal moments about body x, y, z [kg m^2]
  double bounding_radius = 0;      // largest semi-axis [m]
  double equivalent_diameter = 0;  // volume-equivalent sphere diameter d_p [m]
  double aspect_ratio = 1;   // c / a (spheroids: r_p / r_e)
};

// Spheres take a closed-form contact path (no Newton iteration).
KOKKOS_INLINE_FUNCTION bool is_sphere(const Shape& s) {
  return s.semi_axes.x == s.semi_axes.y && s.semi_axes.y == s.semi_axes.z;
}

KOKKOS_INLINE_FUNCTION Shape make_ellipsoid(double a, double b, double c, double density) {
  Shape s;
  s.semi_axes = {a, b, c};
  s.density = density;
  s.volume = 4.0 / 3.0 * pi * a * b * c;
  s.mass = density * s.volume;
  s.inertia = {s.mass * (b * b + c * c) / 5, s.mass * (a * a + c * c) / 5, s.mass * (a * a + b * b) / 5};
  s.bounding_radius = kx::fmax(a, kx::fmax(b, c));
  s.equivalent_diameter = 2 * kx::cbrt(a * b * c);
  s.aspect_ratio = c / a;
  return s;
}

// Spheroid of volume-equivalent diameter d_p and aspect ratio alpha = r_p / r_e (docs/model.md section 1).
KOKKOS_INLINE_FUNCTION Shape make_spheroid(double d_p, double alpha, double density) {
  const double r_e = 0.5 * d_p / kx::cbrt(alpha);
  const double r_p = 0.5 * d_p * kx::cbrt(alpha * alpha);
  return make_ellipsoid(r_e, r_e, r_p, density);
}

}  // namespace fluidize
