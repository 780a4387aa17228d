#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace takt {

/// A point in the two-objective space (both minimised).
using Objectives = std::array<double, 2>;

/// Indices of the strict Pareto front of `points`: no kept point is dominated, even weakly (equal
/// in one objective and no better in the other), and of exact duplicates one is kept. Sorted by the
/// first objective.
[[nodiscard]] std::vector<std::size_t> strict_pareto_front(const std::vector<Objectives>& points);

/// The knee of a front sorted by the first objective: the point farthest from the straight line
/// through its two extreme points (paper §2.3), with each objective scaled by the front's range so
/// that the choice does not depend on units. A front of one or two points returns 0.
[[nodiscard]] std::size_t knee_index(const std::vector<Objectives>& front);

/// The area dominated by `points` and bounded by `reference` (pagmo's hypervolume).
[[nodiscard]] double hypervolume(const std::vector<Objectives>& points, const Objectives& reference);

}  // namespace takt
