#pragma once

#include <memory>

#include "takt/design/bezier_design.hpp"
#include "takt/design/design_problem.hpp"
#include "takt/design/settling_objective.hpp"
#include "takt/profile/motion_limits.hpp"
#include "takt/profile/profile.hpp"

namespace takt {

/// The jerk box of a time-optimal design: ramps whose jerk phases last from this many tc up to the
/// longest ramp (2.5·tc).
inline constexpr double kShortestJerkPhase = 0.1;

/// Move-and-settle design of a time-optimal jerk-limited S-curve (beyond the paper): x = (velocity,
/// acceleration, deceleration, jerk, decel_jerk), the limits it is made time-optimal under. The slip
/// limits and v_max bound x, so every candidate respects them (a rotation's √(α² + ω⁴) is checked on
/// top); the jerks span ramps whose jerk phases last 0.1·tc … 2.5·tc at the slip limit.
class TimeOptimalDesignProblem : public DesignProblem {
 public:
  /// Throws InputError on invalid limits. Without an objective, candidates are scored by (travel
  /// time, peak jerk) alone (the base of a shaped design, which scores the shaped profile).
  TimeOptimalDesignProblem(const DesignLimits& limits, std::shared_ptr<const SettlingObjective> objective);

  [[nodiscard]] std::size_t dimension() const override { return 5; }
  [[nodiscard]] std::pair<std::vector<double>, std::vector<double>> bounds() const override;
  [[nodiscard]] DesignEvaluation evaluate(const std::vector<double>& x) const override;
  [[nodiscard]] std::array<std::string, 2> objective_names() const override;

  [[nodiscard]] static MotionLimits motion_limits(const std::vector<double>& x);
  [[nodiscard]] Profile profile(const std::vector<double>& x) const;
  [[nodiscard]] Profile candidate_profile(const std::vector<double>& x) const override { return profile(x); }
  [[nodiscard]] std::optional<MotionLimits> candidate_limits(const std::vector<double>& x) const override {
    return motion_limits(x);
  }

 private:
  DesignLimits limits_;
  std::shared_ptr<const SettlingObjective> objective_;
};

}  // namespace takt
