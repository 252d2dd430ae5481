#include "apps/run_driver.hpp"

#include <Kokkos_Core.hpp>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "apps/case_setup.hpp"
#include "apps/dem_checkpoint.hpp"
#include "apps/gas_run_report.hpp"
#include "apps/gas_state_io.hpp"
#include "apps/gas_sweep.hpp"
#include "apps/progress_line.hpp"
#include "core/runtime_info.hpp"
#include "io/case_file.hpp"
#include "io/file_hash.hpp"
#include "io/json_writer.hpp"
#include "io/particle_snapshot.hpp"
#include "io/timeseries.hpp"
#include "kernels/analysis/packing_analysis.hpp"

namespace fluidize {

namespace {

volatile std::sig_atomic_t stop_signal = 0;
extern "C" void on_stop_signal(int sig) { stop_signal = sig; }

using Space = Kokkos::DefaultExecutionSpace;
using Solver = DemSolver<Space>;
using Coupler = CfdDemCoupler<Space>;


// Cadences in steps, derived from the case and dt alone, so a restart resumes them exactly.
struct Cadence {
  long long check = 1, snapshot = 0, checkpoint = 0, end = 0;
};

long long steps_for(double interval, double dt) {
  return interval > 0 ? std::max(1LL, std::llround(interval / dt)) : 0;
}

std::vector<int> host_coordination(const Solver& solver) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.coordination());
  return {h.data(), h.data() + h.extent(0)};
}

double total_weight_scale(const PreparedCase& pc, const Vec3& g) {
  // sum over particles of m g d_p: the energy scale of the settle criterion.
  double w = 0;
  for (std::size_t k = 0; k < pc.shapes.size(); ++k)
    w += pc.counts[k] * pc.shapes[k].mass * norm(g) * pc.shapes[k].equivalent_diameter;
  return w > 0 ? w : 1.0;
}

std::string describe_guard_failure(const DemDiagnostics& d, const Solver& solver, const PreparedCase& pc,
                                   const CaseConfig& c) {
  std::ostringstream os;
  os << "run stopped at step " << solver.step_count() << " (t = " << solver.time() << " s): ";
  if (d.first_non_finite >= 0) {
    auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.particles().id);
    os << "particle " << id(d.first_non_finite)
       << " has a non-finite position, velocity or force. Likely cause: the time step (dt = " << pc.params.dt
       << " s, safe bound " << pc.bounds.max_dt << " s) is too large for the contact stiffness (E = "
       << c.material.youngs_modulus << " Pa), or a particle was inserted overlapping.";
  } else {
    const WorstOverlap w = solver.worst_overlap();
    os << "particle " << w.id_i << " overlaps " << (w.id_j >= 0 ? "particle " + std::to_string(w.id_j) : std::string("a wall"))
       << " by " << d.max_overlap_ratio << " of d_p, above guard.max_overlap_fraction = "
       << c.guard.max_overlap_fraction << ". Likely cause: the contacts are too soft for the load (raise "
       << "material.youngs_modulus) or the time step is too large (dt = " << pc.params.dt << " s).";
  }
  return os.str();
}

bool guard_fired(const DemDiagnostics& d, const CaseConfig& c) {
  return d.first_non_finite >= 0 || d.max_overlap_ratio > c.guard.max_overlap_fraction;
}

}  // namespace

