#pragma once

namespace takt {

/// Kinematic limits of an axis for limit-driven profiles (time-optimal S-curve, trapezoid).
struct MotionLimits {
  double velocity = 0.0;      ///< max |v| [unit/s]
  double acceleration = 0.0;  ///< max acceleration [unit/s²]
  double deceleration = 0.0;  ///< max deceleration, a positive magnitude [unit/s²]
  double jerk = 0.0;          ///< max |jerk| while accelerating [unit/s³] (time-optimal only)
  double decel_jerk = 0.0;    ///< max |jerk| while decelerating [unit/s³] (time-optimal only)
};

/// Running a move k times slower divides its velocities by k, accelerations by k², jerks by k³; a
/// time-optimal profile under limits scaled so is the same profile stretched by k.
[[nodiscard]] MotionLimits time_scaled_limits(const MotionLimits& limits, double k);

/// Throws InputError naming the first limit that is not a finite number > 0 ("limits.jerk", …).
void validate(const MotionLimits& limits, bool with_jerk);

}  // namespace takt
