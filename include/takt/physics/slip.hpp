#pragma once

#include "takt/physics/wafer.hpp"

namespace takt {

/// Standard gravity in mm/s², for moves measured in mm.
inline constexpr double kStandardGravityMm = 9806.65;

/// Acceleration limits that keep the wafer from sliding on the end effector [unit/s²].
struct SlipLimits {
  double acceleration = 0.0;  ///< while accelerating
  double deceleration = 0.0;  ///< while decelerating (a positive magnitude)
};

/// The paper's slip limit (Eq 6): a_max = μs·g / SF, the same both ways. `gravity` in the move's
/// unit per s². Throws InputError unless μs > 0, SF ≥ 1 and gravity > 0 are finite.
[[nodiscard]] SlipLimits friction_slip_limits(double friction_coefficient, double safety_factor,
                                              double gravity = kStandardGravityMm);

/// Eq 12–13: the wafer slips once the acceleration passes
///   a_s1 = g·(sin θ1 + μ cos θ1)/(cos θ1 − μ sin θ1) + F_D/m   (accelerating),
///   a_s2 = g·(μ cos θ2 − sin θ2)/(cos θ2 + μ sin θ2) − F_D/m   (decelerating),
/// each divided by the safety factor. Throws InputError on out-of-range input or a threshold ≤ 0.
[[nodiscard]] SlipLimits tilt_slip_limits(const Wafer& wafer, double safety_factor = 1.0);

}  // namespace takt
