#pragma once
// Contact material of the particles (walls share it, docs/model.md section 3).

namespace fluidize {

struct Material {
  double youngs_modulus = 1e7;   // E [Pa]
  double poisson_ratio = 0.3;    // nu [-]
  double friction = 0.3;         // sliding friction mu_s [-]
  double rolling_friction = 0;   // mu_r [m] (a length: torque = mu_r |F_n|)
  double normal_damping = 0.3;   // c_n [-]
  double tangential_damping = 0.3;  // c_t [-]
  double hamaker_constant = 0;   // A_H [J]; 0 switches cohesion off

  // E* = E / (2 (1 - nu^2)) for two bodies of the same material.
  double effective_modulus() const { return youngs_modulus / (2 * (1 - poisson_ratio * poisson_ratio)); }
};

}  // namespace fluidize
