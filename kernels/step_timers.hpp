#pragma once
// Wall-clock time per phase of the step, fenced so each phase is charged its own kernels.
#include <Kokkos_Core.hpp>

namespace fluidize {

struct StepTimers {
  double broad_phase = 0;   // skin check, binning, pair list, history remap
  double narrow_phase = 0;  // contact detection + pair contact law
  double forces = 0;        // walls, the per-particle gather and the second half kick
  double integration = 0;   // first half kick, drift, free rotation and frames

  double total() const { return broad_phase + narrow_phase + forces + integration; }
};

// Adds the time between construction and destruction to `slot`, after a fence.
template <class ExecSpace>
class PhaseTimer {
 public:
  explicit PhaseTimer(double& slot) : slot_(slot) {}
  ~PhaseTimer() {
    ExecSpace().fence();
    slot_ += timer_.seconds();
  }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  double& slot_;
  Kokkos::Timer timer_;
};

}  // namespace fluidize
