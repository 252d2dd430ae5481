#pragma once
// Shared set-up of the gas-only tests: an empty column with no gravity, the coupling fields of
// no particles at all, and a device view brought to the host.
#include <Kokkos_Core.hpp>
#include <vector>

#include "fluid/gas_solver.hpp"
#include "tests/test_harness.hpp"

namespace fluidize::testing {

// nx x ny x nz cells over width x width x height (square cells across), periodic in y, inflow U.
inline GasParameters gas_column(int nx, int ny, int nz, double width, double height, double U) {
  GasParameters p;
  p.grid.lo = {0, 0, 0};
  p.grid.nx = nx;
  p.grid.ny = ny;
  p.grid.nz = nz;
  p.grid.h = {width / nx, width / nx, height / nz};
  p.grid.periodic_y = true;
  p.superficial_velocity = U;
  p.gravity = {0, 0, 0};
  return p;
}

struct NoParticles {
  using Solver = GasSolver<TestExecSpace>;
  Solver::CellView porosity, solid, drag;
  Solver::CellVecView source;
  explicit NoParticles(int cells) : porosity("eps", cells), solid("s", cells), drag("B", cells), source("S", cells) {
    Kokkos::deep_copy(porosity, 1.0);
  }
};

inline std::vector<double> host_copy(const Kokkos::View<double*, TestMemSpace>& v) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  return std::vector<double>(h.data(), h.data() + h.extent(0));
}

}  // namespace fluidize::testing
