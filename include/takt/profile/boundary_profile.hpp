#pragma once

#include <optional>

#include "takt/profile/jerk_trajectory.hpp"
#include "takt/profile/motion_limits.hpp"
#include "takt/profile/piecewise_jerk_profile.hpp"
#include "takt/profile/state_limits.hpp"

namespace takt {

/// The velocity and acceleration of a profile at one of its ends (a profile spec's `[start]` or
/// `[target]`, docs/profile-spec.md).
struct BoundaryRates {
  double velocity = 0.0;      ///< [unit/s]
  double acceleration = 0.0;  ///< [unit/s²]
  [[nodiscard]] bool moving() const { return velocity != 0.0 || acceleration != 0.0; }
};

/// The shortest motion from `start` to `target` under `limits` whose duration is a whole multiple
/// of `multiple` [s] (docs/method.md §27): a multiple that lies in a blocked interval moves the
/// motion on to the next multiple past it.
[[nodiscard]] JerkTrajectory time_optimal_on_multiple(const State& start, const State& target,
                                                      const StateLimits& limits, double multiple);

/// The shortest motion over `distance` (any sign, 0 included) from a start moving at `start` to an
/// end moving at `target`, under `limits` as signed bounds in the motion's direction (the
/// acceleration limit speeds it up, the deceleration limit slows it, the jerk the lower of the two
/// jerk limits), a start outside them braked first (docs/method.md §25). With `duration_multiple`,
/// the shortest motion whose duration is a whole multiple of it (docs/method.md §27). Throws
/// InputError naming `start.velocity`, `target.acceleration`, … for a state the limits refuse.
[[nodiscard]] PiecewiseJerkProfile boundary_profile(double distance, const BoundaryRates& start,
                                                    const BoundaryRates& target, const MotionLimits& limits,
                                                    std::optional<double> duration_multiple = std::nullopt);

}  // namespace takt
