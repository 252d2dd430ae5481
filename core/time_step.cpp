#include "core/constants.hpp"
#include "core/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fluidize {

double rayleigh_time(double radius, double density, const Material& m) {
  const double shear_modulus = m.youngs_modulus / (2 * (1 + m.poisson_ratio));
  return pi * radius * std::sqrt(density / shear_modulus) / (0.1631 * m.poisson_ratio + 0.8766);
}

double hertz_contact_time(double effective_mass, double effective_radius, double speed, const Material& m) {
  const double e_star = m.effective_modulus();
  return 2.868 * std::pow(effective_mass * effective_mass / (effective_radius * e_star * e_star * speed), 0.2);
}

TimeStepBounds time_step_bounds(const std::vector<Shape>& shapes, const Material& material, double impact_speed) {
  if (shapes.empty()) throw std::invalid_argument("time step: no particle shapes");
  TimeStepBounds b;
  b.impact_speed = std::max(impact_speed, 1e-3);
  b.rayleigh_time = std::numeric_limits<double>::infinity();
  b.hertz_time = std::numeric_limits<double>::infinity();
  for (const Shape& s : shapes) {
    const double a = s.semi_axes.x, bb = s.semi_axes.y, c = s.semi_axes.z;
    // Stiffness per mass is highest for the thinnest direction: a conservative Rayleigh radius.
    b.rayleigh_time = std::min(b.rayleigh_time, rayleigh_time(std::min({a, bb, c}), s.density, material));
    // The Hertz time is shortest where the contact radius is largest (a flat oblate face).
    const double largest_curvature_radius =
        std::max({a * a / c, c * c / a, bb * bb / c, c * c / bb, a * a / bb, bb * bb / a, a, bb, c});
    b.hertz_time = std::min(
        b.hertz_time, hertz_contact_time(0.5 * s.mass, 0.5 * largest_curvature_radius, b.impact_speed, material));
  }
  b.critical_time = std::min(b.rayleigh_time, b.hertz_time / 5);
  b.max_dt = max_dt_fraction * b.critical_time;
  // t_H(v) = t_H(v0) (v0 / v)^(1/5): the speed at which t_H / 5 = t_crit.
  b.resolved_speed = b.impact_speed * std::pow(b.hertz_time / (5 * b.critical_time), 5);
  b.guard_speed = guard_speed_factor * b.resolved_speed;
  return b;
}

}  // namespace fluidize
