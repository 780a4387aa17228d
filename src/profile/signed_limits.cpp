#include "takt/profile/signed_limits.hpp"

#include <algorithm>

namespace takt {

double direction_of(const State& start, const State& target) {
  if (target.position != start.position) return target.position > start.position ? 1.0 : -1.0;
  if (start.velocity != 0.0) return start.velocity > 0.0 ? 1.0 : -1.0;
  return start.acceleration > 0.0 ? -1.0 : 1.0;
}

StateLimits signed_limits(const MotionLimits& m, double direction) {
  const double up = direction >= 0.0 ? m.acceleration : m.deceleration;
  const double down = direction >= 0.0 ? m.deceleration : m.acceleration;
  return {m.velocity, -m.velocity, up, -down, std::min(m.jerk, m.decel_jerk)};
}

}  // namespace takt
