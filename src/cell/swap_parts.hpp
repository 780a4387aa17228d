#pragma once

#include <limits>

#include "takt/cell/swap_design.hpp"

namespace takt {

/// Positions within this of a rule's value keep it (the path's rounding) [mm, rad].
inline constexpr double kSwapTolerance = 1e-9;
/// A swap's time or settling when the arm does not settle within the window.
inline constexpr double kUnsettled = std::numeric_limits<double>::quiet_NaN();

// The pieces of a swap's run that a swap's design and a lot's half swaps share (docs/method.md §22,
// §24).

/// One axis from `from` to `to`, time-optimal at the limits, starting at `start`.
[[nodiscard]] PathSegmentSpec time_optimal_segment(double from, double to, double start,
                                                   const MotionLimits& limits);

/// The swap's keep-out rules, at the arm's rate and every segment's ends: one blade at a time beyond
/// the station's clearance; a blade points past a station only within its clearance; z still while a
/// blade is beyond the station's clearance but for the strokes; r never below home radius.
[[nodiscard]] KeepOutCheck check_swap_keep_out(const Cell& cell, const SwapLeg& leg, const SwapRun& run);

/// A run's checks and figures from its paths: each blade's wafer's least slip margin while it carries
/// one (none on a blade that carries nothing), the keep-out rules, when blade A enters the station.
void check_swap_run(const Cell& cell, const SwapLeg& leg, SwapRun& run);

}  // namespace takt
