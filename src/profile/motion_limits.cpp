#include "takt/profile/motion_limits.hpp"

#include <cmath>
#include <string>

#include "takt/error.hpp"

namespace takt {
namespace {

void require_positive(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw InputError(std::string(field) + " must be a finite number > 0 (got " + format_number(value) + ")");
  }
}

}  // namespace

void validate(const MotionLimits& limits, bool with_jerk) {
  require_positive(limits.velocity, "limits.velocity");
  require_positive(limits.acceleration, "limits.acceleration");
  require_positive(limits.deceleration, "limits.deceleration");
  if (with_jerk) {
    require_positive(limits.jerk, "limits.jerk");
    require_positive(limits.decel_jerk, "limits.decel_jerk");
  }
}

}  // namespace takt
