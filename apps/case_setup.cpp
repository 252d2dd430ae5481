#include "apps/case_setup.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "io/case_file.hpp"

namespace fluidize {

namespace {

// The cut-offs of the cohesion section: h_min as given (1 nm, the seed's, by default); h_max as
// given, or where the force between two spheres of the lightest particle's size falls to
// cutoff_weight_fraction of that particle's weight (never beyond 100 h_min in weightlessness). A
// derived h_max is held to the same bound as a given one: a tenth of the thinnest semi-axis.
VanDerWaals cohesion_for(const CaseConfig& c, const std::vector<Shape>& shapes, const std::string& source) {
  VanDerWaals vdw;
  vdw.hamaker = c.material.hamaker_constant;
  vdw.h_min = c.cohesion.h_min;
  if (vdw.hamaker <= 0) return vdw;
  if (c.cohesion.h_max) {
    vdw.h_max = *c.cohesion.h_max;
    return vdw;
  }
  const Shape* lightest = &shapes.front();
  double thinnest = std::numeric_limits<double>::infinity();
  for (const Shape& s : shapes) {
    if (s.mass < lightest->mass) lightest = &s;
    thinnest = std::min({thinnest, s.semi_axes.x, s.semi_axes.y, s.semi_axes.z});
  }
  const double weight = lightest->mass * norm(c.gravity);
  vdw.h_max = weight > 0 ? default_vdw_cutoff(vdw.hamaker, 0.5 * lightest->equivalent_diameter, weight,
                                              c.cohesion.cutoff_weight_fraction, vdw.h_min)
                         : 100 * vdw.h_min;
  vdw.h_max = std::max(vdw.h_max, 2 * vdw.h_min);
  if (vdw.h_max > 0.1 * thinnest) {
    std::ostringstream os;
    os << source << ": cohesion.cutoff_weight_fraction: derives h_max = " << vdw.h_max
       << " m, above 0.1 x the smallest particle semi-axis (" << 0.1 * thinnest
       << " m) where the van der Waals law holds; use a larger fraction or give cohesion.h_max";
    throw CaseFileError(os.str());
  }
  return vdw;
}

// The gas grid over the box, and the gas step K dt checked against the explicit terms' limits:
// viscosity nu dt sum(2/h^2) <= 1/2 and advection U/eps dt / h <= 1/2 with eps = 0.3 (a dense
// bed's interstitial speed); the drag is implicit and sets no limit.
std::optional<CouplingSettings> coupling_for(const CaseConfig& c, const DemParameters& p, const std::string& source) {
  if (!c.gas.enabled) return std::nullopt;
  const GasConfig& g = c.gas;
  CouplingSettings s;
  GasGrid& grid = s.gas.grid;
  grid.lo = p.box.lo;
  grid.nx = g.cells_x;
  grid.ny = g.cells_y;
  grid.nz = g.cells_z;
  grid.h = {c.domain.width / g.cells_x, c.domain.thickness / g.cells_y, c.domain.height / g.cells_z};
  grid.periodic_y = c.domain.periodic_y;
  s.gas.density = g.density;
  s.gas.viscosity = g.viscosity;
  s.gas.superficial_velocity = g.superficial_velocity;
  s.gas.gravity = c.gravity;
  s.gas.cg_tolerance = g.pressure_tolerance;
  s.gas.k_epsilon = g.turbulence == "k_epsilon";
  s.gas.turbulence.inlet_intensity = g.inlet_turbulence_intensity;
  s.gas.turbulence.inlet_length_scale = g.inlet_length_scale;
  s.dem_steps_per_gas_step = g.dem_steps_per_gas_step;
  s.gas.dt = g.dem_steps_per_gas_step * p.dt;
  s.drag_law = g.drag_law == "di_felice"      ? DragLaw::di_felice
               : g.drag_law == "ergun_wen_yu" ? DragLaw::ergun_wen_yu
                                              : DragLaw::hoelzer_sommerfeld;
  s.probe_height = g.probe_height > 0 ? g.probe_height : 0.9 * c.domain.height;
  const double nu = g.viscosity / g.density;
  double inverse_h2 = 1 / (grid.h.x * grid.h.x) + 1 / (grid.h.z * grid.h.z);
  if (grid.ny > 1) inverse_h2 += 1 / (grid.h.y * grid.h.y);
  const double viscous_limit = 0.25 / (nu * inverse_h2);
  const double h_min = std::min(grid.h.x, grid.h.z);
  double fastest = g.superficial_velocity;
  for (double v : g.sweep_velocities) fastest = std::max(fastest, v);
  const double advective_limit =
      fastest > 0 ? 0.5 * h_min * 0.3 / fastest : std::numeric_limits<double>::infinity();
  const double limit = std::min(viscous_limit, advective_limit);
  if (s.gas.dt > limit) {
    std::ostringstream os;
    os << source << ": gas.dem_steps_per_gas_step: the gas step " << g.dem_steps_per_gas_step << " x dt = " << s.gas.dt
       << " s exceeds the stable bound " << limit << " s (viscous " << viscous_limit << " s, advective "
       << advective_limit << " s at U / 0.3); use at most " << std::max(1LL, static_cast<long long>(limit / p.dt))
       << " DEM steps per gas step";
    throw CaseFileError(os.str());
  }
  for (double hold : g.sweep_hold_times)
    if (hold < 2 * s.gas.dt) {
      std::ostringstream os;
      os << source << ": gas.sweep.hold_time: " << hold << " s is shorter than two gas steps (" << 2 * s.gas.dt
         << " s); each velocity must be held long enough to average over";
      throw CaseFileError(os.str());
    }
  return s;
}

}  // namespace

PreparedCase prepare_case(const CaseConfig& c, const std::string& source) {
  PreparedCase pc;
  double d_max = 0;
  for (const ParticleKindConfig& k : c.particles) {
    const Shape s = k.semi_axes ? make_ellipsoid(k.semi_axes->x, k.semi_axes->y, k.semi_axes->z, k.density)
                                : make_spheroid(k.diameter, k.aspect_ratio, k.density);
    pc.shapes.push_back(s);
    pc.counts.push_back(k.count);
    pc.total_particles += k.count;
    d_max = std::max(d_max, s.equivalent_diameter);
  }

  DemParameters& p = pc.params;
  p.box.lo = {0, 0, 0};
  p.box.hi = {c.domain.width, c.domain.thickness, c.domain.height};
  p.box.periodic_y = c.domain.periodic_y;
  p.box.lid = c.domain.lid;
  p.material = c.material;
  p.gravity = c.gravity;
  p.skin = c.neighbor.skin * d_max;
  p.contact_normal = c.contact.normal == "minimum_translation" ? ContactNormal::minimum_translation
                                                               : ContactNormal::geometric_potential;
  p.vdw = cohesion_for(c, pc.shapes, source);
  p.wall_cohesion = c.cohesion.walls;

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

  // The fastest impact: a fall from the top of the insertion region, plus the initial speed.
  const double fall = pc.insertion.region_top - p.box.lo.z;
  const double impact = std::sqrt(2 * norm(c.gravity) * std::max(fall, 0.0)) + c.insertion.initial_speed;
  pc.bounds = time_step_bounds(pc.shapes, c.material, impact);
  if (c.time.dt) {
    if (*c.time.dt > pc.bounds.max_dt) {
      std::ostringstream os;
      os << source << ": time.dt: " << *c.time.dt << " s is above the safe bound " << pc.bounds.max_dt
         << " s (half of min(Rayleigh time " << pc.bounds.rayleigh_time << " s, Hertz time/5 "
         << pc.bounds.hertz_time / 5 << " s at impact speed " << pc.bounds.impact_speed
         << " m/s)); use a smaller dt or leave it unset";
      throw CaseFileError(os.str());
    }
    p.dt = *c.time.dt;
  } else {
    p.dt = c.time.safety_factor * pc.bounds.critical_time;
  }
  pc.coupling = coupling_for(c, p, source);
  return pc;
}

}  // namespace fluidize
