#pragma once
// Lanes of pairs for the GP solve (kernels/laws/contact_geometry.hpp, solve_gp, written once for
// one pair and for a lane): the packing of lanes::width pairs into SIMD lanes and the unpacking of
// their results into ContactGeometry. A warm-started pair of a dense bed takes the same path as
// its neighbours (one or two evaluations per root), so the lanes rarely idle; each lane computes
// the one-pair bits, so a run does not depend on which pairs share a register. Host only
// (core/lanes.hpp).
#include "core/lanes.hpp"
#include "kernels/laws/contact_geometry.hpp"

#if FLUIDIZE_HOST_LANES
namespace fluidize {

// out[k] = detect_contact(r[k], A_i[k], A_j[k], warm_s[k], warm_s_j[k]) for the lanes k < count,
// bitwise, given the shape matrices A of both ellipsoids in lanes (lanes from count on repeat
// lane 0). Returns a bit per lane whose pair has a centre inside the other ellipsoid: GP has no
// root there, and those (rare) outputs are left to the scalar deep-overlap path of the caller.
inline int detect_contacts(int count, const lanes::Vec3& r, const lanes::Symmetric& Ai,
                           const lanes::Symmetric& Aj, lanes::Real warm_i, lanes::Real warm_j,
                           ContactGeometry* out) {
  const contact_detail::GpSolveOf<lanes::Vec3> gp = contact_detail::solve_gp(r, Ai, Aj, warm_i, warm_j);
  int deep_lanes = 0;
  for (int k = 0; k < count; ++k) {
    if (gp.deep[k]) {
      deep_lanes |= 1 << k;
      continue;
    }
    // Field by field: building a ContactGeometry and copying it was a tenth of a spheroid step.
    ContactGeometry& c = out[k];
    const bool solved_j = gp.solved_j[k] != 0, touched = gp.touching_roots[k] != 0;
    c.s_i = gp.s_i[k];
    c.s_j = solved_j ? gp.s_j[k] : 0.0;
    c.iterations = static_cast<int>(gp.state.iterations[k]);  // lanes that stopped at s_i counted no further
    c.hit_iteration_cap = gp.state.capped[k] != 0;
    c.deep_overlap = false;
    c.overlap = touched ? gp.geometry.overlap[k] : 0.0;
    c.touching = touched && c.overlap > 0;
    c.normal = touched ? lanes::lane(gp.geometry.normal, k) : Vec3{};
    c.point = touched ? lanes::lane(gp.geometry.point, k) : Vec3{};
    c.deepest_i = touched ? lanes::lane(gp.deepest_i, k) : Vec3{};
    c.deepest_j = touched ? lanes::lane(gp.deepest_j, k) : Vec3{};
    c.radius = touched ? gp.geometry.radius[k] : 0.0;
  }
  return deep_lanes;
}

// The lanes of a Symmetric from rows idx[0..count) of a view of (n, 6) symmetric matrices, and
// of a Vec3 from host values; lanes from count on repeat lane 0.
template <class View>
inline lanes::Symmetric load_symmetric_lanes(const View& a, const int* idx, int count) {
  lanes::Symmetric m;
  for (int k = 0; k < lanes::width; ++k) {
    const int i = idx[k < count ? k : 0];
    m.xx[k] = a(i, 0), m.yy[k] = a(i, 1), m.zz[k] = a(i, 2);
    m.xy[k] = a(i, 3), m.xz[k] = a(i, 4), m.yz[k] = a(i, 5);
  }
  return m;
}
inline lanes::Vec3 load_lanes(const Vec3* v, int count) {
  lanes::Vec3 l;
  for (int k = 0; k < lanes::width; ++k) lanes::set_lane(l, k, v[k < count ? k : 0]);
  return l;
}
inline lanes::Real load_lanes(const double* v, int count) {
  lanes::Real l{};
  for (int k = 0; k < lanes::width; ++k) l[k] = v[k < count ? k : 0];
  return l;
}

}  // namespace fluidize
#endif
