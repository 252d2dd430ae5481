#include "apps/gas_run_report.hpp"

#include <Kokkos_Core.hpp>
#include <cmath>

#include "core/backends.hpp"
#include "fluid/sphericity.hpp"
#include "io/case_file.hpp"

namespace fluidize {

double ergun_pressure_drop(double U, double eps, double H, double d, double density, double viscosity) {
  const double solid = 1 - eps, e3 = eps * eps * eps;
  return H * (150 * viscosity * U * solid * solid / (e3 * d * d) + 1.75 * density * U * U * solid / (e3 * d));
}

namespace {

// Means over the second half of a level's samples (all samples for level < 0), the pressure
// drop's standard deviation, and the rate of change of the particles' momentum over that window.
struct LevelAverage {
  double time_from = 0, pressure_drop = 0, pressure_drop_std = 0, bed_height = 0, bed_porosity = 0;
  double gas_force_z = 0, floor_force_z = 0, wall_force_z = 0, momentum_rate_z = 0;
  int samples = 0;
};

bool in_level(const GasSample& g, int level) { return level < 0 || static_cast<int>(g.level) == level; }

LevelAverage average_level(const std::vector<GasSample>& samples, int level) {
  LevelAverage a;
  const GasSample* last = nullptr;
  for (const GasSample& g : samples)
    if (in_level(g, level)) last = &g;
  if (!last) return a;
  a.time_from = averaging_window_start(samples, level);
  const GasSample* from = nullptr;
  double sum2 = 0;
  for (const GasSample& g : samples)
    if (in_level(g, level) && g.time >= a.time_from) {
      if (!from) from = &g;
      a.pressure_drop += g.pressure_drop;
      sum2 += g.pressure_drop * g.pressure_drop;
      a.bed_height += g.bed_height;
      a.bed_porosity += g.bed_porosity;
      a.gas_force_z += g.gas_force_z;
      a.floor_force_z += g.floor_force_z;
      a.wall_force_z += g.wall_force_z;
      ++a.samples;
    }
  const double n = a.samples;
  a.pressure_drop /= n;
  a.bed_height /= n;
  a.bed_porosity /= n;
  a.gas_force_z /= n;
  a.floor_force_z /= n;
  a.wall_force_z /= n;
  a.pressure_drop_std = std::sqrt(std::fmax(0.0, sum2 / n - a.pressure_drop * a.pressure_drop));
  if (last->time > from->time) a.momentum_rate_z = (last->momentum_z - from->momentum_z) / (last->time - from->time);
  return a;
}

// The particles' vertical momentum balance over an averaging window, in units of their weight:
// gas force + wall forces - weight = rate of change of momentum; the residual is what sampling
// the forces once per gas step misses.
void set_momentum_balance(JsonObject& o, const LevelAverage& a, double weight) {
  if (!(weight > 0)) return;
  o.set("gas_force_over_weight", a.gas_force_z / weight)
      .set("floor_force_over_weight", a.floor_force_z / weight)
      .set("side_wall_force_over_weight", (a.wall_force_z - a.floor_force_z) / weight)
      .set("momentum_rate_over_weight", a.momentum_rate_z / weight)
      .set("momentum_balance_residual_over_weight",
           (a.gas_force_z + a.wall_force_z - a.momentum_rate_z) / weight - 1.0);
}

}  // namespace

double averaging_window_start(const std::vector<GasSample>& samples, int level) {
  const GasSample* first = nullptr;
  const GasSample* last = nullptr;
  for (const GasSample& g : samples)
    if (in_level(g, level)) {
      if (!first) first = &g;
      last = &g;
    }
  return first ? 0.5 * (first->time + last->time) : -1.0;
}

BedWeight bed_weight(const CaseConfig& c) {
  BedWeight w;
  for (std::size_t k = 0; k < c.particles.size(); ++k) {
    const Shape& s = c.derived.shapes[k];
    w.buoyant += c.particles[k].count * (s.mass - c.gas.density * s.volume) * norm(c.gravity);
    w.weight += c.particles[k].count * s.mass * norm(c.gravity);
  }
  return w;
}

template <class ExecSpace>
JsonObject gas_summary(const CaseConfig& c, const PreparedCase& pc, const CfdDemCoupler<ExecSpace>& coupler,
                       const GasPhaseRecord& r, const GasSweep& sweep) {
  JsonObject g;
  const GasGrid& grid = coupler.gas().grid();
  g.set("superficial_velocity_m_s", c.gas.superficial_velocity).set("drag_law", choice_name(c.gas.drag_law))
      .set("turbulence", choice_name(c.gas.turbulence))
      .set("cells", std::vector<double>{double(grid.nx), double(grid.ny), double(grid.nz)})
      .set("gas_dt_s", coupler.gas().parameters().dt).set("dem_steps_per_gas_step", c.gas.dem_steps_per_gas_step)
      .set("probe_height_m", coupler.settings().probe_height).set("started", r.active)
      .set("start_time_s", r.start_time).set("gas_steps", coupler.gas().steps());
  const BedWeight bed = bed_weight(c);
  const double buoyant_weight = bed.buoyant, weight = bed.weight;
  const double area = c.domain.width * c.domain.thickness;
  g.set("bed_buoyant_weight_per_area_Pa", buoyant_weight / area);
  if (r.active && !r.samples.empty()) {
    const LevelAverage all = average_level(r.samples, -1);
    const CouplingMeasurement& m = coupler.last();
    g.set("mean_pressure_drop_dynamic_Pa", all.pressure_drop).set("averaged_from_s", all.time_from)
        .set("pressure_drop_over_bed_weight", buoyant_weight > 0 ? all.pressure_drop * area / buoyant_weight : 0.0);
    set_momentum_balance(g, all, weight);
    g.set("last_pressure_drop_Pa", m.pressure_drop).set("last_gas_force_z_N", m.gas_force_z)
        .set("bed_height_m", m.bed_height).set("bed_porosity", m.bed_porosity)
        .set("continuity_residual_per_s", m.step.continuity_residual)
        .set("momentum_imbalance", m.momentum_imbalance);
  }
  if (sweep.active() && r.active) {
    // Ergun's diameter: the sphere-equivalent diameter times the sphericity, for one kind only.
    double ergun_d = 0;
    const Shape& s = pc.shapes[0];
    const bool one_spheroid = pc.shapes.size() == 1 && s.semi_axes.x == s.semi_axes.y;
    if (one_spheroid) ergun_d = s.equivalent_diameter * spheroid_sphericity(s.semi_axes.x, s.semi_axes.z);
    std::vector<JsonObject> levels;
    for (int j = 0; j < static_cast<int>(sweep.velocities.size()); ++j) {
      const LevelAverage a = average_level(r.samples, j);
      if (a.samples == 0) break;  // not reached (the run stopped early)
      JsonObject level;
      const double U = sweep.velocities[j];
      level.set("superficial_velocity_m_s", U)
          .set("hold_time_s", sweep.steps_of_level(j) * coupler.gas().parameters().dt)
          .set("averaged_from_s", a.time_from).set("samples", a.samples)
          .set("mean_pressure_drop_dynamic_Pa", a.pressure_drop).set("pressure_drop_std_Pa", a.pressure_drop_std)
          .set("pressure_drop_over_bed_weight", buoyant_weight > 0 ? a.pressure_drop * area / buoyant_weight : 0.0)
          .set("bed_height_m", a.bed_height).set("bed_porosity", a.bed_porosity);
      set_momentum_balance(level, a, weight);
      // The gas force less buoyancy: what the dynamic pressure drop should carry.
      const double dynamic_gas_force = a.gas_force_z - (weight - buoyant_weight);
      if (dynamic_gas_force != 0)
        level.set("pressure_drop_over_gas_force", a.pressure_drop * area / dynamic_gas_force);
      if (ergun_d > 0) {
        const double ergun =
            ergun_pressure_drop(U, a.bed_porosity, a.bed_height, ergun_d, c.gas.density, c.gas.viscosity);
        level.set("ergun_pressure_drop_Pa", ergun).set("pressure_drop_over_ergun", ergun > 0 ? a.pressure_drop / ergun : 0.0);
        // The case's own drag law over a uniform bed of that porosity: its fixed-bed curve.
        const double law = a.bed_height * fixed_bed_pressure_gradient(coupler.settings().drag_law, s.semi_axes.x,
                                                                       s.semi_axes.z, a.bed_porosity, U, c.gas.density,
                                                                       c.gas.viscosity);
        level.set("drag_law_pressure_drop_Pa", law).set("pressure_drop_over_drag_law", law > 0 ? a.pressure_drop / law : 0.0);
      }
      levels.push_back(level);
    }
    g.set("sweep", levels);
  }
  return g;
}

#define FLUIDIZE_INSTANTIATE(Space)                                                                   \
  template JsonObject gas_summary<Space>(const CaseConfig&, const PreparedCase&, const CfdDemCoupler<Space>&, \
                                         const GasPhaseRecord&, const GasSweep&);
FLUIDIZE_FOR_EACH_BACKEND(FLUIDIZE_INSTANTIATE)
#undef FLUIDIZE_INSTANTIATE

}  // namespace fluidize
