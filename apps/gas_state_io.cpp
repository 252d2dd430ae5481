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
                                           double(m.step.turbulence.limited_cells), m.superficial_velocity};
  c.real_arrays["gas_sample_time"] = record.sample_time;
  c.real_arrays["gas_sample_pressure_drop"] = record.sample_pressure_drop;
  c.real_arrays["gas_sample_bed_height"] = record.sample_bed_height;
  c.real_arrays["gas_sample_bed_porosity"] = record.sample_bed_porosity;
  c.real_arrays["gas_sample_level"] = record.sample_level;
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
  if (v.size() != 15) throw std::runtime_error("checkpoint: gas_last_measurement has the wrong length");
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
  record.sample_time = checkpoint_entry(c.real_arrays, "gas_sample_time");
  record.sample_pressure_drop = checkpoint_entry(c.real_arrays, "gas_sample_pressure_drop");
  record.sample_bed_height = checkpoint_entry(c.real_arrays, "gas_sample_bed_height");
  record.sample_bed_porosity = checkpoint_entry(c.real_arrays, "gas_sample_bed_porosity");
  record.sample_level = checkpoint_entry(c.real_arrays, "gas_sample_level");
  return true;
}

}  // namespace fluidize
