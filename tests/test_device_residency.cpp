// What the DEM step asks of the Kokkos runtime, counted through Kokkos' profiling hooks
// (Kokkos::Tools callbacks): allocations, deallocations, kernel launches, copies and (Kokkos 4;
// 3.4 calls no fence hook) fences per step without a pair-list rebuild and per rebuild. A step
// without a rebuild allocates nothing and copies nothing; the rebuild's counts are held to what
// the code reaches today, so that they can only fall (issue: a rebuild on persistent buffers).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "core/time_step.hpp"
#include "coupling/cfd_dem_coupler.hpp"
#include "kernels/dem_solver.hpp"
#include "kernels/setup/particle_insertion.hpp"
#include "kernels/setup/upload_particles.hpp"
#include "tests/test_harness.hpp"

namespace {

using namespace fluidize;
using Solver = DemSolver<TestExecSpace>;

struct RuntimeCounts {
  long allocations = 0, deallocations = 0, kernels = 0, copies = 0, copies_to_host = 0, fences = 0;
  long value_reads = 0;  // fences for a reduction's value wanted on the host (Kokkos 4 names them)
  RuntimeCounts& operator+=(const RuntimeCounts& o) {
    allocations += o.allocations;
    deallocations += o.deallocations;
    kernels += o.kernels;
    copies += o.copies;
    copies_to_host += o.copies_to_host;
    fences += o.fences;
    value_reads += o.value_reads;
    return *this;
  }
};

void report(const char* what, const RuntimeCounts& c, int steps) {
  std::printf("%s (%d): %.1f allocations, %.1f deallocations, %.1f kernels, %.1f copies (%.1f to the host), "
              "%.1f fences (%.1f for reduction values on the host)\n",
              what, steps, double(c.allocations) / steps, double(c.deallocations) / steps, double(c.kernels) / steps,
              double(c.copies) / steps, double(c.copies_to_host) / steps, double(c.fences) / steps,
              double(c.value_reads) / steps);
}
RuntimeCounts counts;

void on_allocate(Kokkos::Tools::SpaceHandle, const char*, const void*, uint64_t) { ++counts.allocations; }
void on_deallocate(Kokkos::Tools::SpaceHandle, const char*, const void*, uint64_t) { ++counts.deallocations; }
void on_kernel(const char*, uint32_t, uint64_t*) { ++counts.kernels; }
void on_copy(Kokkos::Tools::SpaceHandle dst, const char*, const void*, Kokkos::Tools::SpaceHandle, const char*,
             const void*, uint64_t) {
  ++counts.copies;
  if (std::strcmp(dst.name, "Host") == 0) ++counts.copies_to_host;
}

// Kokkos 4 fences around each callback of a tool that may need it (this one): not the code's own.
void on_fence(const char* name, uint32_t, uint64_t*) {
  if (std::strncmp(name, "Kokkos::Tools::", 15) == 0) return;
  ++counts.fences;
  if (std::strstr(name, "result being") != nullptr) ++counts.value_reads;
  if (std::getenv("FLUIDIZE_SHOW_FENCES")) std::printf("fence %s\n", name);
}

// The counting callbacks on, or all off (nullptr).
void set_callbacks(bool on) {
  namespace kt = Kokkos::Tools::Experimental;
  kt::set_allocate_data_callback(on ? on_allocate : nullptr);
  kt::set_deallocate_data_callback(on ? on_deallocate : nullptr);
  kt::set_begin_parallel_for_callback(on ? on_kernel : nullptr);
  kt::set_begin_parallel_reduce_callback(on ? on_kernel : nullptr);
  kt::set_begin_parallel_scan_callback(on ? on_kernel : nullptr);
  kt::set_begin_deep_copy_callback(on ? on_copy : nullptr);
  kt::set_begin_fence_callback(on ? on_fence : nullptr);
}

// What `work` asks of the runtime.
template <class Work>
RuntimeCounts count(const Work& work) {
  counts = {};
  set_callbacks(true);
  work();
  set_callbacks(false);
  return counts;
}

constexpr double d = 50e-6;

DemParameters cohesive_bed_parameters(const std::vector<Shape>& shapes) {
  DemParameters p;
  p.box.lo = {0, 0, 0};
  p.box.hi = {12 * d, 6 * d, 60 * d};
  p.box.periodic_y = true;
  p.dt = 0.2 * time_step_bounds(shapes, p.material, 0.3).critical_time;
  p.skin = 0.1 * d;
  p.vdw.hamaker = 2.1e-21;
  p.vdw.h_min = 4e-10;
  p.vdw.h_max = 0.05 * d;
  return p;
}

std::vector<Shape> cohesive_bed_shapes() { return {make_spheroid(d, 2.5, 1349.5), make_spheroid(d, 1.0, 1349.5)}; }

std::unique_ptr<Solver> cohesive_bed() {
  const std::vector<Shape> shapes = cohesive_bed_shapes();
  const DemParameters p = cohesive_bed_parameters(shapes);
  InsertionRequest req;
  req.shapes = shapes;
  req.counts = {120, 80};
  req.box = p.box;
  req.region_bottom = 1.5 * d;
  req.region_top = 30 * d;
  req.initial_speed = 0.2;
  req.seed = 5;
  auto solver = std::make_unique<Solver>(p, shapes, upload_particles<TestMemSpace>(insert_particles(req)));
  solver->initialize();
  for (int k = 0; k < 300; ++k) solver->step();
  return solver;
}

struct StepCounts {
  RuntimeCounts plain, rebuild;
  int plain_steps = 0, rebuild_steps = 0;
};

// Steps of the bed, counted apart with and without a pair-list rebuild.
StepCounts count_steps(Solver& solver) {
  StepCounts out;
  for (int k = 0; k < 400 && (out.plain_steps < 20 || out.rebuild_steps < 3); ++k) {
    const int builds = solver.list_builds();
    const RuntimeCounts c = count([&] { solver.step(); });
    const bool rebuilt = solver.list_builds() != builds;
    (rebuilt ? out.rebuild : out.plain) += c;
    (rebuilt ? out.rebuild_steps : out.plain_steps)++;
  }
  return out;
}

// Without phase timing (the default on a GPU) a step without a rebuild fences once: the skin
// test's largest displacement, read back so that the host knows whether to rebuild.
TEST(DeviceResidency, WithoutPhaseTimingAStepFencesOnlyForItsReadBack) {
  auto solver = cohesive_bed();
  solver->set_phase_timing(false);
  solver->reset_timers();
  const StepCounts c = count_steps(*solver);
  ASSERT_GE(c.plain_steps, 20);
  report("without phase timing, per step without a rebuild", c.plain, c.plain_steps);
  EXPECT_EQ(solver->timers().total(), 0.0) << "no timing asked, none done";
#if KOKKOS_VERSION >= 40000
  EXPECT_EQ(c.plain.fences, c.plain_steps);
#endif
}

TEST(DeviceResidency, CountsPerStepAndPerRebuild) {
  auto solver = cohesive_bed();
  solver->set_phase_timing(true);
  const StepCounts counted = count_steps(*solver);
  const RuntimeCounts &plain = counted.plain, &rebuild = counted.rebuild;
  const int plain_steps = counted.plain_steps, rebuild_steps = counted.rebuild_steps;
  ASSERT_GE(plain_steps, 20);
  ASSERT_GE(rebuild_steps, 3);
  report("per step without a rebuild", plain, plain_steps);
  report("per step with a rebuild", rebuild, rebuild_steps);
  EXPECT_EQ(plain.allocations, 0);
  EXPECT_EQ(plain.deallocations, 0);
  EXPECT_EQ(plain.copies, 0);
  // Kick and drift, the skin test, the pair forces, the gather (a device build adds one for the
  // solve counters).
  EXPECT_LE(plain.kernels, (Kokkos::SpaceAccessibility<Kokkos::HostSpace, TestMemSpace>::accessible ? 4 : 5) * plain_steps);
  // Measured 2026-12-24 (Kokkos 3.4.01, OpenMP): 18 allocations and frees, 42 kernels, 2 copies
  // per rebuild: the pair arrays and the list's arrays anew. The reorder (one save and one gather
  // kernel into kept copies) and the two cell sorts (into kept bins) allocate nothing; they made
  // 23 allocations and 15 copies before.
  EXPECT_LE(rebuild.allocations, 18 * rebuild_steps);
  EXPECT_EQ(rebuild.allocations, rebuild.deallocations) << "nothing kept past the rebuild but the new list";
  EXPECT_LE(rebuild.kernels, 43 * rebuild_steps);  // 42 on a host backend
  EXPECT_LE(rebuild.copies, 2 * rebuild_steps);
#if KOKKOS_VERSION >= 40000
  // Measured with Kokkos 4.6.01 (OpenMP): 5 fences per plain step (one per phase timer and the
  // skin test's read-back), 61 per rebuild.
  EXPECT_LE(plain.fences, 5 * plain_steps);
  EXPECT_LE(rebuild.fences, 61 * rebuild_steps);
#endif
}

// One gas step (the coupling: porosity, drag, the gas's projection with its pressure solve) on
// the same bed under a 4 x 1 x 20 grid. Measured and held to what it is today, so that it can
// only fall: the gas step is the next part of the device-resident work.
// Measured 2026-12-24: 129 allocations and frees, 453 kernels (Kokkos 3.4; 324 with Kokkos 4,
// which fills new views by memset), 4 copies; with Kokkos 4 281 fences, 11 of them for a
// reduction's value on the host.
constexpr long GAS_ALLOCATIONS = 129, GAS_KERNELS = 453;

TEST(DeviceResidency, CountsPerGasStep) {
  auto solver = cohesive_bed();
  const DemParameters p = cohesive_bed_parameters(cohesive_bed_shapes());
  CouplingSettings c;
  c.gas.grid.lo = {0, 0, 0};
  c.gas.grid.h = {3 * d, 6 * d, 3 * d};
  c.gas.grid.nx = 4;
  c.gas.grid.ny = 1;
  c.gas.grid.nz = 20;
  c.gas.grid.periodic_y = true;
  c.gas.density = 1.205;
  c.gas.viscosity = 1.8e-5;
  c.gas.gravity = p.gravity;
  c.gas.superficial_velocity = 0.005;
  c.dem_steps_per_gas_step = 10;
  c.gas.dt = c.dem_steps_per_gas_step * p.dt;
  c.probe_height = 50 * d;
  CfdDemCoupler<TestExecSpace> coupler(c, *solver);
  coupler.start();
  RuntimeCounts total;
  const int gas_steps = 10;
  for (int g = 0; g < gas_steps; ++g) {
    for (int k = 0; k < c.dem_steps_per_gas_step; ++k) solver->step();
    total += count([&] { coupler.couple(); });
  }
  report("per gas step", total, gas_steps);
  EXPECT_EQ(total.allocations, total.deallocations);
  EXPECT_LE(total.allocations, GAS_ALLOCATIONS * gas_steps);
  EXPECT_LE(total.kernels, GAS_KERNELS * gas_steps);
  EXPECT_LE(total.copies, 4 * gas_steps);
#if KOKKOS_VERSION >= 40000
  EXPECT_LE(total.fences, 281 * gas_steps);
  EXPECT_LE(total.value_reads, 11 * gas_steps);
#endif
}

}  // namespace
