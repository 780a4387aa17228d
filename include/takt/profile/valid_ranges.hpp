#pragma once

#include <string_view>

namespace takt {

/// A closed interval of values takt guarantees its precision for (docs/valid-ranges.md); values
/// outside it are errors, not silently poor results.
struct ValidRange {
  double lo;
  double hi;
  std::string_view unit;  ///< for messages ("s", "unit/s", …)
};

inline constexpr ValidRange kDistanceRange{1e-6, 1e6, "unit"};
inline constexpr ValidRange kVelocityRange{1e-6, 1e6, "unit/s"};
inline constexpr ValidRange kRampTimeRange{1e-4, 1e3, "s"};
inline constexpr ValidRange kAccelerationRange{1e-6, 1e9, "unit/s^2"};
inline constexpr ValidRange kJerkRange{1e-6, 1e12, "unit/s^3"};
inline constexpr ValidRange kTravelTimeRange{0.0, 1e6, "s"};

/// Throws InputError "FIELD must be a finite number in [lo, hi] UNIT (got V)": the out-of-line failure
/// of require_in_range.
[[noreturn]] void throw_out_of_range(std::string_view field, double value, const ValidRange& range);

/// Throws InputError "FIELD must be a finite number in [lo, hi] UNIT (got V)" unless lo ≤ value ≤ hi
/// (and value > 0 when lo is 0). Inline: builders call it on every construction (NaN fails both
/// comparisons).
inline void require_in_range(std::string_view field, double value, const ValidRange& range) {
  if (value >= range.lo && value <= range.hi && (range.lo > 0.0 || value > 0.0)) [[likely]]
    return;
  throw_out_of_range(field, value, range);
}

}  // namespace takt
