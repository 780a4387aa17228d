#pragma once

#include "takt/profile/motion_limits.hpp"
#include "takt/profile/state.hpp"
#include "takt/profile/state_limits.hpp"

namespace takt {

/// The direction (±1) a motion from `start` to `target` runs: towards the target, or where the
/// target is the start, the way the start moves (docs/method.md §28).
[[nodiscard]] double direction_of(const State& start, const State& target);

/// A drive's limits as the signed bounds of a motion running `direction` (±1): towards the target
/// the acceleration limit speeds it up and the deceleration limit slows it (the other way round for
/// a motion running backwards), and the jerk is the lower of the two jerk limits, so that both hold.
[[nodiscard]] StateLimits signed_limits(const MotionLimits& limits, double direction);

}  // namespace takt
