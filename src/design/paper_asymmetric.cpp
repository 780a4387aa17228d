#include "takt/design/paper_asymmetric.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "takt/design/front_polish.hpp"
#include "takt/error.hpp"

namespace takt {
namespace {

// Decel-front designs whose velocity is within this share of the knee's have the knee's velocity.
constexpr double kSameVelocity = 1e-4;
// Halvings of the slope's logarithmic range [kEndSlope, 1/kEndSlope] in the search for the pick.
constexpr int kSlopeHalvings = 14;
// A velocity lowered so that the ramps fit the distance lands this far inside it (rounding).
constexpr double kFitMargin = 1e-12;

// The design the paper takes from the decel front: the one with the knee's velocity. Where a whole
// stretch of the front shares it (the velocity limit, where a fast knee sits), the smoothest of them.
// Along the front by its slope (slope_weights()), each point a weighted-sum search, the velocity
// falls as the slope grows: the largest slope whose point keeps the velocity is found by halving.
SearchResult smoothest_at_velocity(const BezierDesignProblem& decel, const OptimizerOptions& options,
                                   const std::vector<DesignPoint>& front, double velocity) {
  const auto point = [&](double log_slope) {
    return least_weighted_sum(decel, options, front, slope_weights(front, std::exp(log_slope)));
  };
  const auto keeps = [&](const SearchResult& r) { return r.x[1] >= velocity * (1.0 - kSameVelocity); };
  double lo = std::log(kEndSlope);
  double hi = -lo;
  SearchResult best = point(lo);
  long long evaluations = best.evaluations;
  if (!keeps(best)) return best;  // even the front's fast end is slower: the nearest
  for (int i = 0; i < kSlopeHalvings; ++i) {
    const double mid = 0.5 * (lo + hi);
    SearchResult at = point(mid);
    evaluations += at.evaluations;
    if (keeps(at)) {
      lo = mid;
      best = std::move(at);
    } else {
      hi = mid;
    }
  }
  best.evaluations = evaluations;
  return best;
}

}  // namespace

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
  d.accel_design = with_polished_knee(accel_problem, options, design_nsga2(accel_problem, options, progress));
  const DesignResult decel_nsga2 = design_nsga2(decel_problem, options, progress);
  const std::vector<double>& knee = d.accel_design.front[d.accel_design.knee].x;
  const double velocity = knee[1];
  const auto started = std::chrono::steady_clock::now();
  const SearchResult pick = smoothest_at_velocity(decel_problem, options, decel_nsga2.front, velocity);
  d.decel_design = joined(decel_problem, decel_nsga2, {pick.x}, pick.evaluations, started);
  // The decel ramp (time and ratios) of the pick, run at the knee's velocity: stretched onto the
  // deceleration limit where the knee's velocity is the higher.
  std::vector<double> x = knee;
  const std::size_t decel_time = x.size();
  x.push_back(pick.x[0]);
  x.insert(x.end(), pick.x.begin() + 2, pick.x.end());
  x = asymmetric.repaired(x);
  // A knee without cruise has ramps that fill the distance: a stretched decel ramp then overruns it,
  // and the velocity falls to what the two ramps fit (0.5·(t_a + t_d)·v = S; each ramp then less steep).
  const double ramps = x[0] + x[decel_time];
  const double fitting = 2.0 * asymmetric.limits().distance / ramps * (1.0 - kFitMargin);
  x[1] = std::min(x[1], fitting);
  const DesignEvaluation e = asymmetric.evaluate(x);
  if (!e.feasible()) {
    throw InputError(
        "paper method: the decel front's design at the knee's velocity " + format_number(velocity) +
        " does not fit the knee (the ramps overrun the distance or exceed the deceleration limit)");
  }
  // The pick on the decel front: itself, or the front's design that dominates it by a rounding.
  const auto& decel_front = d.decel_design.front;
  const Objectives picked = decel_problem.evaluate(pick.x).objectives;
  const auto at = std::find_if(decel_front.begin(), decel_front.end(), [&](const DesignPoint& p) {
    return p.x == pick.x || (p.objectives[0] <= picked[0] && p.objectives[1] <= picked[1]);
  });
  d.decel_pick = std::size_t(at - decel_front.begin());
  d.x = std::move(x);
  d.evaluation = e;
  return d;
}

}  // namespace takt
