#pragma once

#include <optional>

#include "takt/coordinated/move.hpp"
#include "takt/coordinated/path.hpp"

namespace takt {

/// One axis' figures in a move: magnitudes along its direction of motion (all 0 for a still axis).
struct AxisMetrics {
  double start_time = 0.0;         ///< [s]
  double travel_time = 0.0;        ///< [s]
  double distance = 0.0;           ///< |target − start|
  double peak_velocity = 0.0;      ///< [unit/s]
  double peak_acceleration = 0.0;  ///< [unit/s²]
  double peak_deceleration = 0.0;  ///< a positive magnitude [unit/s²]
  double peak_jerk = 0.0;          ///< [unit/s³]; +∞ when the acceleration steps
};

/// Exact figures of a coordinated move (the keys of `takt evaluate` on a move, docs/move-spec.md).
struct MoveMetrics {
  double travel_time = 0.0;
  PerAxis<AxisMetrics> axes;
  double peak_wafer_acceleration = 0.0;       ///< max √(a_r² + a_θ²) [mm/s²]
  double peak_wafer_acceleration_time = 0.0;  ///< its earliest time [s]
  double slip_limit = 0.0;                    ///< μ·g/SF [mm/s²]
  std::optional<double> min_slip_margin;      ///< none when the wafer never accelerates
  bool slip_ok = true;                        ///< min_slip_margin ≥ SF
};

[[nodiscard]] MoveMetrics compute_move_metrics(const Move& move);
/// The same keys for a path: per axis from its first segment's start to its last one's end, the
/// distance summed over the segments, the peaks the largest of any.
[[nodiscard]] MoveMetrics compute_move_metrics(const Path& path);

}  // namespace takt
