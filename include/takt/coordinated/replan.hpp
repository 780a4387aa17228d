#pragma once

#include "takt/coordinated/move.hpp"
#include "takt/coordinated/path.hpp"

namespace takt {

/// A move replanned mid-motion (docs/method.md §28), and the share of the axes' limits it runs at.
struct Replan {
  Move move;
  /// f ∈ (0, 1], common to every axis: velocity limits ·f, accelerations ·f² (those of the same
  /// motion run 1/f times slower), the jerk limits kept; the largest (to kReplanFactorShare) that
  /// keeps the wafer.
  double limit_factor = 1.0;
};

/// The limit factor is found to this share of itself.
inline constexpr double kReplanFactorShare = 1e-3;

/// A new move from the motion's exact state at t [s] — every axis' position, velocity and
/// acceleration — to `target` at rest (docs/method.md §28). Each moving axis runs the shortest motion
/// from its state within its `limits` (a start beyond them brakes back inside first), synchronized as
/// `sync` says: `time`, every axis ending when the slowest does, each the shortest motion at least
/// that long (a duration some axis cannot take moves the end to the next one all can); `phase`, one
/// motion of the path parameter along the straight line to the target, which needs every axis'
/// velocity and acceleration in proportion to its distance; `none`, each on its own. When the wafer
/// would slip (margin below its safety factor, or z̈ below −g/SF), every axis' limits are lowered by
/// the largest common factor that keeps it. Throws InputError naming `t` outside the motion,
/// `target.*` (not finite, a radius below 0), `limits` (a moving axis without them), `sync` (phase
/// with states not in proportion), or `wafer.safety_factor` when no factor keeps the wafer (the
/// state at t itself may not).
[[nodiscard]] Replan replan(const Move& move, double t, const PolarPoint& target, const DriveLimits& limits);
[[nodiscard]] Replan replan(const Path& path, double t, const PolarPoint& target, const DriveLimits& limits,
                            Sync sync);

}  // namespace takt
