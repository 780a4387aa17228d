#include "takt/profile/boundary_profile.hpp"

#include "takt/profile/signed_limits.hpp"
#include "takt/profile/synchronization.hpp"
#include "takt/profile/time_optimal.hpp"

namespace takt {
namespace {

// A duration on the multiple may lie in a blocked interval; the next multiple past it is tried, a
// few times at most (the blocked intervals of one motion are few).
constexpr int kMaxRoundings = 16;
// Durations this close are one (the solver's own rounding).
constexpr double kSameDuration = 1e-12;

}  // namespace

PiecewiseJerkProfile boundary_profile(double distance, const BoundaryRates& start,
                                      const BoundaryRates& target, const MotionLimits& limits,
                                      std::optional<double> duration_multiple) {
  validate(limits, true);
  const State from{0.0, start.velocity, start.acceleration, 0.0};
  const State to{distance, target.velocity, target.acceleration, 0.0};
  const StateLimits bounds = signed_limits(limits, direction_of(from, to));
  JerkTrajectory motion = time_optimal_profile(from, to, bounds);
  for (int round = 0; duration_multiple && round < kMaxRoundings; ++round) {
    const double asked = rounded_up_duration(motion.duration(), *duration_multiple);
    if (asked <= motion.duration() * (1.0 + kSameDuration)) break;
    motion = time_optimal_profile(from, to, bounds, asked);
  }
  return PiecewiseJerkProfile::from_trajectory(motion, to);
}

}  // namespace takt
