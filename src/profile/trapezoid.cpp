#include "takt/profile/trapezoid.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "takt/error.hpp"
#include "takt/profile/valid_ranges.hpp"

namespace takt {

PiecewiseJerkProfile trapezoid_profile(double distance, const MotionLimits& limits) {
  require_in_range("distance", distance, kDistanceRange);
  validate(limits, false);
  const double a = limits.acceleration;
  const double d = limits.deceleration;
  // Ramps to v cover v²/2·(1/a + 1/d); short moves peak below the velocity limit.
  const double v = std::min(limits.velocity, std::sqrt(2.0 * distance / (1.0 / a + 1.0 / d)));
  const double cruise = std::max(0.0, (distance - 0.5 * v * v * (1.0 / a + 1.0 / d)) / v);
  const std::array<JerkSegment, 3> segments = {{{v / a, a, 0.0}, {cruise, 0.0, 0.0}, {v / d, -d, 0.0}}};
  return {distance, segments, {v / a, cruise, v / d}};
}

}  // namespace takt
