#pragma once

#include <cstddef>

#include "takt/cell/cell.hpp"
#include "takt/coordinated/path.hpp"

namespace takt {

/// How fast a path's own curve in (r, θ, z) can be run at all (docs/method.md §20): the time-optimal
/// traversal under the drives' velocity and acceleration limits (a frog-leg or SCARA arm's motors, or
/// a polar robot's r and θ; z's), the wafer's slip condition when loaded, jerk unbounded.
struct PathLowerBound {
  double time = 0.0;          ///< [s]
  std::size_t intervals = 0;  ///< of the grid it was taken on
  double refinement = 0.0;    ///< its relative change from the grid of half as many intervals
};

/// The bound is taken on finer grids until it moves by no more than this share when the grid halves.
inline constexpr double kPathBoundAccuracy = 1e-3;

/// The reachability parameterization of the path (as TOPP-RA computes it): on a grid of the path's
/// own time s, the squared pace x = ṡ² and its rate u = s̈, constant over each interval; the largest
/// x from which the end can still be reached is found backwards (each stage a convex feasibility
/// in (x, u), bisected in x), then the greatest pace forwards. Throws InputError when the grid would
/// need more than its finest size to settle.
[[nodiscard]] PathLowerBound path_lower_bound(const Path& path, const Cell& cell, bool loaded);

}  // namespace takt
