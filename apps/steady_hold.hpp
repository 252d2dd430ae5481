#pragma once
// The pseudo-steady hold of a coupled run (gas.hold, docs/experiments.md): the run ends once the
// dynamic pressure drop, the mean coordination number and the kinetic energy are all steady
// over two successive windows (kernels/analysis/fluidization_curve.hpp), after at least min_time
// of gas. Tested at the gas steps that cross a multiple of a fifth of the window since the gas
// started: a decision of the samples alone, so a restart stops at the same step.
#include <cmath>
#include <vector>

#include "apps/gas_state_io.hpp"
#include "io/case_config.hpp"
#include "kernels/analysis/fluidization_curve.hpp"

namespace fluidize {

class SteadyHold {
 public:
  explicit SteadyHold(const GasConfig& g) : window_(g.hold_steady_window), min_time_(g.hold_min_time) {}

  bool steady(const GasPhaseRecord& r, double now) {
    if (!(window_ > 0) || !r.active || r.samples.size() < 2 || now - r.start_time < min_time_) return false;
    const double quantum = window_ / 5, previous = r.samples[r.samples.size() - 2].time;
    if (std::floor((now - r.start_time) / quantum) == std::floor((previous - r.start_time) / quantum)) return false;
    std::vector<double> t, drop, coordination, energy;
    for (const GasSample& s : r.samples) {
      t.push_back(s.time), drop.push_back(s.pressure_drop), coordination.push_back(s.mean_coordination);
      energy.push_back(s.kinetic_energy);
    }
    const SteadyCriterion c{window_};
    const SteadyWindow w = steady_window(t, drop, c);
    begin_ = w.begin;
    return w.steady && steady_window(t, coordination, c).steady && steady_window(t, energy, c).steady;
  }
  double window_begin() const { return begin_; }

 private:
  double window_ = 0, min_time_ = 0;
  double begin_ = 0;  // the last tested window's start [s]
};

}  // namespace fluidize
