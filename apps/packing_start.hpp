#pragma once
// A run that starts from another run's packing (`fluidize run CASE --from PACKING.h5`): one pour
// serves every gas velocity of an experiment, as in the seed. The particles, their shapes, the
// material, the cohesion, gravity and the box must be the packing's; the gas, its velocity and the
// times are the new case's, and the clock starts again at zero.
#include <stdexcept>
#include <string>

#include "io/case_config.hpp"
#include "io/checkpoint.hpp"
#include "kernels/dem_solver.hpp"

namespace fluidize {

// A packing that does not fit the case (exit status 2).
class PackingMismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The first difference between the case the packing was poured with and `config`, as
// "key (packing P, this case C)", or "" when they agree on everything a packing fixes.
std::string packing_difference(const CaseConfig& packing_case, const CaseConfig& config);

// The packing's particles at step 0, time 0, with their contact histories. Throws
// PackingMismatch naming the first difference (or a packing written before checkpoints carried
// their case).
DemHostState packing_state(const Checkpoint& packing, const std::string& packing_path, const CaseConfig& config);

}  // namespace fluidize
