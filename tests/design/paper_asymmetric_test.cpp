#include "takt/design/paper_asymmetric.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "takt/metrics/profile_metrics.hpp"

namespace takt {
namespace {

TEST(PaperAsymmetric, KeepsTheAccelKneeAndTakesTheNearestFeasibleDecelDesign) {
  // Decel limit 20 mm/s² below the accel limit, as the tilted end effector gives (paper §4.1).
  const DesignLimits limits{680.0, 800.0, 0.42, 1709.14, 1689.14};
  const BezierDesignProblem problem(limits, default_ramp_bounds(5), default_ramp_bounds(3));
  const PaperAsymmetricDesign d =
      design_paper_asymmetric(problem, {.population = 40, .generations = 40, .seed = 2, .threads = 2});
  const auto& knee = d.accel_design.front[d.accel_design.knee].x;
  const auto& pick = d.decel_design.front[d.decel_pick].x;
  ASSERT_EQ(d.x.size(), problem.dimension());
  for (size_t i = 0; i < knee.size(); ++i) EXPECT_EQ(d.x[i], knee[i]);  // accel ramp and velocity
  EXPECT_EQ(d.x[knee.size()], pick[0]);                                 // decel ramp time
  EXPECT_EQ(d.x.back(), pick[2]);                                       // decel shape
  EXPECT_TRUE(d.evaluation.feasible());
  const ProfileMetrics m = compute_metrics(Profile(problem.profile(d.x)));
  EXPECT_LE(m.peak_deceleration, limits.deceleration * (1 + 1e-12));
  EXPECT_LE(m.peak_acceleration, limits.acceleration * (1 + 1e-12));
  // No other decel design that stays feasible at the knee's velocity is nearer in velocity.
  for (const DesignPoint& other : d.decel_design.front) {
    std::vector<double> x = knee;
    x.push_back(other.x[0]);
    x.push_back(other.x[2]);
    if (problem.evaluate(x).feasible())
      EXPECT_GE(std::abs(other.x[1] - knee[1]), std::abs(pick[1] - knee[1]));
  }
}

}  // namespace
}  // namespace takt
