#include "takt/design/time_optimal_design.hpp"

#include <algorithm>
#include <cmath>

#include "takt/error.hpp"
#include "takt/metrics/profile_metrics.hpp"
#include "takt/profile/time_optimal.hpp"

namespace takt {
TimeOptimalDesignProblem::TimeOptimalDesignProblem(const DesignLimits& limits,
                                                   std::shared_ptr<const SettlingObjective> objective)
    : limits_(limits), objective_(std::move(objective)) {
  if (!(limits_.acceleration > 0.0 && limits_.deceleration > 0.0 && limits_.velocity > 0.0 &&
        limits_.motor_time_constant > 0.0)) {
    throw InputError("a time-optimal design needs positive velocity, acceleration, deceleration and tc");
  }
}

std::pair<std::vector<double>, std::vector<double>> TimeOptimalDesignProblem::bounds() const {
  const double tc = limits_.motor_time_constant;
  const double a = limits_.acceleration, d = limits_.deceleration;
  return {{kLowestLimitShare * limits_.velocity, kLowestLimitShare * a, kLowestLimitShare * d,
           a / (kMaxRampTimeMultiple * tc), d / (kMaxRampTimeMultiple * tc)},
          {limits_.velocity, a, d, a / (kShortestJerkPhase * tc), d / (kShortestJerkPhase * tc)}};
}

std::array<std::string, 2> TimeOptimalDesignProblem::objective_names() const {
  if (objective_) return objective_->names();
  return {"travel_time", "peak_jerk"};
}

MotionLimits TimeOptimalDesignProblem::motion_limits(const std::vector<double>& x) {
  return {.velocity = x[0], .acceleration = x[1], .deceleration = x[2], .jerk = x[3], .decel_jerk = x[4]};
}

Profile TimeOptimalDesignProblem::profile(const std::vector<double>& x) const {
  return Profile(ProfileKind::kTimeOptimal, time_optimal_profile(limits_.distance, motion_limits(x)));
}

DesignEvaluation TimeOptimalDesignProblem::evaluate(const std::vector<double>& x) const {
  DesignEvaluation e;
  try {
    const Profile p = profile(x);
    const ProfileMetrics m = compute_metrics(p);
    e.travel_time = m.travel_time;
    e.peak_jerk = m.peak_jerk;
    e.violation += rotary_violation(p, limits_);
    e.objectives = {e.travel_time, e.peak_jerk};
    if (objective_) objective_->score_into(p, e);
  } catch (const InputError&) {
    e.violation = BezierDesignProblem::kInvalidShape;
  }
  return e;
}

}  // namespace takt
