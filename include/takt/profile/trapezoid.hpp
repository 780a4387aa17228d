#pragma once

#include "takt/profile/motion_limits.hpp"
#include "takt/profile/piecewise_jerk_profile.hpp"

namespace takt {

/// The trapezoidal velocity profile (unbounded jerk) under velocity, acceleration and deceleration
/// limits: the lower bound on travel time for those limits. Throws InputError on invalid input.
[[nodiscard]] PiecewiseJerkProfile trapezoid_profile(double distance, const MotionLimits& limits);

}  // namespace takt
