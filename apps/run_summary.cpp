#include "apps/run_summary.hpp"

#include "apps/dem_checkpoint.hpp"
#include "apps/gas_run_report.hpp"
#include "core/runtime_info.hpp"
#include "kernels/analysis/packing_analysis.hpp"

namespace fluidize {

namespace {

JsonObject packing_summary(const RunSummaryInput& in) {
  const DemHostState s = in.solver.export_state();
  PackingInput pin{in.prepared.params.box, in.prepared.shapes,          s.shape, s.position,
                   s.quaternion,           host_coordination(in.solver)};
  const PackingMeasurement m = measure_packing(pin);
  JsonObject pj;
  pj.set("valid", m.valid).set("method", m.note);
  if (m.valid) {
    pj.set("porosity", m.porosity)
        .set("porosity_standard_error", m.porosity_standard_error)
        .set("coordination_number", m.coordination_number)
        .set("order_parameter", m.order_parameter)
        .set("nematic_order", m.nematic_order)
        .set("bed_height_m", m.bed_height)
        .set("particles_in_region", m.particles_in_region)
        .set("region_z_m", std::vector<double>{m.region_z_lo, m.region_z_hi})
        .set("region_x_m", std::vector<double>{m.region_x_lo, m.region_x_hi});
  }
  return pj;
}

}  // namespace

JsonObject run_summary(const RunSummaryInput& in, const RunEnd& end) {
  const PreparedCase& pc = in.prepared;
  const DemDiagnostics& diag = in.diagnostics;
  const int n = in.solver.particles().size();
  JsonObject summary;
  summary.set("case", in.config.name).set("status", end.status);
  summary.set("particles", n).set("steps", in.solver.step_count()).set("steps_this_run", end.steps_this_run);
  summary.set("simulated_time_s", in.solver.time()).set("dt_s", pc.params.dt).set("wall_time_s", end.wall_s);
  summary.set("particle_steps_per_second",
              end.wall_s > 0 ? double(n) * end.steps_this_run / end.wall_s : 0.0);
  JsonObject ts;
  ts.set("rayleigh_time_s", pc.bounds.rayleigh_time)
      .set("hertz_time_s", pc.bounds.hertz_time)
      .set("impact_speed_m_s", pc.bounds.impact_speed)
      .set("approach_speed_source", in.config.derived.approach_speed_source)
      .set("governed_by", pc.bounds.rayleigh_governs() ? "rayleigh_time" : "hertz_time")
      .set("resolved_approach_speed_m_s", pc.bounds.resolved_speed)
      .set("guard_approach_speed_m_s", pc.bounds.guard_speed)
      .set("max_approach_speed_m_s", diag.max_approach_speed)
      .set("max_dt_s", pc.bounds.max_dt);
  summary.set("time_step", ts);
  JsonObject cj;
  cj.set("hamaker_J", pc.params.vdw.hamaker)
      .set("h_min_m", pc.params.vdw.h_min)
      .set("h_max_m", pc.params.vdw.h_max)
      .set("walls", pc.params.wall_cohesion);
  summary.set("cohesion", cj);
  JsonObject dj;
  dj.set("kinetic_energy_J", diag.kinetic_energy)
      .set("kinetic_energy_per_weight", in.kinetic_energy_per_weight)
      .set("max_speed_m_s", diag.max_speed)
      .set("contacts", diag.contacts)
      .set("wall_contacts", diag.wall_contacts)
      .set("max_overlap_ratio", diag.max_overlap_ratio)
      .set("outside_domain", diag.outside_domain)
      .set("iteration_cap_hits", diag.iteration_cap_hits)
      .set("deep_overlaps", diag.deep_overlaps)
      .set("pair_list_builds", in.solver.list_builds())
      .set("cohesive_pairs", diag.cohesive_pairs);
  summary.set("diagnostics", dj);
  const StepTimers& t = in.solver.timers();
  JsonObject tj;
  tj.set("phase_timing", t.enabled)  // off on device backends: the phases below are then 0
      .set("broad_phase_s", t.broad_phase)
      .set("narrow_phase_s", t.narrow_phase)
      .set("forces_s", t.forces)
      .set("integration_s", t.integration)
      .set("gas_and_coupling_s", in.gas ? in.gas->gas_seconds() : 0.0);
  summary.set("timers", tj);
  if (!end.failed) summary.set("packing", packing_summary(in));
  if (in.gas) summary.set("gas", gas_summary(in.config, pc, *in.gas, in.gas_record, in.sweep));
  const RuntimeInfo info = query_runtime_info();
  JsonObject prov;
  prov.set("fluidize_version", info.fluidize_version)
      .set("git_commit", info.git_commit)
      .set("kokkos_version", info.kokkos_version)
      .set("execution_space", info.default_execution_space)
      .set("threads", info.concurrency)
      .set("host_simd_lanes", info.host_simd_lanes)
      .set("case_file", in.options.case_path)
      .set("case_sha256", in.case_hash)
      .set("restarted_from", in.options.restart_path)
      .set("started_from_packing", in.options.from_path);
  summary.set("provenance", prov);
  return summary;
}

}  // namespace fluidize
