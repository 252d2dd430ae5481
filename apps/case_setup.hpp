#pragma once
// From a validated case to a ready solver: shapes, box, time step, inserted particles.
#include <optional>
#include <string>
#include <vector>

#include "core/particles.hpp"
#include "core/time_step.hpp"
#include "coupling/cfd_dem_coupler.hpp"
#include "io/case_config.hpp"
#include "kernels/dem_solver.hpp"
#include "kernels/setup/particle_insertion.hpp"
#include "kernels/setup/upload_particles.hpp"

namespace fluidize {

struct PreparedCase {
  std::vector<Shape> shapes;
  std::vector<int> counts;
  DemParameters params;
  TimeStepBounds bounds;
  InsertionResult insertion;
  int total_particles = 0;
  std::optional<CouplingSettings> coupling;  // set when the case has a gas section
};

// The solver's parameters from a case the reader has validated and derived (time step, cut-offs,
// gas step), and the inserted particles. Insertion failures (std::runtime_error) name the setting
// to change.
PreparedCase prepare_case(const CaseConfig& config);
// The same without the insertion (for a state that comes from elsewhere: a tiled bed).
PreparedCase prepare_case_settings(const CaseConfig& config);

}  // namespace fluidize
