#pragma once
// The DEM time step from the Rayleigh and Hertz times of the shapes in a case, at the normal
// approach speed of two surfaces the run is expected to reach.
#include <string>
#include <vector>

#include "core/material.hpp"
#include "core/shape.hpp"

namespace fluidize {

struct TimeStepBounds {
  double rayleigh_time = 0;  // shortest Rayleigh wave time over the shapes [s]
  double hertz_time = 0;     // shortest Hertz contact duration at the approach speed [s]
  double impact_speed = 0;   // the approach speed the Hertz time was evaluated at [m/s]
  // t_crit = min(t_R, t_H / 5): the stiffest time scale; a run must resolve it.
  double critical_time = 0;
  // The largest dt accepted from a user: half the critical time.
  double max_dt = 0;
  // The approach speed at which t_H / 5 falls to t_crit: impact_speed when the Hertz time governs,
  // faster when the Rayleigh time does (t_H ~ v^-1/5). Contacts up to it are resolved as planned.
  double resolved_speed = 0;
  // The run stops when a contact approaches faster than this (guard_speed_factor x resolved_speed:
  // such a contact still gets 2^-1/5 = 87 % of the planned steps).
  double guard_speed = 0;
  bool rayleigh_governs() const { return rayleigh_time <= hertz_time / 5; }
};

inline constexpr double max_dt_fraction = 0.5;
inline constexpr double guard_speed_factor = 2.0;

TimeStepBounds time_step_bounds(const std::vector<Shape>& shapes, const Material& material, double impact_speed);

// Rayleigh time of a sphere of radius r: pi r sqrt(rho/G) / (0.1631 nu + 0.8766).
double rayleigh_time(double radius, double density, const Material& material);
// Hertz contact duration of two bodies (effective mass and radius) meeting at speed v, with
// E* from the material: 2.868 (m*^2 / (R* E*^2 v))^(1/5).
double hertz_contact_time(double effective_mass, double effective_radius, double speed, const Material& material);

}  // namespace fluidize
