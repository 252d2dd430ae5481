// `fluidize bench`: particle-steps per second on a settled dense bed, per shape, with the
// time split into broad phase, narrow phase, forces and integration. Threads come from the
// environment (OMP_NUM_THREADS); scripts/bench.sh runs 1 and 2 and writes BENCHMARKS.md.
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "apps/case_setup.hpp"
#include "apps/cli_errors.hpp"
#include "apps/commands.hpp"
#include "apps/dem_checkpoint.hpp"
#include "core/constants.hpp"
#include "coupling/coupled_step.hpp"
#include "io/checkpoint.hpp"
#include "io/case_file.hpp"
#include "kernels/setup/periodic_tiling.hpp"

namespace fluidize::cli {

namespace {

using Space = Kokkos::DefaultExecutionSpace;

// The seed's bed: 60 x 6 x 480 d_p, periodic in the thickness, Table 2 material; `copies` of it
// side by side along the thickness (each with its own column of gas cells).
CaseConfig bench_case(const BenchOptions& o, double alpha, int copies = 1) {
  CaseConfig c;
  c.name = "bench";
  c.seed = 2016;
  ParticleKindConfig k;
  k.count = o.particles * copies;
  k.diameter = o.diameter;
  k.aspect_ratio = alpha;
  k.density = 1349.5;
  c.particles = {k};
  c.material.rolling_friction = 0.01 * o.diameter;
  c.material.hamaker_constant = o.hamaker;
  const double d = o.diameter;
  c.domain.width = 60 * d;
  c.domain.thickness = 6 * d * copies;
  c.domain.height = 480 * d;
  // A dense random fill (solid fraction ~0.28) just above the floor, so the bed forms quickly.
  const double volume = o.particles * pi / 6 * d * d * d;
  c.insertion.region_bottom = 2 * d;
  // At least 5 d_p tall, so that a small bed's region holds its longest particles (up to alpha 10).
  const double fill_top = c.insertion.region_bottom + volume / (0.28 * 60 * d * 6 * d);
  c.insertion.region_top = std::min(std::max(fill_top, c.insertion.region_bottom + 5 * d), 470 * d);
  c.insertion.max_attempts_per_particle = 20000;
  if (o.gas_velocity > 0) {  // the seed's gas grid: 20 x 160 cells of 3 d_p, one across the thickness
    c.gas.enabled = true;
    c.gas.cells_x = 20;
    c.gas.cells_y = copies;
    c.gas.cells_z = 160;
    c.gas.superficial_velocity = o.gas_velocity;
    c.gas.dem_steps_per_gas_step = o.dem_steps_per_gas_step;
  }
  complete_case(c, "bench");
  return c;
}

// The settled bed tiled `copies` times along its periodic thickness: a bed of copies x the
// particles without pouring one.
std::unique_ptr<DemSolver<Space>> tiled_bed(const BenchOptions& o, double alpha, const DemSolver<Space>& bed,
                                            PreparedCase& pc) {
  pc = prepare_case_settings(bench_case(o, alpha, o.tile_y));
  const DemHostState state = tile_along_y(bed.export_state(), 6 * o.diameter, o.tile_y);
  auto solver = std::make_unique<DemSolver<Space>>(pc.params, pc.shapes,
                                                   ParticleState<Space::memory_space>(static_cast<int>(state.id.size())));
  solver->restart_from(state);
  solver->rebuild_pairs_if_needed(true);
  return solver;
}

}  // namespace

int run_bench(const BenchOptions& o) {
  namespace fs = std::filesystem;
  fs::create_directories(o.bed_dir);
  const int threads = Space().concurrency();
  const bool gas = o.gas_velocity > 0;
  if (gas) {
    std::printf("| alpha | particles | threads | U [m/s] | DEM steps per gas step | coupled DEM steps/s | particle-steps/s | gas + coupling share | DEM share |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
  } else {
    std::printf("| alpha | particles | threads | contacts/particle | candidate pairs | particle-steps/s | broad | narrow | forces | integrate | proven apart |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  }
  for (double alpha : o.alphas) {
    PreparedCase pc;
    try {
      pc = prepare_case(bench_case(o, alpha));
    } catch (const std::exception& e) {
      std::cerr << "fluidize bench: " << e.what() << "\n";
      return exit_usage;
    }
    auto bed_solver = std::make_unique<DemSolver<Space>>(pc.params, pc.shapes, upload_particles<Space::memory_space>(pc.insertion));
    {
      DemSolver<Space>& solver = *bed_solver;
      std::ostringstream name;
      name << "bed-alpha-" << alpha << "-n" << o.particles << "-d" << o.diameter << "-A" << o.hamaker << ".h5";
      const fs::path bed = fs::path(o.bed_dir) / name.str();
      if (fs::exists(bed)) {
        solver.restart_from(from_checkpoint(read_checkpoint(bed.string())));
        // A restart keeps the checkpoint's particle order (so that it continues bitwise); a bed
        // cached by an older build may predate the cell order: sort it now, as a list build would.
        solver.rebuild_pairs_if_needed(true);
      } else {
        std::fprintf(stderr, "bench: pouring the alpha = %g bed for %g s (once; cached in %s)\n", alpha, o.settle_time,
                     bed.string().c_str());
        solver.initialize();
        const long long steps = std::llround(o.settle_time / pc.params.dt);
        Kokkos::Timer t;
        for (long long s = 1; s <= steps; ++s) {
          solver.step();
          if (s % 5000 == 0)
            std::fprintf(stderr, "bench: alpha %g step %lld/%lld, %.0f s\n", alpha, s, steps, t.seconds());
        }
        write_checkpoint(bed.string(), to_checkpoint(solver.export_state()));
      }
    }
    if (o.tile_y > 1) bed_solver = tiled_bed(o, alpha, *bed_solver, pc);
    DemSolver<Space>& solver = *bed_solver;
    if (gas) {
      // Coupled steps on the settled bed: the gas comes on, a warm-up of a few gas steps, then
      // the measured steps with the time split between the DEM and the gas with its coupling.
      CfdDemCoupler<Space> coupler(*pc.coupling, solver);
      CoupledStep<Space> step(solver, &coupler);
      step.start_gas();
      const int k = o.dem_steps_per_gas_step;
      for (int s = 0; s < 5 * k; ++s) step.advance();
      const double gas_before = coupler.gas_seconds();
      Kokkos::fence();
      Kokkos::Timer timer;
      for (int s = 0; s < o.steps; ++s) step.advance();
      Kokkos::fence();
      const double wall = timer.seconds();
      const double gas_share = (coupler.gas_seconds() - gas_before) / wall;
      const int n = solver.particles().size();
      std::printf("| %g | %d | %d | %g | %d | %.4g | %.3g M | %.0f %% | %.0f %% |\n", alpha, n, threads, o.gas_velocity, k,
                  o.steps / wall, double(n) * o.steps / wall / 1e6, 100 * gas_share, 100 * (1 - gas_share));
      std::fflush(stdout);
      continue;
    }
    // Warm up (first-touch, list build), then measure.
    for (int s = 0; s < 50; ++s) solver.step();
    const DemDiagnostics d = solver.diagnostics();
    solver.set_phase_timing(true);  // the split below (off by default on a GPU: its fences cost)
    solver.reset_timers();
    Kokkos::fence();
    Kokkos::Timer timer;
    for (int s = 0; s < o.steps; ++s) solver.step();
    Kokkos::fence();
    const double wall = timer.seconds();
    const StepTimers& t = solver.timers();
    const int n = solver.particles().size();
    const double rate = double(n) * o.steps / wall;
    auto pct = [&](double x) { return 100.0 * x / t.total(); };
    // The share of the candidates the spheroid kernel leaves unread at the last step (spheres:
    // 0, their kernel tests every candidate).
    const double apart = 100.0 * solver.pairs_proven_apart() / std::max(1, solver.num_candidate_pairs());
    std::printf("| %g | %d | %d | %.2f | %d | %.3g M | %.0f %% | %.0f %% | %.0f %% | %.0f %% | %.0f %% |\n", alpha, n,
                threads, 2.0 * d.contacts / n, solver.num_candidate_pairs(), rate / 1e6, pct(t.broad_phase),
                pct(t.narrow_phase), pct(t.forces), pct(t.integration), apart);
    std::fflush(stdout);
  }
  return exit_ok;
}

}  // namespace fluidize::cli
