#include "takt/design/paper_asymmetric.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "takt/metrics/profile_metrics.hpp"

namespace takt {
namespace {

TEST(PaperAsymmetric, KeepsTheAccelKneeAndTakesTheSmoothestDecelDesignAtItsVelocity) {
  // Decel limit 20 mm/s² below the accel limit, as the tilted end effector gives (paper §4.1).
  const DesignLimits limits{680.0, 800.0, 0.42, 1709.14, 1689.14};
  const BezierDesignProblem problem(limits, default_ramp_bounds(5), default_ramp_bounds(3));
  const PaperAsymmetricDesign d =
      design_paper_asymmetric(problem, {.population = 40, .generations = 40, .seed = 2, .threads = 2});
  const auto& knee = d.accel_design.front[d.accel_design.knee].x;
  ASSERT_EQ(d.x.size(), problem.dimension());
  for (size_t i = 0; i < knee.size(); ++i) EXPECT_EQ(d.x[i], knee[i]);  // accel ramp and velocity
  EXPECT_TRUE(d.evaluation.feasible());
  const ProfileMetrics m = compute_metrics(Profile(problem.profile(d.x)));
  EXPECT_LE(m.peak_deceleration, limits.deceleration * (1 + 1e-12));
  EXPECT_LE(m.peak_acceleration, limits.acceleration * (1 + 1e-12));
  // The fast knee cruises at the velocity limit. At that velocity the smoothest symmetric decel
  // design has the longest ramps that fit: jerk and deceleration fall with the ramp time, and the
  // two ramps cover the distance when each lasts distance/velocity (no cruise) — 0.85 s here.
  ASSERT_NEAR(knee[1], limits.velocity, 1e-4 * limits.velocity);
  const double no_cruise = limits.distance / limits.velocity;
  EXPECT_NEAR(d.x[knee.size()], no_cruise, 1e-4 * no_cruise);
  // The pick is on the decel front, and no design there that keeps the velocity is smoother.
  const DesignPoint& pick = d.decel_design.front[d.decel_pick];
  EXPECT_NEAR(pick.x[0], d.x[knee.size()], 1e-4 * no_cruise);
  for (const DesignPoint& other : d.decel_design.front) {
    if (other.x[1] >= knee[1] * (1 - 1e-4)) EXPECT_GE(other.objectives[1], pick.objectives[1] * (1 - 1e-9));
  }
}

// With a slipperier wafer (μ = 0.15: the slip limits 1231.24 and 1214.99 mm/s²) the knee cruises
// below the velocity limit with ramps that fill the distance, and the pick, a hair slower, has its
// decel ramp stretched for the knee's velocity: the two ramps overran the distance by 1e-4 and the
// design was refused. Now the velocity falls until they fit.
TEST(PaperAsymmetric, AKneeWithoutCruiseGetsADecelRampThatFits) {
  const DesignLimits limits{680.0, 800.0, 0.42, 1231.24, 1214.99};
  const BezierDesignProblem problem(limits, default_ramp_bounds(5), default_ramp_bounds(3));
  const PaperAsymmetricDesign d =
      design_paper_asymmetric(problem, {.population = 32, .generations = 40, .seed = 1, .threads = 2});
  EXPECT_TRUE(d.evaluation.feasible());
  const auto& knee = d.accel_design.front[d.accel_design.knee].x;
  const double ramps = d.x[0] + d.x[knee.size()];
  EXPECT_LE(0.5 * ramps * d.x[1], limits.distance);
  EXPECT_NEAR(d.x[1], knee[1], 1e-3 * knee[1]);
  EXPECT_EQ(d.x[0], knee[0]);
  const ProfileMetrics m = compute_metrics(Profile(problem.profile(d.x)));
  EXPECT_LE(m.peak_deceleration, limits.deceleration * (1 + 1e-12));
  EXPECT_LE(m.peak_acceleration, limits.acceleration * (1 + 1e-12));
  EXPECT_NEAR(m.distance, limits.distance, 1e-9 * limits.distance);
}

}  // namespace
}  // namespace takt
