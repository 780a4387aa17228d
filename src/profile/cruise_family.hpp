#pragma once

#include <array>
#include <optional>
#include <span>
#include <vector>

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

/// The cruise family (docs/method.md, "Motions of a given duration"): from `from` (inside the
/// limits, its brake done) the fastest change of velocity to a cruise velocity v at zero
/// acceleration, a cruise there (at v = 0 it may stand still) and the fastest change to `target`.

/// A member of exactly `duration` [s] with v between `nearest` (the time-optimal motion's cruise
/// velocity) and 0, where the durations run from the least to without bound unless a stretch of
/// negative cruise lies between; none when it does.
[[nodiscard]] std::optional<MotionPhases> cruise_motion_near(const State& from, const State& target,
                                                             const StateLimits& limits, double duration,
                                                             double nearest);

/// The velocities v at which the family's members have no cruise, ascending: the ends of the
/// stretches of allowed cruise velocities beside v_min, 0 and v_max.
[[nodiscard]] std::vector<double> zero_cruise_velocities(const State& from, const State& target,
                                                         const StateLimits& limits);

/// A member of exactly `duration` [s] on any stretch (`zero_cruise` from zero_cruise_velocities()),
/// towards the target first; none when no member lasts that long.
[[nodiscard]] std::optional<MotionPhases> cruise_motion(const State& from, const State& target,
                                                        const StateLimits& limits, double duration,
                                                        std::span<const double> zero_cruise);

/// The shortest member that lasts at least `duration`, among those without a cruise and those that
/// cruise at a velocity limit: where no motion lasts exactly `duration`, the end of the blocked
/// interval it lies in.
[[nodiscard]] std::optional<MotionPhases> shortest_cruise_motion_above(const State& from, const State& target,
                                                                       const StateLimits& limits,
                                                                       double duration,
                                                                       std::span<const double> zero_cruise);

}  // namespace takt::detail
