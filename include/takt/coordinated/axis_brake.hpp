#pragma once

#include "takt/coordinated/path.hpp"
#include "takt/coordinated/path_stop.hpp"
#include "takt/profile/jerk_trajectory.hpp"

namespace takt {

/// Every axis braked alone at its drive limits from its state at the request, as a per-axis online
/// generator brakes (docs/method.md §26): each one's velocity to zero at its deceleration and jerk
/// limits, the fastest way, wherever that leaves the wafer's path. What a path-following stop is
/// measured against.
struct AxisBrakes {
  PerAxis<JerkTrajectory> axes;  ///< each from its state at the request; a still axis rests
  double duration = 0.0;         ///< until the last axis is at rest [s]
  SlipCondition wafer;

  /// Every axis' state and the wafer's acceleration at time t [s] after the request.
  [[nodiscard]] MoveState at(double t) const;
};

/// The axes of `path` braked alone from `at` [s]; InputError as fastest_stop() for a bad instant or
/// a moving axis without limits.
[[nodiscard]] AxisBrakes axis_brakes(const Path& path, double at, const StopLimits& limits);

/// One axis' fastest brake from (velocity, acceleration) to rest: its deceleration limit, its jerk
/// limit the larger of `jerk` and `decel_jerk` (up to three phases).
[[nodiscard]] JerkTrajectory axis_brake(const State& from, const MotionLimits& limits);

/// The least slip margin over the brakes, sampled at `rate` [Hz] and at every phase end.
[[nodiscard]] double axis_brakes_min_slip_margin(const AxisBrakes& brakes, double rate);

}  // namespace takt
