#pragma once

#include <memory>

#include "takt/design/bezier_design.hpp"
#include "takt/design/design_problem.hpp"
#include "takt/design/settling_objective.hpp"
#include "takt/profile/motion_limits.hpp"
#include "takt/profile/profile.hpp"

namespace takt {

/// A trapezoidal velocity profile as a design family (beyond the paper): x = (velocity,
/// acceleration, deceleration), boxed by v_max and the slip limits (5 % … 100 %). Its jerk is
/// unbounded, so alone it is scored by move-and-settle only; it is the base that input shaping
/// smooths (docs/design-spec.md). Without an objective, candidates are scored by (travel time, ∞).
class TrapezoidDesignProblem : public DesignProblem {
 public:
  /// Throws InputError on invalid limits.
  TrapezoidDesignProblem(const DesignLimits& limits, std::shared_ptr<const SettlingObjective> objective);

  [[nodiscard]] std::size_t dimension() const override { return 3; }
  [[nodiscard]] std::pair<std::vector<double>, std::vector<double>> bounds() const override;
  [[nodiscard]] DesignEvaluation evaluate(const std::vector<double>& x) const override;
  [[nodiscard]] std::array<std::string, 2> objective_names() const override;
  [[nodiscard]] Profile candidate_profile(const std::vector<double>& x) const override;
  [[nodiscard]] std::optional<MotionLimits> candidate_limits(const std::vector<double>& x) const override {
    return motion_limits(x);
  }

  [[nodiscard]] static MotionLimits motion_limits(const std::vector<double>& x);

 private:
  DesignLimits limits_;
  std::shared_ptr<const SettlingObjective> objective_;
};

}  // namespace takt
