#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "takt/export/hermite_segment.hpp"
#include "takt/profile/state.hpp"

namespace takt {

/// How many whole periods `duration` spans [both s], or none when it is not a whole number of them
/// to rounding (one part in 10⁹ of the count): the one test of a period grid, for placing knots,
/// slowing to a period, checking a file and writing controller segment times.
[[nodiscard]] inline std::optional<long long> whole_periods(double duration, double period) {
  constexpr double kRounding = 1e-9;
  const double n = duration / period;
  const double whole = std::round(n);
  if (!(std::abs(n - whole) <= kRounding * std::max(1.0, whole))) return std::nullopt;
  return (long long)whole;
}

/// The knots of a trajectory at common times, one lane per axis (docs/export.md): what a PVT or
/// PVAT table holds and what a controller interpolates between.
struct KnotTable {
  KnotInterpolation interpolation = KnotInterpolation::kCubicHermite;
  std::vector<double> times;              ///< t₀ = 0 < t₁ < … < the travel time [s]
  std::vector<std::vector<State>> lanes;  ///< lanes[l][i]: lane l at knot i (absolute positions)

  [[nodiscard]] std::size_t knots() const { return times.size(); }
  /// What the controller runs on lane l from knot i to knot i + 1.
  [[nodiscard]] HermiteSegment segment(std::size_t lane, std::size_t i) const {
    return hermite_segment(interpolation, lanes[lane][i], lanes[lane][i + 1], times[i + 1] - times[i]);
  }
};

}  // namespace takt
