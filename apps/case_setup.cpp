#include "apps/case_setup.hpp"

#include <algorithm>

namespace fluidize {

namespace {

// The gas grid over the box and the coupling's settings; the case reader has checked the gas
// step against its stability bound.
CouplingSettings coupling_for(const CaseConfig& c, const DemParameters& p) {
  const GasConfig& g = c.gas;
  CouplingSettings s;
  GasGrid& grid = s.gas.grid;
  grid.lo = p.box.lo;
  grid.nx = g.cells_x;
  grid.ny = g.cells_y;
  grid.nz = g.cells_z;
  grid.h = c.derived.gas_cell;
  grid.periodic_y = c.domain.periodic_y;
  s.gas.density = g.density;
  s.gas.viscosity = g.viscosity;
  s.gas.superficial_velocity = g.superficial_velocity;
  s.gas.gravity = c.gravity;
  s.gas.cg_tolerance = g.pressure_tolerance;
  s.gas.k_epsilon = g.turbulence == GasTurbulence::k_epsilon;
  s.gas.turbulence.inlet_intensity = g.inlet_turbulence_intensity;
  s.gas.turbulence.inlet_length_scale = g.inlet_length_scale;
  s.dem_steps_per_gas_step = g.dem_steps_per_gas_step;
  s.gas.dt = c.derived.gas_dt;
  s.drag_law = g.drag_law;
  s.probe_height = c.derived.probe_height;
  return s;
}

}  // namespace

PreparedCase prepare_case_settings(const CaseConfig& c) {
  PreparedCase pc;
  pc.shapes = c.derived.shapes;
  double d_max = 0;
  for (std::size_t k = 0; k < c.particles.size(); ++k) {
    pc.counts.push_back(c.particles[k].count);
    pc.total_particles += c.particles[k].count;
    d_max = std::max(d_max, pc.shapes[k].equivalent_diameter);
  }

  DemParameters& p = pc.params;
  p.box.lo = {0, 0, 0};
  p.box.hi = {c.domain.width, c.domain.thickness, c.domain.height};
  p.box.periodic_y = c.domain.periodic_y;
  p.box.lid = c.domain.lid;
  p.material = c.material;
  p.gravity = c.gravity;
  p.skin = c.neighbor.skin * d_max;
  p.contact_normal = c.contact.normal;
  p.vdw.hamaker = c.material.hamaker_constant;
  p.vdw.h_min = c.cohesion.h_min;
  p.vdw.h_max = c.derived.h_max;
  p.wall_cohesion = c.cohesion.walls;
  p.dt = c.derived.dt;
  pc.bounds = c.derived.time_step;
  if (c.gas.enabled) pc.coupling = coupling_for(c, p);
  return pc;
}

PreparedCase prepare_case(const CaseConfig& c) {
  PreparedCase pc = prepare_case_settings(c);
  const DemParameters& p = pc.params;
  InsertionRequest req;
  req.shapes = pc.shapes;
  req.counts = pc.counts;
  req.box = p.box;
  req.region_bottom = c.insertion.region_bottom;
  req.region_top = c.insertion.region_top;
  req.initial_speed = c.insertion.initial_speed;
  req.max_attempts_per_particle = c.insertion.max_attempts_per_particle;
  req.seed = c.seed;
  pc.insertion = insert_particles(req);
  return pc;
}

}  // namespace fluidize
