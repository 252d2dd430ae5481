#pragma once
// Van der Waals cohesion between two ellipsoids and between an ellipsoid and a flat wall
// (docs/model.md section 4, seed eq. 5-8; docs/contact-algorithms.md sections 4-6):
//   |f| = (A_H / 12) (eta chi sigma / h^2) Pi(h),   eta chi sigma = 2 / sqrt(det K) = 2 R*,
//   Pi(h) = prod over both particles and their three semi-axes a of a / (a + h/2),
// along the common normal through the closest points, attractive. For equal spheres this is the
// seed's eq. 8, (A/12)(R/h^2)(R/(R + h/2))^6 -> A R/(12 h^2).
// Cut-offs: h is clamped to h_min below (also while overlapping, so the force is continuous through
// contact), and the force is shifted by its value at h_max so that it reaches zero continuously
// there (zero at and beyond h_max). The shift lowers the force by |f(h_max)|, a fraction of about
// (h_min/h_max)^2 of the contact value (1e-4 for h_max = 100 h_min); only the slope jumps at h_max.
#include <cmath>
#include <stdexcept>

#include "kernels/laws/contact_geometry.hpp"
#include "kernels/laws/surface_gap.hpp"
#include "kernels/laws/wall_contact.hpp"

namespace fluidize {

// Pi for one particle: prod over e of a_e / (a_e + h/2). The pair factor is the product of two.
KOKKOS_INLINE_FUNCTION double finite_size_factor(double h, Vec3 semi_axes) {
  const double half = 0.5 * h;
  return semi_axes.x / (semi_axes.x + half) * (semi_axes.y / (semi_axes.y + half)) *
         (semi_axes.z / (semi_axes.z + half));
}

struct VanDerWaals {
  double hamaker = 0;   // A_H [J]
  double h_min = 1e-9;  // lower cut-off [m]: contact separation
  double h_max = 0;     // upper cut-off [m]: no force at and beyond it (the default 0 disables the force)

  // The seed's law at h_eff = max(h, h_min), without the upper cut-off. pi_factor = Pi(h_eff).
  KOKKOS_INLINE_FUNCTION double law(double h_eff, double eta_chi_sigma, double pi_factor) const {
    return hamaker / 12 * eta_chi_sigma / (h_eff * h_eff) * pi_factor;
  }

  // |f| of seed eq. 5 at max(h, h_min), no upper cut-off (what default_vdw_cutoff solves for).
  KOKKOS_INLINE_FUNCTION double unshifted_force(double h, double eta_chi_sigma, Vec3 semi_axes_i,
                                                Vec3 semi_axes_j) const {
    const double he = kx::fmax(h, h_min);
    return law(he, eta_chi_sigma, finite_size_factor(he, semi_axes_i) * finite_size_factor(he, semi_axes_j));
  }

  // Pi_i Pi_j at the upper cut-off: a constant of the two shapes, which a caller may keep.
  KOKKOS_INLINE_FUNCTION double cutoff_factor(Vec3 semi_axes_i, Vec3 semi_axes_j) const {
    const double hc = kx::fmax(h_max, h_min);
    return finite_size_factor(hc, semi_axes_i) * finite_size_factor(hc, semi_axes_j);
  }

  // Force magnitude (> 0 attractive) between two particles at gap h with shape factor
  // eta_chi_sigma. Zero at and beyond h_max (and for a NaN gap), continuous at h_max.
  // cutoff_pi = cutoff_factor(semi_axes_i, semi_axes_j): the shift at h_max from it is the same
  // bits as from the semi-axes, without its six divisions per pair.
  KOKKOS_INLINE_FUNCTION double force_magnitude(double h, double eta_chi_sigma, Vec3 semi_axes_i, Vec3 semi_axes_j,
                                                double cutoff_pi) const {
    if (!(h < h_max) || hamaker == 0) return 0;
    const double shifted = unshifted_force(h, eta_chi_sigma, semi_axes_i, semi_axes_j) -
                           law(kx::fmax(h_max, h_min), eta_chi_sigma, cutoff_pi);
    return kx::fmax(shifted, 0.0);  // h_max <= h_min would otherwise give a repulsion
  }
  KOKKOS_INLINE_FUNCTION double force_magnitude(double h, double eta_chi_sigma, Vec3 semi_axes_i,
                                                Vec3 semi_axes_j) const {
    return force_magnitude(h, eta_chi_sigma, semi_axes_i, semi_axes_j, cutoff_factor(semi_axes_i, semi_axes_j));
  }

