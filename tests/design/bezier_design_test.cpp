#include "takt/design/bezier_design.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/input_error.hpp"
#include "support/paper_moves.hpp"
#include "takt/design/settling_objective.hpp"
#include "takt/metrics/profile_metrics.hpp"

namespace takt {
namespace {

using ::testing::HasSubstr;

TEST(BezierDesignProblem, BoundsAreTheMotorRangesOfEq7) {
  const BezierDesignProblem p(test::kPaperLinearLimits, default_ramp_bounds(3), std::nullopt);
  const auto [lo, hi] = p.bounds();
  ASSERT_EQ(p.dimension(), 3u);  // x1, x2, x3
  EXPECT_EQ(lo[0], 0.42);
  EXPECT_EQ(hi[0], kMaxRampTimeMultiple * 0.42);
  EXPECT_DOUBLE_EQ(lo[1], 680.0 / (2.0 * kMaxRampTimeMultiple * 0.42));
  EXPECT_EQ(hi[1], 800.0);
}

TEST(BezierDesignProblem, EvaluatesTheTravelTimeOfEq3AndTheExactPeaks) {
  const BezierDesignProblem p(test::kPaperLinearLimits, default_ramp_bounds(3), std::nullopt);
  const std::vector<double> x = {1.0469, 647.8219, 0.4032};  // the paper's Table 5 cubic
  const DesignEvaluation e = p.evaluate(x);
  EXPECT_NEAR(e.travel_time, 1.0469 + 680.0 / 647.8219, 1e-12);  // f1 = x1 + S/x2
  const ProfileMetrics m = compute_metrics(Profile(p.profile(x)));
  EXPECT_DOUBLE_EQ(e.peak_jerk, m.peak_jerk);
  EXPECT_NEAR(m.peak_acceleration, 647.8219 / (1.0469 * (1.0 - 0.4032)), 1e-9);  // x2/(x1·(1 − c))
  EXPECT_TRUE(e.feasible());
}

TEST(BezierDesignProblem, ViolationsGrowWithTheExcess) {
  const BezierDesignProblem p(test::kPaperLinearLimits, default_ramp_bounds(3), std::nullopt);
  const DesignEvaluation a_little = p.evaluate({0.5, 700.0, 0.4});
  const DesignEvaluation a_lot = p.evaluate({0.43, 800.0, 0.4});
  EXPECT_FALSE(a_little.feasible());
  EXPECT_GT(a_lot.violation, a_little.violation);
}

// A cubic ramp's peak acceleration, x2/(x1·(1 − c)) (the closed form checked above), at `limit`:
// the ramp time a repair must give.
double cubic_time_at(double velocity, double ratio, double limit) {
  return velocity / (limit * (1.0 - ratio));
}

TEST(BezierDesignProblem, RepairStretchesATooSteepRampOntoItsLimitAndLeavesTheRest) {
  DesignLimits limits = test::kPaperLinearLimits;
  limits.deceleration = 1500.0;  // a symmetric design's one ramp meets the lower limit
  const BezierDesignProblem symmetric(limits, default_ramp_bounds(3), std::nullopt);
  const std::vector<double> steep = {0.5, 700.0, 0.4};
  ASSERT_FALSE(symmetric.evaluate(steep).feasible());
  const std::vector<double> fixed = symmetric.repaired(steep);
  EXPECT_NEAR(fixed[0], cubic_time_at(700.0, 0.4, 1500.0), 1e-9);
  EXPECT_EQ(fixed[1], 700.0);
  EXPECT_EQ(fixed[2], 0.4);
  EXPECT_TRUE(symmetric.evaluate(fixed).feasible());
  const std::vector<double> gentle = {1.0469, 647.8219, 0.4032};
  EXPECT_EQ(symmetric.repaired(gentle), gentle);

  // Asymmetric: each ramp meets its own limit, and only the steep one is stretched.
  const BezierDesignProblem asymmetric(limits, default_ramp_bounds(3), default_ramp_bounds(3));
  const std::vector<double> steep_decel = {1.0, 700.0, 0.4, 0.5, 0.4};
  const std::vector<double> stretched = asymmetric.repaired(steep_decel);
  EXPECT_EQ(stretched[0], 1.0);
  EXPECT_NEAR(stretched[3], cubic_time_at(700.0, 0.4, 1500.0), 1e-9);
  EXPECT_TRUE(asymmetric.evaluate(stretched).feasible());
  const std::vector<double> steep_accel = {0.5, 700.0, 0.4, 1.0, 0.4};
  EXPECT_NEAR(asymmetric.repaired(steep_accel)[0], cubic_time_at(700.0, 0.4, limits.acceleration), 1e-9);

  // A ramp the box cannot stretch far enough ends at the box's longest and stays infeasible.
  limits.deceleration = 200.0;
  const BezierDesignProblem crawling(limits, default_ramp_bounds(3), std::nullopt);
  const std::vector<double> clamped = crawling.repaired({0.5, 800.0, 0.9});
  EXPECT_EQ(clamped[0], crawling.bounds().second[0]);
  EXPECT_FALSE(crawling.evaluate(clamped).feasible());
}

TEST(BezierDesignProblem, RepairOfAMoveAndSettleCandidateSlowsItOntoItsLimitAndKeepsItsRamps) {
  DesignLimits limits = test::kPaperLinearLimits;
  limits.deceleration = 1500.0;
  BezierDesignProblem settle(limits, default_ramp_bounds(3), std::nullopt);
  settle.use_settling_objective(std::make_shared<const SettlingObjective>(default_robot(), std::nullopt,
                                                                          SettlingObjective::Against::kJerk));
  const std::vector<double> steep = {0.5, 700.0, 0.4};
  ASSERT_FALSE(settle.evaluate(steep).feasible());
  const std::vector<double> slowed = settle.repaired(steep);
  EXPECT_EQ(slowed[0], 0.5);
  EXPECT_EQ(slowed[2], 0.4);
  // A cubic ramp's peak acceleration is v / (t·(1 − r)): the limit's velocity, to the bisection's 1e-6.
  EXPECT_NEAR(slowed[1], 1500.0 * 0.5 * (1.0 - 0.4), 1e-6 * 700.0);
  EXPECT_LE(slowed[1], 1500.0 * 0.5 * (1.0 - 0.4));
  EXPECT_TRUE(settle.evaluate(slowed).feasible());
  const std::vector<double> gentle = {1.0469, 647.8219, 0.4032};
  EXPECT_EQ(settle.repaired(gentle), gentle);
  // Where even the box's lowest velocity breaks a limit, the candidate comes back as it was.
  limits.deceleration = 200.0;
  BezierDesignProblem crawling(limits, default_ramp_bounds(3), std::nullopt);
  crawling.use_settling_objective(std::make_shared<const SettlingObjective>(
      default_robot(), std::nullopt, SettlingObjective::Against::kJerk));
  const std::vector<double> hopeless = {0.5, 800.0, 0.9};
  EXPECT_EQ(crawling.repaired(hopeless), hopeless);
}

TEST(BezierDesignProblem, InfeasibleLimitsAreRefusedWithTheCause) {
  DesignLimits slow = test::kPaperLinearLimits;
  slow.velocity = 100.0;
  EXPECT_THAT(
      test::input_error_of([&] { (void)BezierDesignProblem(slow, default_ramp_bounds(3), std::nullopt); }),
      HasSubstr("needs a velocity of at least"));
}

}  // namespace
}  // namespace takt
