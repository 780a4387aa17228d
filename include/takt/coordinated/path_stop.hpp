#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "takt/coordinated/move.hpp"
#include "takt/coordinated/path.hpp"
#include "takt/profile/motion_limits.hpp"

namespace takt {

/// The bounds a stop keeps on each axis: its drive limits (none for an axis that never moves). An
/// axis' velocity stays within `velocity`; its acceleration within `acceleration` while it speeds up
/// and `deceleration` while it slows; its jerk within the larger of `jerk` and `decel_jerk` (the drive
/// accepts both).
using StopLimits = DriveLimits;

/// A controlled stop (IEC 60204-1 categories 1 and 2) that stays on the motion's own path: the wafer
/// follows the planned curve in (r, θ, z) while the path parameter τ (the motion's own clock) slows
/// from its rate σ = 1 to rest (docs/method.md §26). Each tick of 1/rate runs at one constant σ̈
/// (the path parameter's jerk), chosen so that σ̇ follows `aggressiveness` × the hardest deceleration
/// the drive limits and the slip margin admit at that point of the path; the last phase brings σ and
/// σ̇ to zero together.
class PathStop {
 public:
  /// One tick of the path parameter's motion: its state at the tick's start (position τ − at, rate σ,
  /// σ̇, and the tick's σ̈ as the jerk) and the tick's duration [s].
  struct Tick {
    State rate;
    double duration = 0.0;
  };

  PathStop(std::shared_ptr<const Path> path, double at, double aggressiveness, double margin,
           std::vector<Tick> ticks);

  [[nodiscard]] double requested_at() const { return at_; }  ///< [s] on the motion's clock
  [[nodiscard]] double aggressiveness() const { return aggressiveness_; }
  /// The slip margin the stop was built to keep: the safety factor, or the plan's own least margin
  /// on the rest of its path when no stop of the family keeps the safety factor.
  [[nodiscard]] double kept_margin() const { return margin_; }
  /// From the request until the wafer is at rest [s].
  [[nodiscard]] double duration() const { return duration_; }
  [[nodiscard]] const SlipCondition& wafer() const { return path_->wafer(); }
  [[nodiscard]] const std::vector<Tick>& ticks() const { return ticks_; }

  /// Every axis' state and the wafer's acceleration at time t [s] after the request; past the stop
  /// at rest where it ended.
  [[nodiscard]] MoveState at(double t) const;

 private:
  std::shared_ptr<const Path> path_;
  double at_ = 0.0, aggressiveness_ = 0.0, margin_ = 0.0, duration_ = 0.0;
  std::vector<Tick> ticks_;
  std::vector<double> starts_;  ///< each tick's start [s]
};

/// Throws InputError naming `--at` when the instant lies outside the motion, and `limits` when an
/// axis that moves has none: what a stop and the per-axis brakes both require.
void require_stop_request(const Path& path, double at, const StopLimits& limits);

/// A stop's figures over its ticks (each tick's start and the end, exactly).
struct StopFigures {
  double stop_time = 0.0;                ///< [s]
  double path_length = 0.0;              ///< wafer travel along the path [mm]
  double min_slip_margin = 0.0;          ///< +∞ when the wafer never accelerates
  double peak_wafer_acceleration = 0.0;  ///< [mm/s²]
  bool limits_ok = true;                 ///< every axis within its StopLimits
};

[[nodiscard]] StopFigures stop_figures(const PathStop& stop, const StopLimits& limits);

/// The least of the safety factor and the plan's own margin on the rest of its path (at the instants
/// at + k/rate): what a stop keeps when none of the family keeps the safety factor, so that it never
/// grips the wafer worse than its plan would.
[[nodiscard]] double required_margin(const Path& path, double at, double rate);

/// The fastest stop of the family, ticking at `rate` [Hz], requested at `at` [s] ∈ [0, the path's
/// duration]; it keeps `limits` at every tick, and the safety factor, or when no stop of the family
/// can, required_margin(). Throws InputError naming `--at`
/// outside the motion, and `limits` when a moving axis has none.
[[nodiscard]] PathStop fastest_stop(const Path& path, double at, const StopLimits& limits, double rate);

}  // namespace takt
