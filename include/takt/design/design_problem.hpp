#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "takt/design/pareto.hpp"
#include "takt/profile/motion_limits.hpp"
#include "takt/profile/profile.hpp"

namespace takt {

/// Objectives of one candidate and how far it is from feasible.
struct DesignEvaluation {
  double travel_time = 0.0;  ///< f1 [s]
  double peak_jerk = 0.0;    ///< f2: exact max |jerk| [unit/s³]
  /// 0 when feasible; otherwise the sum of relative violations (cruise < 0, peak acceleration or
  /// deceleration over its limit), or kInvalidShape when a ramp's time runs backwards.
  double violation = 0.0;
  /// What the optimizer minimises: (travel time, peak jerk), or a settling objective's pair.
  Objectives objectives{};
  std::optional<double> move_and_settle;  ///< nominal, when a settling objective is set
  [[nodiscard]] bool feasible() const { return violation == 0.0; }
};

/// What NSGA-II needs of a design problem: box bounds on x and the evaluation of a candidate.
class DesignProblem {
 public:
  virtual ~DesignProblem() = default;
  [[nodiscard]] virtual std::size_t dimension() const = 0;
  [[nodiscard]] virtual std::pair<std::vector<double>, std::vector<double>> bounds() const = 0;
  [[nodiscard]] virtual DesignEvaluation evaluate(const std::vector<double>& x) const = 0;
  /// A candidate moved onto its limits where a limit it breaks has a direct cure (a Bezier ramp too
  /// steep for its acceleration limit made longer), so that a single-objective search walks along
  /// the active limit instead of against a penalty's wall (docs/method.md §3). By default x itself.
  [[nodiscard]] virtual std::vector<double> repaired(const std::vector<double>& x) const { return x; }
  /// Names of the two objectives (the first columns of pareto.csv).
  [[nodiscard]] virtual std::array<std::string, 2> objective_names() const = 0;
  /// The profile a candidate describes (throws InputError when it is invalid).
  [[nodiscard]] virtual Profile candidate_profile(const std::vector<double>& x) const = 0;
  /// The limits a limit-driven candidate is made under (what its spec records), or none.
  [[nodiscard]] virtual std::optional<MotionLimits> candidate_limits(const std::vector<double>& x) const {
    (void)x;
    return std::nullopt;
  }

 protected:
  DesignProblem() = default;
  DesignProblem(const DesignProblem&) = default;
  DesignProblem& operator=(const DesignProblem&) = default;
};

}  // namespace takt
