#pragma once
// A gas velocity sweep (the seed's experiment for the pressure drop curve, U_mf and U_mb): the
// superficial velocities of gas.sweep, each held for its hold time in whole gas steps, so the
// level of any gas step follows from the step count and the level ends alone, and a restart
// (which restores the ends) resumes it exactly. With gas.hold a level may end early, once steady.
#include <algorithm>
#include <cmath>
#include <vector>

namespace fluidize {

struct GasSweep {
  std::vector<double> velocities;  // empty: no sweep
  std::vector<long long> ends;     // gas step count at which each level ends (cumulative)

  GasSweep() = default;
  GasSweep(std::vector<double> v, const std::vector<double>& hold_times, double gas_dt) : velocities(std::move(v)) {
    long long total = 0;
    for (double hold : hold_times) ends.push_back(total += std::max(1LL, std::llround(hold / gas_dt)));
  }

  bool active() const { return !velocities.empty(); }
  // The level whose velocity the next gas step uses, after `gas_steps` steps.
  int level_after(long long gas_steps) const {
    const auto it = std::upper_bound(ends.begin(), ends.end(), gas_steps);
    return static_cast<int>(std::min<std::ptrdiff_t>(it - ends.begin(), std::ptrdiff_t(ends.size()) - 1));
  }
  // The level gas step number `step` (1, 2, ...) ran at.
  int level_of_step(long long step) const { return level_after(step - 1); }
  double velocity_after(long long gas_steps) const { return velocities[level_after(gas_steps)]; }
  long long steps_of_level(int level) const { return ends[level] - (level > 0 ? ends[level - 1] : 0); }
  bool finished(long long gas_steps) const { return active() && gas_steps >= ends.back(); }
  // Ends the level that ran gas step `gas_steps` there (it is steady); the later levels keep
  // their hold times.
  void end_level_at(long long gas_steps) {
    const int level = level_of_step(gas_steps);
    const long long early = ends[level] - gas_steps;
    for (std::size_t j = level; j < ends.size(); ++j) ends[j] -= early;
  }
  // True when the step count just closed a level (so the velocity changes, or the sweep ends).
  bool level_boundary(long long gas_steps) const {
    return active() && std::binary_search(ends.begin(), ends.end(), gas_steps);
  }
};

}  // namespace fluidize
