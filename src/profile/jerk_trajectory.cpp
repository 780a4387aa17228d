#include "takt/profile/jerk_trajectory.hpp"

#include <cassert>
#include <cmath>

#include "takt/profile/piecewise_jerk_profile.hpp"

namespace takt {

JerkTrajectory::JerkTrajectory(const State& start, std::span<const JerkPhase> phases, int brake_phases)
    : JerkTrajectory(start, phases, brake_phases, {}) {}

JerkTrajectory::JerkTrajectory(const State& start, std::span<const JerkPhase> phases, int brake_phases,
                               std::span<const double> entry_accelerations) {
  assert(phases.size() <= size_t(kMaxPhases) && brake_phases <= kMaxBrakePhases);
  assert(entry_accelerations.empty() || entry_accelerations.size() == phases.size());
  State state{start.position, start.velocity, start.acceleration, 0.0};
  double t = 0.0;
  for (size_t i = 0; i < phases.size(); ++i) {
    if (int(i) == brake_phases) brake_count_ = count_;
    if (!(phases[i].duration > 0.0)) continue;
    if (!entry_accelerations.empty() && !std::isnan(entry_accelerations[i]))
      state.acceleration = entry_accelerations[i];
    state.jerk = phases[i].jerk;
    phases_[size_t(count_)] = phases[i];
    entry_[size_t(count_)] = state;
    times_[size_t(count_)] = t;
    state = advance(state, phases[i].duration);
    t += phases[i].duration;
    ++count_;
  }
  if (int(phases.size()) <= brake_phases) brake_count_ = count_;
  state.jerk = 0.0;
  entry_[size_t(count_)] = state;
  times_[size_t(count_)] = t;
}

State JerkTrajectory::at(double t) const {
  if (!(t > 0.0)) return {entry_[0].position, entry_[0].velocity, entry_[0].acceleration, 0.0};
  int k = count_;
  while (k > 0 && t < times_[size_t(k)]) --k;
  return advance(entry_[size_t(k)], t - times_[size_t(k)]);
}

}  // namespace takt
