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

JerkTrajectory time_optimal_on_multiple(const State& start, const State& target, const StateLimits& limits,
                                        double multiple) {
  JerkTrajectory motion = time_optimal_profile(start, target, limits);
  for (int round = 0; round < kMaxRoundings; ++round) {
    const double asked = rounded_up_duration(motion.duration(), multiple);
    if (asked <= motion.duration() * (1.0 + kSameDuration)) break;
    motion = time_optimal_profile(start, target, limits, asked);
  }
  return motion;
}

PiecewiseJerkProfile boundary_profile(double distance, const BoundaryRates& start,
                                      const BoundaryRates& target, const MotionLimits& limits,
                                      std::optional<double> duration_multiple) {
  validate(limits, true);
  const State from{0.0, start.velocity, start.acceleration, 0.0};
  const State to{distance, target.velocity, target.acceleration, 0.0};
  const StateLimits bounds = signed_limits(limits, direction_of(from, to));
  const JerkTrajectory motion = duration_multiple
                                    ? time_optimal_on_multiple(from, to, bounds, *duration_multiple)
                                    : time_optimal_profile(from, to, bounds);
  return PiecewiseJerkProfile::from_trajectory(motion, to);
}

}  // namespace takt
