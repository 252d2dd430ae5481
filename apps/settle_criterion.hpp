#pragma once
// When a poured bed is at rest (the `settle` keys): after settle.min_time, its kinetic energy per
// sum of m g d_p below settle.max_kinetic_energy_per_weight and its fastest particle below
// settle.max_velocity (by default 1e-3 sqrt(g d_min), a thousandth of the free-fall speed over the
// smallest particle's diameter).
#include <algorithm>
#include <cmath>

#include "apps/case_setup.hpp"

namespace fluidize {

class SettleCriterion {
 public:
  SettleCriterion(const CaseConfig& c, const PreparedCase& pc)
      : enabled_(c.settle.enabled),
        min_time_(c.settle.min_time),
        max_energy_per_weight_(c.settle.max_kinetic_energy_per_weight),
        max_speed_(c.settle.max_velocity) {
    const double g = norm(c.gravity);
    double w = 0, d_min = 1e300;
    for (std::size_t k = 0; k < pc.shapes.size(); ++k) {
      w += pc.counts[k] * pc.shapes[k].mass * g * pc.shapes[k].equivalent_diameter;
      d_min = std::min(d_min, pc.shapes[k].equivalent_diameter);
    }
    weight_scale_ = w > 0 ? w : 1.0;
    if (max_speed_ <= 0) max_speed_ = 1e-3 * std::sqrt(g * d_min);
  }

  // Kinetic energy over the criterion's energy scale, the sum over particles of m g d_p.
  double energy_per_weight(const DemDiagnostics& d) const { return d.kinetic_energy / weight_scale_; }

  bool at_rest(double time, const DemDiagnostics& d) const {
    return enabled_ && time >= min_time_ && energy_per_weight(d) < max_energy_per_weight_ &&
           d.max_speed < max_speed_;
  }

 private:
  bool enabled_;
  double min_time_, max_energy_per_weight_, max_speed_;
  double weight_scale_ = 1;
};

}  // namespace fluidize