  // Flat wall: the pair law with the wall as a particle of infinite radii (W_j = 0, its Pi factor 1):
  //   |f| = (A_H / 6) R_wall / h^2 Pi_i(h),  R_wall = 1/sqrt(det W) at the point closest to the wall,
  // i.e. the sphere-plane -A R/(6 h^2) with the particle's own finite-size factor. For a sphere the
  // exact Hamaker sphere-half-space force is (A R/(6 h^2)) (R/(R + h/2))^2, so this differs from it
  // by the factor R/(R + h/2), 1 - h/(2R): well below the model's own O(h/R) accuracy.
  KOKKOS_INLINE_FUNCTION double wall_force_magnitude(double h, double wall_radius, Vec3 semi_axes) const {
    if (!(h < h_max) || hamaker == 0) return 0;
    const double he = kx::fmax(h, h_min), hc = kx::fmax(h_max, h_min);
    const double shifted = law(he, 2 * wall_radius, finite_size_factor(he, semi_axes)) -
                           law(hc, 2 * wall_radius, finite_size_factor(hc, semi_axes));
    return kx::fmax(shifted, 0.0);
  }
};

// Default h_max: the gap at which the (unshifted) force between two equal spheres of radius
// sphere_radius, (A/12)(R/h^2)(R/(R + h/2))^6, falls to fraction * particle_weight. Pass the
// lighter particle's volume-equivalent radius and weight m g. Returns h_min when the force is
// below that already at contact (no van der Waals force then) or when hamaker == 0.
inline double default_vdw_cutoff(double hamaker, double sphere_radius, double particle_weight, double fraction,
                                 double h_min) {
  if (!(hamaker >= 0) || !(sphere_radius > 0) || !(particle_weight > 0) || !(fraction > 0) || !(h_min > 0))
    throw std::invalid_argument("default_vdw_cutoff: need hamaker >= 0 and positive radius, weight, fraction, h_min");
  const double R = sphere_radius, target = fraction * particle_weight;
  auto force = [&](double h) { return hamaker / 12 * R / (h * h) * std::pow(R / (R + 0.5 * h), 6); };
  if (hamaker == 0 || force(h_min) <= target) return h_min;
  // The force decreases monotonically; without the finite-size factor the answer would be
  // sqrt(A R/(12 target)), which is therefore an upper bracket. Bisection in log h to round-off.
  double lo = h_min, hi = std::sqrt(hamaker * R / (12 * target));
  for (int k = 0; k < 200 && hi - lo > 1e-15 * hi; ++k) {
    const double mid = std::sqrt(lo * hi);
    (force(mid) > target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct VdwPairResult {
  Vec3 force_i;   // on i; j receives -force_i (third law)
  Vec3 torque_i;  // about c_i
  Vec3 torque_j;  // about c_j
  double gap = 0; // measured separation: the minimum gap when separated (a lower bound beyond h_max), -overlap when in contact
  bool active = false;  // a non-zero force was applied
  Vec3 normal;    // common normal i -> j; store it as the next step's warm_normal
  bool converged = true;  // the gap solve converged (true when none was needed)
};

// Van der Waals force and torques for one pair.
//   r = c_j - c_i (minimum image applied); ei, ej with their body semi-axes (for Pi);
//   contact = this step's detect_contact(r, ei, ej, ...) result: when it is touching, h = h_min and
//     the contact normal, contact point and Hertz radius (eta chi sigma = 2 R*) are used, so the
//     force joins the separated branch continuously at contact;
//   warm_normal = the previous step's result.normal (zero vector: cold start);
//   cutoff_pi = law.cutoff_factor(semi_axes_i, semi_axes_j) (the overload below computes it).
// Separated pairs get the exact gap, closest points and curvature from minimum_surface_gap (a pair
// shown farther apart than h_max gets a lower bound of its gap, `gap`, and no force). The
// force acts along the common normal, F_i = +|f| n; the torques use the closest points (which lie
// on one line along n, so any point of that line gives the same torques) as lever arms.
KOKKOS_INLINE_FUNCTION VdwPairResult van_der_waals_pair(const VanDerWaals& law, Vec3 r, const EllipsoidFrame& ei,
                                                        Vec3 semi_axes_i, const EllipsoidFrame& ej, Vec3 semi_axes_j,
                                                        const ContactGeometry& contact, Vec3 warm_normal,
                                                        double cutoff_pi) {
  VdwPairResult out;
  out.normal = warm_normal;
  if (law.hamaker == 0) return out;
  Vec3 lever_i, lever_j, n;
  double magnitude = 0;
  if (contact.touching) {
    n = contact.normal;
    out.gap = -contact.overlap;
    magnitude = law.force_magnitude(-contact.overlap, 2 * contact.radius, semi_axes_i, semi_axes_j, cutoff_pi);
    lever_i = contact.point;
    lever_j = contact.point - r;
  } else {
    // Bounding spheres farther apart than h_max: no force, and no Newton solve needed.
    const double reach_i = kx::fmax(semi_axes_i.x, kx::fmax(semi_axes_i.y, semi_axes_i.z));
    const double reach_j = kx::fmax(semi_axes_j.x, kx::fmax(semi_axes_j.y, semi_axes_j.z));
    const double sphere_gap = norm(r) - reach_i - reach_j;
    if (!(sphere_gap < law.h_max)) {
      out.gap = sphere_gap;  // a lower bound of the true gap
      return out;
    }
    // Solved only as far as needed to know whether the gap is below h_max (no force beyond it).
    const SurfaceGap g = minimum_surface_gap(r, ei, ej, warm_normal, law.h_max);
    n = g.normal;
    out.gap = g.gap;
    out.converged = g.converged;
    magnitude = law.force_magnitude(g.gap, g.curvature_factor, semi_axes_i, semi_axes_j, cutoff_pi);
    lever_i = g.point_i;
    lever_j = g.point_j - r;
  }
  out.normal = n;
  out.active = magnitude > 0;
  out.force_i = magnitude * n;
  out.torque_i = cross(lever_i, out.force_i);
  out.torque_j = cross(lever_j, -out.force_i);
  return out;
}

KOKKOS_INLINE_FUNCTION VdwPairResult van_der_waals_pair(const VanDerWaals& law, Vec3 r, const EllipsoidFrame& ei,
                                                        Vec3 semi_axes_i, const EllipsoidFrame& ej, Vec3 semi_axes_j,
                                                        const ContactGeometry& contact, Vec3 warm_normal) {
  return van_der_waals_pair(law, r, ei, semi_axes_i, ej, semi_axes_j, contact, warm_normal,
                            law.cutoff_factor(semi_axes_i, semi_axes_j));
}

struct VdwWallResult {
  Vec3 force;   // on the particle, towards the wall
  Vec3 torque;  // about the particle's centre
  double gap = 0;  // distance of the closest point from the wall (< 0 when overlapping)
  bool active = false;
};

// Ellipsoid and flat wall, from the detect_wall_contact result of the particle and the wall
// (VanDerWaals::wall_force_magnitude for the law; the closest point is the support point along
// -wall_normal, R_wall its Gaussian radius of curvature 1/sqrt(det W)). The solver's wall loop
// has that result already.
KOKKOS_INLINE_FUNCTION VdwWallResult van_der_waals_wall(const VanDerWaals& law, const WallContact& c,
                                                        Vec3 semi_axes) {
  VdwWallResult out;
  out.gap = -c.overlap;
  const double magnitude = law.wall_force_magnitude(out.gap, c.radius, semi_axes);
  out.active = magnitude > 0;
  out.force = magnitude * c.normal;
  out.torque = cross(c.point, out.force);
  return out;
}

// The same for a wall through plane_point with unit normal wall_normal pointing into the domain.
KOKKOS_INLINE_FUNCTION VdwWallResult van_der_waals_wall(const VanDerWaals& law, Vec3 centre, const EllipsoidFrame& e,
                                                        Vec3 semi_axes, Vec3 plane_point, Vec3 wall_normal) {
  return van_der_waals_wall(law, detect_wall_contact(centre, e, plane_point, wall_normal), semi_axes);
}

}  // namespace fluidize
