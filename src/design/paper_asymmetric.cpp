#include "takt/design/paper_asymmetric.hpp"

#include <cmath>
#include <limits>

#include "takt/error.hpp"

namespace takt {

PaperAsymmetricDesign design_paper_asymmetric(const BezierDesignProblem& asymmetric,
                                              const OptimizerOptions& options,
                                              const DesignProgress& progress) {
  if (!asymmetric.asymmetric()) throw InputError("the paper's asymmetric design needs a [decel] ramp");
  DesignLimits accel_limits = asymmetric.limits();
  accel_limits.deceleration = accel_limits.acceleration;
  DesignLimits decel_limits = asymmetric.limits();
  decel_limits.acceleration = decel_limits.deceleration;
  const BezierDesignProblem accel_problem(accel_limits, asymmetric.accel_bounds(), std::nullopt);
  const BezierDesignProblem decel_problem(decel_limits, *asymmetric.decel_bounds(), std::nullopt);

  PaperAsymmetricDesign d;
  d.accel_design = design_nsga2(accel_problem, options, progress);
  d.decel_design = design_nsga2(decel_problem, options, progress);
  const std::vector<double>& knee = d.accel_design.front[d.accel_design.knee].x;
  const double velocity = knee[1];
  double nearest = std::numeric_limits<double>::infinity();
  bool found = false;
  for (std::size_t i = 0; i < d.decel_design.front.size(); ++i) {
    const std::vector<double>& c = d.decel_design.front[i].x;
    const double gap = std::abs(c[1] - velocity);
    if (gap >= nearest) continue;
    // The decel ramp (time and ratios) of this design, run at the knee's velocity.
    std::vector<double> x = knee;
    x.push_back(c[0]);
    x.insert(x.end(), c.begin() + 2, c.end());
    const DesignEvaluation e = asymmetric.evaluate(x);
    if (!e.feasible()) continue;
    nearest = gap;
    d.decel_pick = i;
    d.x = std::move(x);
    d.evaluation = e;
    found = true;
  }
  if (!found) {
    throw InputError("paper method: no design on the decel front keeps the knee's velocity " +
                     format_number(velocity) +
                     " within the limits (the ramps overrun the distance or exceed the deceleration limit)");
  }
  return d;
}

}  // namespace takt
