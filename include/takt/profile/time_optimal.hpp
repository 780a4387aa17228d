#pragma once

#include "takt/profile/motion_limits.hpp"
#include "takt/profile/piecewise_jerk_profile.hpp"

namespace takt {

/// The shortest rest-to-rest move under velocity, acceleration, deceleration and jerk limits (up to
/// seven constant-jerk segments). Handles moves too short to reach the velocity or acceleration
/// limit. Throws InputError on an invalid distance or limit.
[[nodiscard]] PiecewiseJerkProfile time_optimal_profile(double distance, const MotionLimits& limits);

}  // namespace takt
