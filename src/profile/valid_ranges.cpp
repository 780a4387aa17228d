#include "takt/profile/valid_ranges.hpp"

#include <cmath>
#include <string>

#include "takt/error.hpp"

namespace takt {

void require_in_range(std::string_view field, double value, const ValidRange& range) {
  const bool positive = range.lo > 0.0 || value > 0.0;
  if (std::isfinite(value) && positive && value >= range.lo && value <= range.hi) return;
  std::string rule = range.lo > 0.0 ? "in [" + format_number(range.lo) + ", " + format_number(range.hi) + "]"
                                    : "in (0, " + format_number(range.hi) + "]";
  throw InputError(std::string(field) + " must be a finite number " + rule + " " + std::string(range.unit) +
                   " (got " + format_number(value) + "; docs/valid-ranges.md)");
}

}  // namespace takt
