#pragma once

#include "takt/profile/jerk_trajectory.hpp"
#include "takt/profile/motion_limits.hpp"
#include "takt/profile/piecewise_jerk_profile.hpp"
#include "takt/profile/state.hpp"
#include "takt/profile/state_limits.hpp"

namespace takt {

/// The shortest rest-to-rest move under velocity, acceleration, deceleration and jerk limits (up to
/// seven constant-jerk segments). Handles moves too short to reach the velocity or acceleration
/// limit. Throws InputError on an invalid distance or limit.
[[nodiscard]] PiecewiseJerkProfile time_optimal_profile(double distance, const MotionLimits& limits);

/// The shortest motion from any start state to any target state (position, velocity, acceleration;
/// their jerks are ignored) under signed velocity and acceleration bounds and a jerk bound: a start
/// outside the bounds, or one whose velocity would inevitably pass them, first brakes back inside
/// (the trajectory's brake_duration()), then the motion runs time-optimally (docs/method.md, "Motion
/// from any state"). Throws InputError naming the field for a non-finite state, a bad limit, a
/// target outside the limits, a target the limits cannot have led to, or a motion the double cannot
/// resolve to 1e-8 of its target (docs/valid-ranges.md).
///
/// With `min_duration` [s] > 0, the shortest motion that takes at least that long, brake included:
/// exactly that long where such a motion exists, else the shortest longer one (a duration no
/// motion has lies in a blocked interval; docs/method.md, "Motions of a given duration"), which is
/// what synchronizing axes from moving starts needs. Throws InputError naming `min_duration` when
/// it is negative, NaN or above 1e6 s.
[[nodiscard]] JerkTrajectory time_optimal_profile(const State& start, const State& target,
                                                  const StateLimits& limits, double min_duration = 0.0);

}  // namespace takt
