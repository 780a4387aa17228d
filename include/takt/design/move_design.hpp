#pragma once

#include <optional>
#include <vector>

#include "takt/coordinated/move.hpp"
#include "takt/design/nsga2_design.hpp"
#include "takt/profile/motion_limits.hpp"

namespace takt {

/// The move design's optimizer settings when a file gives none: enough for the 18 variables of a
/// three-axis move to settle, a few seconds on two cores (docs/move-spec.md).
inline constexpr int kMoveDesignPopulation = 40;
inline constexpr int kMoveDesignGenerations = 400;

/// A coordinated move to design (docs/move-spec.md, `takt design` with kind = "move"): from start to
/// target within each moving axis' drive limits, the wafer kept at min_slip_margin ≥ SF.
struct MoveDesignSpec {
  PolarPoint start;
  PolarPoint target;
  SlipCondition wafer;
  PerAxis<std::optional<MotionLimits>> drive;  ///< the moving axes' drive limits (with jerks)
  OptimizerOptions optimizer{.population = kMoveDesignPopulation, .generations = kMoveDesignGenerations};
};

/// What a move design found, and the two ways a robot is commonly taught to compare it with.
struct MoveDesign {
  MoveSpec best;             ///< sync = none: time-optimal axes under the designed limits, from their offsets
  double travel_time = 0.0;  ///< of `best` [s]
  double min_slip_margin = 0.0;
  /// The axes one after another in the best order, each the fastest slip-safe time-optimal move
  /// alone within its drive limits (θ at the radius where it turns in that order).
  double sequential_time = 0.0;
  MoveSpec sequential;  ///< that move, with its offsets
  /// Sync = time with every drive limit scaled by the one factor that brings the margin to SF.
  double synchronized_time = 0.0;
  double synchronized_scale = 1.0;
  long long evaluations = 0;
  double wall_time = 0.0;  ///< [s]
};

/// Runs the design; InputError naming the key at fault for an invalid or infeasible spec.
[[nodiscard]] MoveDesign design_move(const MoveDesignSpec& spec);

}  // namespace takt
