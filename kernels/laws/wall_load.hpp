#pragma once
// What a flat wall puts on a particle at one step: the Hertz-Mindlin load of the contact when the
// particle touches it (the wall is at rest and of infinite mass: the particle's own mass is the
// effective mass), and the sphere-plane van der Waals attraction within h_max, touching or not.
#include "core/shape.hpp"
#include "kernels/laws/hertz_mindlin.hpp"
#include "kernels/laws/van_der_waals.hpp"
#include "kernels/laws/wall_contact.hpp"

namespace fluidize {

struct WallLoad {
  Vec3 force;            // contact and cohesion together [N]
  Vec3 contact_torque;   // about the centre: the contact force's moment and the rolling torque [N m]
  Vec3 cohesion_torque;  // about the centre [N m]
  Vec3 tangential;       // the wall's tangential spring after the step (zero when apart) [m]
  bool touching = false;
  double overlap_ratio = 0;  // overlap / d_p
  double approach_speed = 0;  // of the contact point towards the wall while touching [m/s]
};

// `c` is the wall contact's geometry (detect_wall_contact or sphere_wall_contact), `v` and `w` the
// particle's velocity and angular velocity, `history` the wall spring before the step. The two
// torques stay apart so that a caller adds them in the order of the other loads.
KOKKOS_FORCEINLINE_FUNCTION WallLoad wall_load(const HertzMindlin& law, const VanDerWaals& vdw, bool cohesion,
                                               const WallContact& c, const Shape& s, Vec3 v, Vec3 w, Vec3 history,
                                               double dt) {
  WallLoad load;
  if (c.touching) {
    const Vec3 v_rel = -(v + cross(w, c.point));
    const ContactResponse r = law.evaluate(c.overlap, c.radius, s.mass, c.normal, v_rel, w, history, dt);
    load.tangential = r.tangential_displacement;
    load.force += r.force_i;
    load.contact_torque = cross(c.point, r.force_i) + r.rolling_torque_i;
    load.touching = true;
    load.overlap_ratio = c.overlap / s.equivalent_diameter;
    load.approach_speed = -r.normal_velocity;
  }
  if (cohesion) {
    const VdwWallResult attraction = van_der_waals_wall(vdw, c, s.semi_axes);
    load.force += attraction.force;
    load.cohesion_torque = attraction.torque;
  }
  return load;
}

}  // namespace fluidize