int run_case(const RunOptions& opt) {
  CaseConfig config;
  PreparedCase pc;
  try {
    config = load_case_file(opt.case_path);
    pc = prepare_case(config, opt.case_path);
  } catch (const CaseFileError& e) {
    std::cerr << "fluidize: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "fluidize: " << opt.case_path << ": " << e.what() << "\n";
    return 2;
  }
  const std::string case_hash = sha256_hex(config.source_text);
  namespace fs = std::filesystem;
  const fs::path out(opt.output_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) {
    std::cerr << "fluidize: cannot create output directory '" << opt.output_dir << "': " << ec.message() << "\n";
    return 1;
  }

  Solver solver(pc.params, pc.shapes, upload_particles<Space::memory_space>(pc.insertion));
  std::optional<Coupler> coupler;
  GasPhaseRecord gas_record;
  try {
    if (pc.coupling) coupler.emplace(*pc.coupling, solver);
  } catch (const std::exception& e) {
    std::cerr << "fluidize: " << opt.case_path << ": gas: " << e.what() << "\n";
    return 2;
  }
  const bool with_gas = coupler.has_value();
  const GasSweep sweep = with_gas && !config.gas.sweep_velocities.empty()
                             ? GasSweep(config.gas.sweep_velocities, config.gas.sweep_hold_times,
                                        coupler->gas().parameters().dt)
                             : GasSweep();
  const bool turbulent = with_gas && config.gas.turbulence == "k_epsilon";
  const auto columns = timeseries_columns(with_gas, turbulent);
  const double dt = pc.params.dt;
  Cadence cad;
  cad.check = std::max(1LL, steps_for(config.settle.check_interval, dt));
  if (config.output.timeseries_interval > 0) cad.check = steps_for(config.output.timeseries_interval, dt);
  cad.snapshot = steps_for(config.output.snapshot_interval, dt);
  cad.checkpoint = steps_for(config.output.checkpoint_interval, dt);
  cad.end = std::max(1LL, std::llround(config.time.end_time / dt));
  const std::string checkpoint_path = (out / "checkpoint.h5").string();
  const double weight_scale = total_weight_scale(pc, config.gravity);
  double settle_speed = config.settle.max_velocity;
  if (settle_speed <= 0) {
    double d_min = 1e300;
    for (const Shape& s : pc.shapes) d_min = std::min(d_min, s.equivalent_diameter);
    settle_speed = 1e-3 * std::sqrt(norm(config.gravity) * d_min);
  }

  std::optional<TimeseriesWriter> series;
  std::optional<SnapshotWriter> snapshots;
  try {
    if (!opt.restart_path.empty()) {
      const Checkpoint ck = read_checkpoint(opt.restart_path);
      const auto hash = ck.text_attributes.find("case_sha256");
      if (hash == ck.text_attributes.end() || hash->second != case_hash) {
        std::cerr << "fluidize: " << opt.restart_path << ": the checkpoint was written for a different case file "
                  << "(its sha256 differs from " << opt.case_path << "'s); restart with the same case\n";
        return 2;
      }
      if (with_gas) {
        CouplingHostState gas_state;
        if (read_gas_state(ck, gas_state, gas_record)) {
          coupler->restore(gas_state);
          if (sweep.active()) coupler->set_superficial_velocity(sweep.velocity_after(coupler->gas().steps()));
        }
      }
      solver.restart_from(from_checkpoint(ck));
      series.emplace(TimeseriesWriter::resume((out / "timeseries.csv").string(), columns, solver.time()));
      snapshots.emplace(SnapshotWriter::resume(out.string(), solver.time()));
      std::cerr << "fluidize: restarted from " << opt.restart_path << " at step " << solver.step_count()
                << " (t = " << solver.time() << " s)\n";
    } else {
      if (with_gas && config.gas.start == "immediately") {
        coupler->start();
        gas_record.active = true;
      }
      solver.initialize();
      series.emplace((out / "timeseries.csv").string(), columns);
      snapshots.emplace(out.string());
    }
  } catch (const std::exception& e) {
    std::cerr << "fluidize: " << e.what() << "\n";
    return 2;
  }

  auto write_checkpoint_now = [&](const std::string& path) {
    Checkpoint ck = to_checkpoint(solver.export_state());
    if (with_gas) add_gas_state(ck, coupler->export_state(), gas_record);
    ck.text_attributes["case_sha256"] = case_hash;
    ck.text_attributes["fluidize_version"] = query_runtime_info().fluidize_version;
    write_checkpoint(path, ck);
  };
  auto write_snapshot_now = [&]() {
    ParticleSnapshot snap = make_snapshot(solver.export_state(), pc.shapes, host_coordination(solver));
    if (with_gas && gas_record.active) snap.gas = gas_snapshot(*coupler);
    snapshots->write(snap);
  };
  auto row = [&](std::vector<double> values) {
    if (with_gas) {
      const double U = coupler->last().superficial_velocity;
      const auto g = gas_row(gas_record.active, turbulent, U, coupler->last());
      values.insert(values.end(), g.begin(), g.end());
    }
    series->write_row(values);
  };

  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  const int n = solver.particles().size();
  ProgressLine progress(config.output.progress_interval, solver.time(), config.time.end_time, n, opt.quiet);
  const long long first_step = solver.step_count();
  const auto wall_start = std::chrono::steady_clock::now();
  std::string status = "end_time_reached";
  DemDiagnostics diag = solver.diagnostics();
  if (first_step == 0) {
    row({0, 0, diag.kinetic_energy, diag.kinetic_energy / weight_scale, diag.max_speed, double(diag.contacts),
         double(diag.wall_contacts), 0.0, diag.max_overlap_ratio, double(diag.outside_domain),
         double(solver.list_builds()), 0.0, 0.0, double(diag.cohesive_pairs), diag.floor_force_z,
         diag.wall_force_z, diag.momentum_z});
    write_snapshot_now();
  }
  int last_outside = diag.outside_domain;
  int exit_status = 0;
  // A guard (DEM or gas) stops the run: the state goes to failure_checkpoint.h5 for inspection.
  auto stop_for_inspection = [&](const std::string& what) {
    const std::string path = (out / "failure_checkpoint.h5").string();
    write_checkpoint_now(path);
    std::cerr << "fluidize: " << what << " The state was written to " << path << " for inspection.\n";
    status = "failed";
    exit_status = 1;
  };

  try {
    while (solver.step_count() < cad.end) {
      solver.step();
      const long long step = solver.step_count();
      bool gas_step = false;
      if (gas_record.active && coupler->due(step - gas_record.start_step)) {
        coupler->couple();
        gas_step = true;
        const std::string failure = gas_guard_failure(coupler->last());
        if (!failure.empty()) {
          std::ostringstream what;
          what << "run stopped at step " << step << " (t = " << solver.time() << " s): " << failure;
          stop_for_inspection(what.str());
          break;
        }
        const long long done = coupler->gas().steps();
        if (sweep.level_boundary(done) && !sweep.finished(done)) {
          coupler->set_superficial_velocity(sweep.velocity_after(done));
          std::cerr << "fluidize: t = " << solver.time() << " s: sweep level " << sweep.level_after(done) + 1 << " of "
                    << sweep.velocities.size() << ", U = " << sweep.velocity_after(done) << " m/s\n";
        }
      }
      const bool check_now = step % cad.check == 0 || step == cad.end || gas_step;
      if (check_now) {
        diag = solver.diagnostics();
        if (gas_step) {
          const CouplingMeasurement& m = coupler->last();
          const double level = sweep.active() ? sweep.level_of_step(coupler->gas().steps()) : 0;
          gas_record.samples.push_back({solver.time(), level, m.pressure_drop_dynamic, m.bed_height, m.bed_porosity,
                                        m.gas_force_z, diag.floor_force_z, diag.wall_force_z, diag.momentum_z});
        }
        const double ke_per_weight = diag.kinetic_energy / weight_scale;
        row({solver.time(), double(step), diag.kinetic_energy, ke_per_weight, diag.max_speed, double(diag.contacts),
             double(diag.wall_contacts), n ? 2.0 * diag.contacts / n : 0.0, diag.max_overlap_ratio,
             double(diag.outside_domain), double(solver.list_builds()), double(diag.iteration_cap_hits),
             double(diag.deep_overlaps), double(diag.cohesive_pairs), diag.floor_force_z, diag.wall_force_z,
             diag.momentum_z});
        if (guard_fired(diag, config)) {
          stop_for_inspection(describe_guard_failure(diag, solver, pc, config));
          break;
        }
        if (diag.outside_domain != last_outside) {
          std::cerr << "fluidize: warning: " << diag.outside_domain
                    << " particle(s) now have their centre outside the domain (kept, counted in timeseries.csv)\n";
          last_outside = diag.outside_domain;
        }
        progress.update(step - first_step, solver.time(), diag, ke_per_weight);
        if (config.settle.enabled && !gas_record.active && solver.time() >= config.settle.min_time &&
            ke_per_weight < config.settle.max_kinetic_energy_per_weight && diag.max_speed < settle_speed) {
          if (!with_gas) {
            status = "settled";
            break;
          }
          // The seed's protocol: the poured bed is at rest, now the gas comes on.
          coupler->start();
          gas_record.active = true;
          gas_record.start_step = step;
          gas_record.start_time = solver.time();
          std::cerr << "fluidize: bed settled at t = " << solver.time() << " s; gas on at U = "
                    << coupler->gas().parameters().superficial_velocity << " m/s\n";
          write_snapshot_now();
        }
      }
      if (cad.snapshot && step % cad.snapshot == 0) write_snapshot_now();
      if (cad.checkpoint && step % cad.checkpoint == 0) write_checkpoint_now(checkpoint_path);
      if (stop_signal) {
        status = stop_signal == SIGINT ? "interrupted_sigint" : "interrupted_sigterm";
        break;
      }
      if (gas_step && sweep.finished(coupler->gas().steps())) {
        status = "sweep_complete";
        break;
      }
      if (opt.max_steps >= 0 && step >= opt.max_steps) {
        status = "stopped_max_steps";
        break;
      }
    }
    if (exit_status == 0) {
      diag = solver.diagnostics();
      write_checkpoint_now(checkpoint_path);
      write_snapshot_now();
    }
  } catch (const std::exception& e) {
    std::cerr << "fluidize: error at step " << solver.step_count() << ": " << e.what() << "\n";
    return 1;
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const long long steps_done = solver.step_count() - first_step;
  const RuntimeInfo info = query_runtime_info();

  JsonObject summary;
  summary.set("case", config.name).set("status", status);
  summary.set("particles", n).set("steps", solver.step_count()).set("steps_this_run", steps_done);
  summary.set("simulated_time_s", solver.time()).set("dt_s", dt).set("wall_time_s", wall);
  summary.set("particle_steps_per_second", wall > 0 ? double(n) * steps_done / wall : 0.0);
  JsonObject ts;
  ts.set("rayleigh_time_s", pc.bounds.rayleigh_time).set("hertz_time_s", pc.bounds.hertz_time)
      .set("impact_speed_m_s", pc.bounds.impact_speed).set("max_dt_s", pc.bounds.max_dt);
  summary.set("time_step", ts);
  JsonObject cj;
  cj.set("hamaker_J", pc.params.vdw.hamaker).set("h_min_m", pc.params.vdw.h_min).set("h_max_m", pc.params.vdw.h_max)
      .set("walls", pc.params.wall_cohesion);
  summary.set("cohesion", cj);
  JsonObject dj;
  dj.set("kinetic_energy_J", diag.kinetic_energy).set("kinetic_energy_per_weight", diag.kinetic_energy / weight_scale)
      .set("max_speed_m_s", diag.max_speed).set("contacts", diag.contacts).set("wall_contacts", diag.wall_contacts)
      .set("max_overlap_ratio", diag.max_overlap_ratio).set("outside_domain", diag.outside_domain)
      .set("iteration_cap_hits", diag.iteration_cap_hits).set("deep_overlaps", diag.deep_overlaps)
      .set("pair_list_builds", solver.list_builds()).set("cohesive_pairs", diag.cohesive_pairs);
  summary.set("diagnostics", dj);
  const StepTimers& t = solver.timers();
  JsonObject tj;
  tj.set("broad_phase_s", t.broad_phase).set("narrow_phase_s", t.narrow_phase).set("forces_s", t.forces)
      .set("integration_s", t.integration).set("gas_and_coupling_s", with_gas ? coupler->gas_seconds() : 0.0);
  summary.set("timers", tj);

  if (exit_status == 0) {
    const DemHostState s = solver.export_state();
    PackingInput pin{pc.params.box, pc.shapes, s.shape, s.position, s.quaternion, host_coordination(solver)};
    const PackingMeasurement m = measure_packing(pin);
    JsonObject pj;
    pj.set("valid", m.valid).set("method", m.note);
    if (m.valid) {
      pj.set("porosity", m.porosity).set("porosity_standard_error", m.porosity_standard_error)
          .set("coordination_number", m.coordination_number).set("order_parameter", m.order_parameter)
          .set("nematic_order", m.nematic_order).set("bed_height_m", m.bed_height)
          .set("particles_in_region", m.particles_in_region)
          .set("region_z_m", std::vector<double>{m.region_z_lo, m.region_z_hi})
          .set("region_x_m", std::vector<double>{m.region_x_lo, m.region_x_hi});
    }
    summary.set("packing", pj);
  }
  if (with_gas) summary.set("gas", gas_summary(config, pc, *coupler, gas_record, sweep));
  JsonObject prov;
  prov.set("fluidize_version", info.fluidize_version).set("git_commit", info.git_commit)
      .set("kokkos_version", info.kokkos_version).set("execution_space", info.default_execution_space)
      .set("threads", info.concurrency).set("host_simd_lanes", info.host_simd_lanes)
      .set("case_file", opt.case_path).set("case_sha256", case_hash)
      .set("restarted_from", opt.restart_path);
  summary.set("provenance", prov);
  {
    std::ofstream js(out / "summary.json");
    js << summary.dump() << "\n";
  }

  std::cerr << "fluidize: " << status << " at step " << solver.step_count() << " (t = " << solver.time()
            << " s) after " << wall << " s wall\n";
  std::cout << "outputs in " << out.string() << ": summary.json, timeseries.csv, particles.xdmf (ParaView), "
            << "checkpoint.h5" << (exit_status ? ", failure_checkpoint.h5" : "") << "\n";
  if (status.rfind("interrupted", 0) == 0 || status == "stopped_max_steps")
    std::cout << "continue with: fluidize run " << opt.case_path << " -o " << opt.output_dir << " --restart "
              << checkpoint_path << "\n";
  return exit_status;
}

}  // namespace fluidize
