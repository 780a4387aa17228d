#pragma once

#include <array>
#include <optional>

#include "takt/profile/jerk_trajectory.hpp"
#include "takt/profile/state.hpp"
#include "takt/profile/state_limits.hpp"

namespace takt::detail {

/// The motion proper (after any brake): seven constant-jerk phases and the acceleration each one
/// starts at exactly (a hold at a limit, a cruise at zero), NaN where it is integrated.
struct MotionPhases {
  std::array<JerkPhase, 7> phases{};
  std::array<double, 7> entry{};
  [[nodiscard]] double duration() const {
    double total = 0.0;
    for (const JerkPhase& p : phases) total += p.duration;
    return total;
  }
};

/// A motion from `from` (inside the limits, its brake done) to `target` of exactly `duration` [s]
/// that changes its velocity to a cruise velocity v at zero acceleration, cruises there (at v = 0
/// it may stand still) and changes it to the target's, each change the fastest one (docs/method.md,
/// "Motions of a given duration"); none when no member of the family lasts that long. The cruise
/// velocities between `nearest` (the time-optimal motion's) and 0 are tried first, then the others
/// towards the target first.
[[nodiscard]] std::optional<MotionPhases> cruise_motion(const State& from, const State& target,
                                                        const StateLimits& limits, double duration,
                                                        double nearest);

/// The shortest member of that family that lasts at least `duration`, among those without a cruise
/// and those that cruise at a velocity limit: where no motion lasts exactly `duration`, the end of
/// the blocked interval it lies in.
[[nodiscard]] std::optional<MotionPhases> shortest_cruise_motion_above(const State& from, const State& target,
                                                                       const StateLimits& limits,
                                                                       double duration);

}  // namespace takt::detail
