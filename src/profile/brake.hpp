#pragma once

#include <array>

#include "takt/profile/jerk_trajectory.hpp"
#include "takt/profile/state_limits.hpp"

namespace takt::detail {

/// The brake that brings a start outside the limits, or one whose velocity would inevitably pass a
/// limit, back inside them before the motion proper begins: at most two phases (jerk, then a hold at
/// an acceleration limit), both of zero duration when the start is already inside (docs/method.md,
/// "Motion from any state"). The rule is the reference online generator's, so that a user comparing
/// the two sees the same brake.
[[nodiscard]] std::array<JerkPhase, 2> brake_phases(double velocity, double acceleration,
                                                    const StateLimits& limits);

}  // namespace takt::detail
