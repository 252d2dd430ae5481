#pragma once
// The pseudo-steady hold of a coupled run (gas.hold, docs/experiments.md): the run (with a sweep,
// the level) ends once the dynamic pressure drop, the mean coordination number and the kinetic
// energy are all steady over two successive windows (kernels/analysis/fluidization_curve.hpp),
// after at least min_time of gas (of the level). Tested at the gas steps that cross a multiple of
// a fifth of the window since the gas (the level) started: a decision of the samples alone, so a
// restart stops at the same step.
#include <cmath>
#include <vector>

#include "apps/gas_state_io.hpp"
#include "io/case_config.hpp"
#include "kernels/analysis/fluidization_curve.hpp"

namespace fluidize {

class SteadyHold {
 public:
  explicit SteadyHold(const GasConfig& g) : window_(g.hold_steady_window), min_time_(g.hold_min_time) {}

  bool active() const { return window_ > 0; }

  // Over every sample, or with level >= 0 over that sweep level's, which starts at the previous
  // level's last sample.
  bool steady(const GasPhaseRecord& r, double now, int level = -1) {
    if (!active() || !r.active || r.samples.size() < 2) return false;
    double start = r.start_time;
    std::size_t first = 0;
    if (level >= 0) {
      while (first < r.samples.size() && r.samples[first].level < level) start = r.samples[first++].time;
    }
    if (now - start < min_time_ || r.samples.size() - first < 2) return false;
    const double quantum = window_ / 5, previous = r.samples[r.samples.size() - 2].time;
    if (std::floor((now - start) / quantum) == std::floor((previous - start) / quantum)) return false;
    std::vector<double> t, drop, coordination, energy;
    for (std::size_t k = first; k < r.samples.size(); ++k) {
      const GasSample& s = r.samples[k];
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
