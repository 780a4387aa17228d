#pragma once

#include <optional>

#include "cruise_family.hpp"

namespace takt::detail {

/// A motion from `from` (inside the limits, its brake done) to `target` of exactly `duration` [s]
/// whose acceleration rises and falls twice without a cruise between (jerk +j, −j, +j, −j, or its
/// mirror), each peak held where it reaches the limit, the two meeting at a junction acceleration
/// that is the family's unknown (docs/method.md, "Motions of a given duration"); none when no such
/// motion keeps the limits.
[[nodiscard]] std::optional<MotionPhases> junction_motion(const State& from, const State& target,
                                                          const StateLimits& limits, double duration);

}  // namespace takt::detail
