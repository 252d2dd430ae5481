#pragma once
// Contact of an ellipsoid with a flat wall: closed form through the support function, since
// the deepest point is the surface point whose outward normal is the wall's inward normal reversed.
#include "kernels/laws/curvature.hpp"
#include "kernels/laws/ellipsoid.hpp"

namespace fluidize {

struct WallContact {
  bool touching = false;
  double overlap = 0;  // penetration depth into the wall (> 0 when touching)
  Vec3 point;          // deepest point of the ellipsoid, relative to its centre
  Vec3 normal;         // from the particle to the wall: -wall_normal
  double radius = 0;   // R*: the ellipsoid's Gaussian radius 1/sqrt(det W) there (wall is flat)
};

// Wall through plane_point with unit normal wall_normal pointing INTO the domain. All fields are
// filled whether or not the particle touches, so a caller may also use the gap (-overlap).
KOKKOS_INLINE_FUNCTION WallContact detect_wall_contact(Vec3 centre, const EllipsoidFrame& e, Vec3 plane_point,
                                                       Vec3 wall_normal) {
  WallContact c;
  c.normal = -wall_normal;
  const double reach = support_height(e.Q, c.normal);
  c.overlap = reach - dot(wall_normal, centre - plane_point);
  c.touching = c.overlap > 0;
  c.point = (e.Q * c.normal) / reach;
  c.radius = effective_radius(surface_curvature_tensor(e.A, c.point, c.normal), Mat3{}, c.normal);
  return c;
}

// The same for a sphere of radius R, in closed form: no frame to build, the deepest point R
// along the normal and R* = R (what detect_wall_contact gives a sphere, up to round-off).
KOKKOS_INLINE_FUNCTION WallContact sphere_wall_contact(Vec3 centre, double radius, Vec3 plane_point,
                                                       Vec3 wall_normal) {
  WallContact c;
  c.normal = -wall_normal;
  c.overlap = radius - dot(wall_normal, centre - plane_point);
  c.touching = c.overlap > 0;
  c.point = radius * c.normal;
  c.radius = radius;
  return c;
}

}  // namespace fluidize
