#pragma once
// Wall-clock time per phase of the step, fenced so each phase is charged its own kernels. The
// fences cost little on a host backend (each kernel ends in a barrier anyway) and a GPU its
// overlap of launches with work: device builds time the phases only when asked.
#include <Kokkos_Core.hpp>

namespace fluidize {

struct StepTimers {
  double broad_phase = 0;   // skin check, binning, pair list, history remap
  double narrow_phase = 0;  // contact detection + pair contact law
  double forces = 0;        // walls, the per-particle gather and the second half kick
  double integration = 0;   // first half kick, drift, free rotation and frames
  bool enabled = true;      // false: no timing, no fences (the slots stay 0)

  double total() const { return broad_phase + narrow_phase + forces + integration; }
};

// Adds the time between construction and destruction to `slot`, after a fence, when the timers
// are enabled.
template <class ExecSpace>
class PhaseTimer {
 public:
  PhaseTimer(const StepTimers& timers, double& slot) : slot_(slot), enabled_(timers.enabled) {}
  ~PhaseTimer() {
    if (!enabled_) return;
    ExecSpace().fence();
    slot_ += timer_.seconds();
  }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  double& slot_;
  bool enabled_;
  Kokkos::Timer timer_;
};

}  // namespace fluidize
