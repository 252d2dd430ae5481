#pragma once
// Lanes of contacts for contact_load (kernels/pair_record.hpp): the packing of lanes::width
// contacts from a pair kernel's inputs into SIMD lanes, and the call of the one contact law on
// them. Host only (core/lanes.hpp).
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

using LoadLanes = PairLoadOf<lanes::Vec3>;

// The largest of a lane group's values.
inline double fastest(const lanes::Real& x) {
  double m = x[0];
  for (int k = 1; k < lanes::width; ++k) m = x[k] > m ? x[k] : m;
  return m;
}

}  // namespace contact_lanes

// contact_load for the lanes of c (the law itself is written once, in kernels/laws/hertz_mindlin.hpp).
inline contact_lanes::LoadLanes contact_loads(const HertzMindlin& law, contact_lanes::ContactInput& c, double dt) {
  return contact_load(law, c.overlap, c.radius, c.normal, c.point, c.r, c.effective_mass, c.v_i, c.v_j, c.w_i, c.w_j,
                      c.tangential, dt);
}

}  // namespace fluidize
#endif
