#include "apps/gas_state_io.hpp"

#include <stdexcept>

namespace fluidize {

void add_gas_state(Checkpoint& c, const CouplingHostState& s, const GasPhaseRecord& record) {
  c.int_attributes["gas_active"] = record.active ? 1 : 0;
  if (!record.active) return;
  c.int_attributes["gas_start_step"] = record.start_step;
  c.real_attributes["gas_start_time"] = record.start_time;
  c.int_attributes["gas_steps"] = s.gas_steps;
  c.real_attributes["gas_time"] = s.gas_time;
  c.real_arrays["gas_porosity"] = s.porosity;
  c.real_arrays["gas_previous_porosity"] = s.previous_porosity;
  c.real_arrays["gas_pressure"] = s.pressure;
  c.real_arrays["gas_velocity_x"] = s.velocity_x;
  c.real_arrays["gas_velocity_y"] = s.velocity_y;
  c.real_arrays["gas_velocity_z"] = s.velocity_z;
  c.real_arrays["particle_fluid_force"] = s.external_force;
  if (!s.turbulent_kinetic_energy.empty()) {
    c.real_arrays["gas_turbulent_kinetic_energy"] = s.turbulent_kinetic_energy;
    c.real_arrays["gas_turbulent_dissipation"] = s.turbulent_dissipation;
  }
  const CouplingMeasurement& m = s.last;
  c.real_arrays["gas_last_measurement"] = {m.pressure_drop, m.pressure_drop_dynamic, m.gas_force_z, m.drag_force_z,
                                           m.bed_height, m.bed_porosity, m.momentum_imbalance,
                                           double(m.step.cg_iterations),
                                           m.step.cg_relative_residual, double(m.step.cg_converged),
                                           m.step.continuity_residual, m.step.max_cfl,
                                           m.step.turbulence.max_viscosity_ratio,
                                           double(m.step.turbulence.limited_cells), m.superficial_velocity,
                                           m.bubble_fraction};
  if (!record.sweep_ends.empty()) c.int_arrays["gas_sweep_ends"] = record.sweep_ends;
  std::vector<double>& samples = c.real_arrays["gas_samples"];  // GasSample::fields per gas step
  c.int_attributes["gas_sample_fields"] = GasSample::fields;
  for (const GasSample& g : record.samples)
    samples.insert(samples.end(), {g.time, g.level, g.pressure_drop, g.bed_height, g.bed_porosity, g.gas_force_z,
                                   g.floor_force_z, g.wall_force_z, g.momentum_z, g.mean_coordination,
                                   g.kinetic_energy});
}


bool read_gas_state(const Checkpoint& c, CouplingHostState& s, GasPhaseRecord& record) {
  const auto active = c.int_attributes.find("gas_active");
  if (active == c.int_attributes.end() || active->second == 0) return false;
  record.active = true;
  record.start_step = checkpoint_entry(c.int_attributes, "gas_start_step");
  record.start_time = checkpoint_entry(c.real_attributes, "gas_start_time");
  s.gas_steps = checkpoint_entry(c.int_attributes, "gas_steps");
  s.gas_time = checkpoint_entry(c.real_attributes, "gas_time");
  s.porosity = checkpoint_entry(c.real_arrays, "gas_porosity");
  s.previous_porosity = checkpoint_entry(c.real_arrays, "gas_previous_porosity");
  s.pressure = checkpoint_entry(c.real_arrays, "gas_pressure");
  s.velocity_x = checkpoint_entry(c.real_arrays, "gas_velocity_x");
  s.velocity_y = checkpoint_entry(c.real_arrays, "gas_velocity_y");
  s.velocity_z = checkpoint_entry(c.real_arrays, "gas_velocity_z");
  s.external_force = checkpoint_entry(c.real_arrays, "particle_fluid_force");
  if (c.real_arrays.count("gas_turbulent_kinetic_energy")) {
    s.turbulent_kinetic_energy = checkpoint_entry(c.real_arrays, "gas_turbulent_kinetic_energy");
    s.turbulent_dissipation = checkpoint_entry(c.real_arrays, "gas_turbulent_dissipation");
  }
  const std::vector<double>& v = checkpoint_entry(c.real_arrays, "gas_last_measurement");
  // 15 entries before the bubble fraction was measured.
  if (v.size() != 15 && v.size() != 16)
    throw std::runtime_error("checkpoint: gas_last_measurement has the wrong length");
  CouplingMeasurement& m = s.last;
  m.pressure_drop = v[0];
  m.pressure_drop_dynamic = v[1];
  m.gas_force_z = v[2];
  m.drag_force_z = v[3];
  m.bed_height = v[4];
  m.bed_porosity = v[5];
  m.momentum_imbalance = v[6];
  m.step.cg_iterations = static_cast<int>(v[7]);
  m.step.cg_relative_residual = v[8];
  m.step.cg_converged = v[9] != 0;
  m.step.continuity_residual = v[10];
  m.step.max_cfl = v[11];
  m.step.turbulence.max_viscosity_ratio = v[12];
  m.step.turbulence.limited_cells = static_cast<int>(v[13]);
  m.superficial_velocity = v[14];
  m.bubble_fraction = v.size() > 15 ? v[15] : 0.0;
  const auto ends = c.int_arrays.find("gas_sweep_ends");
  record.sweep_ends = ends == c.int_arrays.end() ? std::vector<long long>{} : ends->second;
  const std::vector<double>& samples = checkpoint_entry(c.real_arrays, "gas_samples");
  const auto stored = c.int_attributes.find("gas_sample_fields");
  const std::size_t fields = stored == c.int_attributes.end() ? 9 : static_cast<std::size_t>(stored->second);
  if ((fields != 9 && fields != GasSample::fields) || samples.size() % fields != 0)
    throw std::runtime_error("checkpoint: gas_samples has the wrong length");
  record.samples.clear();
  for (std::size_t k = 0; k < samples.size(); k += fields) {
    const double* x = &samples[k];
    record.samples.push_back({x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8], fields > 9 ? x[9] : 0,
                              fields > 9 ? x[10] : 0});
  }
  return true;
}

}  // namespace fluidize
