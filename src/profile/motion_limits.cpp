#include "takt/profile/motion_limits.hpp"

#include <cmath>
#include <string>

#include "takt/error.hpp"
#include "takt/profile/valid_ranges.hpp"

namespace takt {

void validate(const MotionLimits& limits, bool with_jerk) {
  require_in_range("limits.velocity", limits.velocity, kVelocityRange);
  require_in_range("limits.acceleration", limits.acceleration, kAccelerationRange);
  require_in_range("limits.deceleration", limits.deceleration, kAccelerationRange);
  if (with_jerk) {
    require_in_range("limits.jerk", limits.jerk, kJerkRange);
    require_in_range("limits.decel_jerk", limits.decel_jerk, kJerkRange);
  }
}

MotionLimits time_scaled_limits(const MotionLimits& l, double k) {
  return {l.velocity / k, l.acceleration / (k * k), l.deceleration / (k * k), l.jerk / (k * k * k),
          l.decel_jerk / (k * k * k)};
}

}  // namespace takt
