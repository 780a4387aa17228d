#include "takt/profile/state_limits.hpp"

#include <string>

#include "takt/error.hpp"
#include "takt/profile/valid_ranges.hpp"

namespace takt {
namespace {

// A minimum is checked as the magnitude it bounds, and named with its own sign in the message.
void require_negative(std::string_view field, double value, const ValidRange& range) {
  if (-value >= range.lo && -value <= range.hi) return;
  throw InputError(std::string(field) + " must be a finite number in [" + format_number(-range.hi) + ", " +
                   format_number(-range.lo) + "] " + std::string(range.unit) + " (got " +
                   format_number(value) + "; docs/valid-ranges.md)");
}

}  // namespace

void validate(const StateLimits& limits) {
  require_in_range("limits.v_max", limits.v_max, kVelocityRange);
  require_negative("limits.v_min", limits.v_min, kVelocityRange);
  require_in_range("limits.a_max", limits.a_max, kAccelerationRange);
  require_negative("limits.a_min", limits.a_min, kAccelerationRange);
  require_in_range("limits.j_max", limits.j_max, kJerkRange);
}

}  // namespace takt
