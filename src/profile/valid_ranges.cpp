#include "takt/profile/valid_ranges.hpp"

#include <cmath>
#include <string>

#include "takt/error.hpp"

namespace takt {

void throw_out_of_range(std::string_view field, double value, const ValidRange& range) {
  std::string rule = range.lo > 0.0 ? "in [" + format_number(range.lo) + ", " + format_number(range.hi) + "]"
                                    : "in (0, " + format_number(range.hi) + "]";
  throw InputError(std::string(field) + " must be a finite number " + rule + " " + std::string(range.unit) +
                   " (got " + format_number(value) + "; docs/valid-ranges.md)");
}

}  // namespace takt
