#include "takt/design/time_optimal_design.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/input_error.hpp"
#include "support/paper_moves.hpp"
#include "takt/metrics/profile_metrics.hpp"
#include "takt/sim/settling_model.hpp"

namespace takt {
namespace {

using ::testing::HasSubstr;

// The paper's linear move with a lower deceleration threshold, as the tilt gives.
constexpr DesignLimits kLinear = [] {
  DesignLimits l = test::kPaperLinearLimits;
  l.deceleration = 1600.0;
  return l;
}();

std::shared_ptr<const SettlingObjective> nominal() {
  return std::make_shared<const SettlingObjective>(default_robot(), std::nullopt,
                                                   SettlingObjective::Against::kJerk);
}

TEST(TimeOptimalDesignProblem, TheBoxKeepsEveryCandidateWithinTheSlipLimits) {
  const TimeOptimalDesignProblem p(kLinear, nominal());
  const auto [lo, hi] = p.bounds();
  ASSERT_EQ(p.dimension(), 5u);
  EXPECT_EQ(hi[0], 800.0);
  EXPECT_EQ(hi[1], 1709.0);
  EXPECT_EQ(hi[2], 1600.0);
  // Jerk phases from 0.1·tc to 2.5·tc at the slip limit: J = A / phase.
  EXPECT_DOUBLE_EQ(lo[3], 1709.0 / (kMaxRampTimeMultiple * 0.42));
  EXPECT_DOUBLE_EQ(hi[3], 1709.0 / (0.1 * 0.42));
  for (std::size_t i = 0; i < lo.size(); ++i) EXPECT_LT(lo[i], hi[i]);
}

TEST(TimeOptimalDesignProblem, EvaluatesTheProfileItsLimitsMakeOnTheRobot) {
  const TimeOptimalDesignProblem p(kLinear, nominal());
  const std::vector<double> x = {800.0, 1709.0, 1600.0, 20000.0, 15000.0};
  const DesignEvaluation e = p.evaluate(x);
  const Profile profile = p.profile(x);
  const ProfileMetrics m = compute_metrics(profile);
  ASSERT_TRUE(e.feasible());
  EXPECT_EQ(e.travel_time, m.travel_time);
  EXPECT_LE(m.peak_acceleration, 1709.0 * (1 + 1e-12));
  EXPECT_LE(m.peak_deceleration, 1600.0 * (1 + 1e-12));
  EXPECT_NEAR(m.peak_jerk, 20000.0, 1e-9 * 20000.0);
  ASSERT_TRUE(e.move_and_settle.has_value());
  EXPECT_GT(*e.move_and_settle, m.travel_time);  // the arm rings after the move: settling takes time
  EXPECT_DOUBLE_EQ(*e.move_and_settle, SettlingModel(default_robot()).predict(profile).move_and_settle());
  EXPECT_EQ(TimeOptimalDesignProblem::motion_limits(x).decel_jerk, 15000.0);
}

// Without an objective (the base of a shaped design) a candidate scores its travel time and peak jerk.
TEST(TimeOptimalDesignProblem, WithoutAnObjectiveScoresTravelTimeAndPeakJerkAndNeedsPositiveLimits) {
  const TimeOptimalDesignProblem p(kLinear, nullptr);
  const std::vector<double> x = p.bounds().second;
  const DesignEvaluation e = p.evaluate(x);
  const ProfileMetrics m = compute_metrics(p.profile(x));
  ASSERT_TRUE(e.feasible());
  EXPECT_EQ(e.objectives[0], m.travel_time);
  EXPECT_EQ(e.objectives[1], m.peak_jerk);
  EXPECT_FALSE(e.move_and_settle);
  EXPECT_EQ(p.objective_names()[0], "travel_time");
  DesignLimits zero = kLinear;
  zero.acceleration = 0.0;
  EXPECT_THAT(test::input_error_of([&] { (void)TimeOptimalDesignProblem(zero, nominal()); }),
              HasSubstr("positive velocity, acceleration"));
}

}  // namespace
}  // namespace takt
