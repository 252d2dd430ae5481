#include "apps/restart_validation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace fluidize {

namespace {

[[noreturn]] void refuse(const std::string& array, const std::string& what) {
  throw std::runtime_error("checkpoint: array '" + array + "' " + what + "; the checkpoint is damaged");
}

void require_length(const std::string& array, std::size_t actual, std::size_t items, std::size_t per_item,
                    const char* item) {
  if (actual != items * per_item)
    refuse(array, "has " + std::to_string(actual) + " values for " + std::to_string(items) + " " + item + "s (" +
                      std::to_string(per_item) + " each)");
}

// `per_item` values per particle (or contact, or cell), all finite.
void require_finite(const std::string& array, const std::vector<double>& values, std::size_t items,
                    std::size_t per_item, const char* item) {
  require_length(array, values.size(), items, per_item, item);
  for (std::size_t k = 0; k < values.size(); ++k)
    if (!std::isfinite(values[k]))
      refuse(array, "holds " + std::to_string(values[k]) + " at " + item + " " + std::to_string(k / per_item));
}

void require_unit_quaternions(const std::string& array, const std::vector<double>& q) {
  for (std::size_t i = 0; 4 * i < q.size(); ++i) {
    const double norm = std::sqrt(q[4 * i] * q[4 * i] + q[4 * i + 1] * q[4 * i + 1] + q[4 * i + 2] * q[4 * i + 2] +
                                  q[4 * i + 3] * q[4 * i + 3]);
    if (!(std::abs(norm - 1) <= 1e-6))
      refuse(array, "holds a quaternion of norm " + std::to_string(norm) + " (not a rotation) at particle " +
                        std::to_string(i));
  }
}

}  // namespace

void validate_restart_state(const DemHostState& s, int num_shapes) {
  const std::size_t n = s.id.size(), pairs = s.history_first_id.size();
  require_length("shape", s.shape.size(), n, 1, "particle");
  for (const auto& [name, values] : {std::pair<const char*, const std::vector<double>*>{"position", &s.position},
                                     {"velocity", &s.velocity},
                                     {"angular_momentum", &s.angular_momentum},
                                     {"force", &s.force},
                                     {"torque", &s.torque},
                                     {"reference_position", &s.reference_position}})
    require_finite(name, *values, n, 3, "particle");
  require_finite("quaternion", s.quaternion, n, 4, "particle");
  require_unit_quaternions("quaternion", s.quaternion);
  if (!s.reference_quaternion.empty()) {
    require_finite("reference_quaternion", s.reference_quaternion, n, 4, "particle");
    require_unit_quaternions("reference_quaternion", s.reference_quaternion);
  }
  for (std::size_t i = 0; i < n; ++i)
    if (s.shape[i] < 0 || s.shape[i] >= num_shapes)
      refuse("shape", "holds shape " + std::to_string(s.shape[i]) + " at particle " + std::to_string(i) +
                          ", the case has " + std::to_string(num_shapes));
  std::vector<long long> ids = s.id;
  std::sort(ids.begin(), ids.end());
  if (!ids.empty() && ids.front() < 0) refuse("id", "holds a negative id (" + std::to_string(ids.front()) + ")");
  const auto twin = std::adjacent_find(ids.begin(), ids.end());
  if (twin != ids.end()) refuse("id", "holds id " + std::to_string(*twin) + " twice");

  require_length("history_second_id", s.history_second_id.size(), pairs, 1, "contact");
  require_finite("history_tangential", s.history_tangential, pairs, 3, "contact");
  require_finite("history_warm_start", s.history_warm_start, pairs, 2, "contact");
  require_finite("history_vdw_normal", s.history_vdw_normal, pairs, 3, "contact");
  for (const auto& [name, column] :
       {std::pair<const char*, const std::vector<long long>*>{"history_first_id", &s.history_first_id},
        {"history_second_id", &s.history_second_id}})
    for (std::size_t p = 0; p < pairs; ++p)
      if (!std::binary_search(ids.begin(), ids.end(), (*column)[p]))
        refuse(name, "names particle id " + std::to_string((*column)[p]) +
                         ", which the checkpoint does not hold, at contact " + std::to_string(p));
  if (n > 0 && s.wall_history.size() % n != 0)
    refuse("wall_history", "has " + std::to_string(s.wall_history.size()) + " values, not a multiple of the " +
                               std::to_string(n) + " particles");
  require_finite("wall_history", s.wall_history, s.wall_history.size(), 1, "value");
}

void validate_restart_state(const CouplingHostState& g) {
  const std::size_t cells = g.porosity.size();
  for (const auto& [name, values] :
       {std::pair<const char*, const std::vector<double>*>{"gas_porosity", &g.porosity},
        {"gas_previous_porosity", &g.previous_porosity},
        {"gas_pressure", &g.pressure},
        {"gas_velocity_x", &g.velocity_x},
        {"gas_velocity_y", &g.velocity_y},
        {"gas_velocity_z", &g.velocity_z}}) {
    // The face velocities have one more entry per row than cells: finite is what they share.
    if (values->empty()) refuse(name, "is empty");
    require_finite(name, *values, values->size(), 1, "entry");
  }
  require_finite("particle_fluid_force", g.external_force, g.external_force.size(), 1, "entry");
  for (std::size_t c = 0; c < cells; ++c)
    if (!(g.porosity[c] > 0 && g.porosity[c] <= 1))
      refuse("gas_porosity", "holds " + std::to_string(g.porosity[c]) + " at cell " + std::to_string(c) +
                                 ", outside (0, 1]");
  for (const auto& [name, values] :
       {std::pair<const char*, const std::vector<double>*>{"gas_turbulent_kinetic_energy", &g.turbulent_kinetic_energy},
        {"gas_turbulent_dissipation", &g.turbulent_dissipation}}) {
    require_finite(name, *values, values->size(), 1, "cell");
    for (std::size_t c = 0; c < values->size(); ++c)
      if ((*values)[c] < 0) refuse(name, "holds " + std::to_string((*values)[c]) + " at cell " + std::to_string(c));
  }
}

}  // namespace fluidize
