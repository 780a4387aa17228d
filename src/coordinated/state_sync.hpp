#pragma once

// Synchronizing axes that start or end moving (docs/method.md §28): what a replan and a move with
// boundary states share.

#include <optional>

#include "takt/coordinated/move.hpp"
#include "takt/profile/state_limits.hpp"

namespace takt::detail {

/// Each axis' state at the start and at the target (positions absolute, jerks ignored), and
/// whether it moves: not at its target, or not at rest at either end.
struct AxisStates {
  PerAxis<State> start;
  PerAxis<State> target;
  PerAxis<bool> moves{};
};

[[nodiscard]] AxisStates axis_states(const PerAxis<State>& start, const PerAxis<State>& target);

/// The moving axes' motions, each the shortest from its start state to its target state within
/// its `limits` (as signed bounds: towards the target the acceleration limit speeds it up and the
/// deceleration limit slows it, the jerk the lower of the two), synchronized as `sync` says: time,
/// every axis ending when the slowest does (a duration one axis cannot take moves the end to the
/// next one all can); phase, one motion of a path parameter along the straight line, which needs
/// every axis' velocity and acceleration at both ends in proportion to its distance (else
/// InputError naming `sync`); none, each on its own from its `offsets`. With `duration_multiple`,
/// the durations are rounded up to a whole multiple of it. Every moving axis needs limits.
[[nodiscard]] PerAxis<std::optional<AxisMotion>> synchronized_motions(const AxisStates& s,
                                                                      const DriveLimits& limits, Sync sync,
                                                                      std::optional<double> duration_multiple,
                                                                      const PerAxis<double>& offsets);

}  // namespace takt::detail
