#pragma once

#include "takt/profile/shaped_profile.hpp"

namespace takt {

/// The peaks of a shaped profile Σ Aᵢ·p(t − tᵢ), found stretch by stretch between the breakpoints of
/// its delayed copies (docs/method.md §17), not sampled: on a constant-jerk base each stretch is one
/// cubic, whose extremes are closed forms; on a Bezier base each stretch is smooth, and its extremes
/// are the roots of the next derivative (bracketed on a scan, then solved) or, for the jerk, a scan
/// refined by Brent's method. With non-negative amplitudes no peak exceeds the base's.
struct ShapedPeaks {
  double velocity = 0.0;      ///< max velocity [unit/s]
  double acceleration = 0.0;  ///< max acceleration [unit/s²]
  double deceleration = 0.0;  ///< max deceleration, a positive magnitude [unit/s²]
  double jerk = 0.0;          ///< max |jerk| [unit/s³] (finite: the caller knows when a base steps)
};

[[nodiscard]] ShapedPeaks shaped_peaks(const ShapedProfile& profile);

}  // namespace takt
