#pragma once

#include "takt/coordinated/move.hpp"
#include "takt/coordinated/path.hpp"

namespace takt {

/// The wafer's extremes over a whole move, found exactly (docs/method.md §13): the largest
/// horizontal acceleration and the smallest slip margin μ·(g + z̈)/|a|.
struct WaferExtremes {
  double peak_acceleration = 0.0;  ///< max √(a_r² + a_θ²) [mm/s²]
  double peak_time = 0.0;          ///< the earliest time of that maximum [s]
  double min_margin = 0.0;         ///< +∞ when the wafer never accelerates; 0 where it lifts off
  double min_margin_time = 0.0;    ///< [s]
};

/// Between the axes' breakpoints every constant-jerk axis (time-optimal, trapezoid, S-curve, and
/// shaped ones) is a cubic in t, so |a|² is a polynomial and its extremes lie at the roots of its
/// derivative or the ends; those are found as roots. Stretches where a Bezier axis moves are scanned
/// densely and every local extreme refined by Brent's method to rounding. `gravity` replaces the
/// move's g (the design scales a move in time by scaling g).
[[nodiscard]] WaferExtremes wafer_extremes(const Move& move, double gravity);
[[nodiscard]] inline WaferExtremes wafer_extremes(const Move& move) {
  return wafer_extremes(move, move.wafer().gravity);
}
/// The same over a path's segments.
[[nodiscard]] WaferExtremes wafer_extremes(const Path& path, double gravity);
[[nodiscard]] inline WaferExtremes wafer_extremes(const Path& path) {
  return wafer_extremes(path, path.wafer().gravity);
}

/// wafer_extremes(move).min_margin alone, found faster: the roots are sought only in the stretches
/// whose bound on the margin lies below the least found at the stretches' ends (what a search over
/// many moves, a replan's, needs).
[[nodiscard]] double least_margin(const Move& move);

/// The most negative z̈ of the motion [mm/s²] (0 when z stands still or never accelerates down).
[[nodiscard]] double lowest_z_acceleration(const Move& move);
[[nodiscard]] double lowest_z_acceleration(const Path& path);

/// Does the motion keep the wafer: min_slip_margin ≥ SF, and z̈ ≥ −g/SF (the same factor against
/// lifting off, docs/method.md §13)?
[[nodiscard]] bool slip_safe(const Move& move);
[[nodiscard]] bool slip_safe(const Path& path);

}  // namespace takt
