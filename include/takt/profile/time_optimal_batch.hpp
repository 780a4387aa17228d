#pragma once

#include <span>
#include <string>
#include <vector>

#include "takt/profile/jerk_trajectory.hpp"
#include "takt/profile/state.hpp"
#include "takt/profile/state_limits.hpp"

namespace takt {

/// One motion from any state to solve: the start, the target, the axis' limits and the least
/// duration it may take (0: none).
struct SolveCase {
  State start;
  State target;
  StateLimits limits;
  double min_duration = 0.0;  ///< [s]
};

/// A case's time-optimal trajectory, or why there is none (the message names the bad value).
struct SolveOutcome {
  JerkTrajectory trajectory;
  std::string error;
  [[nodiscard]] bool ok() const { return error.empty(); }
};

/// Every case solved by time_optimal_profile(start, target, limits, min_duration) on `threads` threads; a bad
/// case gets its message and does not stop the others. Each outcome depends on its case alone, so the results
/// are the same for any thread count.
[[nodiscard]] std::vector<SolveOutcome> solve_time_optimal(std::span<const SolveCase> cases, int threads);

}  // namespace takt
