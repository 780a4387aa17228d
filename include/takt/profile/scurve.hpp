#pragma once

#include <optional>

#include "takt/profile/piecewise_jerk_profile.hpp"

namespace takt {

/// The share of an S-curve ramp spent at non-zero jerk when none is given (the study's comparators).
inline constexpr double kDefaultJerkFraction = 2.0 / 3.0;

/// One ramp of the paper's S-curve comparator: trapezoidal acceleration over a given ramp time.
struct SCurveRamp {
  double time = 0.0;                            ///< ramp time [s]
  double jerk_fraction = kDefaultJerkFraction;  ///< share of the ramp spent at non-zero jerk, in (0, 1]
};

/// The paper's comparator (§3.2): an S-curve with trapezoidal acceleration that reaches the cruise
/// velocity in the given ramp times; the decel ramp mirrors the accel ramp when omitted.
/// Matched to a Bezier profile, its ramp time is T − S/x2. Throws InputError on invalid input.
[[nodiscard]] PiecewiseJerkProfile scurve_profile(double distance, double velocity, const SCurveRamp& accel,
                                                  const std::optional<SCurveRamp>& decel = std::nullopt);

}  // namespace takt
