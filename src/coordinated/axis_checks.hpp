#pragma once
// The checks that coordinated moves and paths make of each axis's numbers.
#include <cmath>
#include <string>

#include "takt/error.hpp"

namespace takt::axis_checks {

// An axis profile's distance may differ from |target − start| by rounding only.
inline constexpr double kDistanceAgreement = 1e-12;

inline void require_finite(const std::string& field, double value) {
  if (!std::isfinite(value))
    throw InputError(field + " must be a finite number (got " + format_number(value) + ")");
}

}  // namespace takt::axis_checks
