#include "takt/design/trapezoid_design.hpp"

#include <algorithm>
#include <limits>

#include "takt/error.hpp"
#include "takt/profile/trapezoid.hpp"

namespace takt {
TrapezoidDesignProblem::TrapezoidDesignProblem(const DesignLimits& limits,
                                               std::shared_ptr<const SettlingObjective> objective)
    : limits_(limits), objective_(std::move(objective)) {
  if (!(limits_.acceleration > 0.0 && limits_.deceleration > 0.0 && limits_.velocity > 0.0))
    throw InputError("a trapezoid design needs positive velocity, acceleration and deceleration limits");
}

std::pair<std::vector<double>, std::vector<double>> TrapezoidDesignProblem::bounds() const {
  return {{kLowestLimitShare * limits_.velocity, kLowestLimitShare * limits_.acceleration,
           kLowestLimitShare * limits_.deceleration},
          {limits_.velocity, limits_.acceleration, limits_.deceleration}};
}

MotionLimits TrapezoidDesignProblem::motion_limits(const std::vector<double>& x) {
  return {.velocity = x[0], .acceleration = x[1], .deceleration = x[2]};
}

Profile TrapezoidDesignProblem::candidate_profile(const std::vector<double>& x) const {
  return Profile(ProfileKind::kTrapezoid, trapezoid_profile(limits_.distance, motion_limits(x)));
}

std::array<std::string, 2> TrapezoidDesignProblem::objective_names() const {
  if (objective_) return objective_->names();
  return {"travel_time", "peak_jerk"};
}

DesignEvaluation TrapezoidDesignProblem::evaluate(const std::vector<double>& x) const {
  DesignEvaluation e;
  try {
    const Profile p = candidate_profile(x);
    e.travel_time = p.duration();
    e.peak_jerk = std::numeric_limits<double>::infinity();
    e.violation += rotary_violation(p, limits_);
    e.objectives = {e.travel_time, e.peak_jerk};
    if (objective_) objective_->score_into(p, e);
  } catch (const InputError&) {
    e.violation = BezierDesignProblem::kInvalidShape;
  }
  return e;
}

}  // namespace takt
