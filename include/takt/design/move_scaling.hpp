#pragma once

#include "takt/coordinated/move.hpp"
#include "takt/coordinated/path.hpp"
#include "takt/coordinated/wafer_extremes.hpp"
#include "takt/profile/motion_limits.hpp"

namespace takt {

/// The least k ≤ 1 … at which `limits`, run k times slower, stay within `drive`:
/// max(v/V, √(a/A), √(d/D), ∛(j/J), ∛(j_d/J_d)).
[[nodiscard]] double drive_scale(const MotionLimits& limits, const MotionLimits& drive);

/// The share by which a found scale is raised, so that rounding cannot bring a margin of exactly SF
/// below it.
inline constexpr double kSlipSlack = 1e-9;

/// One axis alone with the wafer on the blade, at its fastest slip-safe limits within `drive`: r sees
/// |r̈| only, so its acceleration and deceleration are capped at μg/SF; z sees no horizontal
/// acceleration, so only its downward acceleration is capped, at g/SF (lift-off). Both lowered by
/// kSlipSlack.
[[nodiscard]] MotionLimits radial_slip_limits(const MotionLimits& drive, const SlipCondition& wafer);
[[nodiscard]] MotionLimits vertical_slip_limits(const MotionLimits& drive, const SlipCondition& wafer,
                                                bool upward);

/// The least k ≥ `floor` at which the move, run k times slower, is slip-safe, raised by kSlipSlack.
/// Slower runs scale every acceleration by 1/k² while g stays, so the margin at every instant,
/// μ(g·k² + z̈)/|a|, rises with k: with z still k = √(SF/margin), otherwise a bracketed root.
[[nodiscard]] double slip_scale(const Move& move, double floor);
/// The same for a path: every segment k times slower, every start time k times later.
[[nodiscard]] double slip_scale(const Path& path, double floor);

}  // namespace takt
