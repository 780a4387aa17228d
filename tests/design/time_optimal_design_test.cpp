#include "takt/design/time_optimal_design.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "support/input_error.hpp"
#include "support/paper_moves.hpp"
#include "takt/design/design_run.hpp"
#include "takt/metrics/profile_metrics.hpp"
#include "takt/sim/settling_model.hpp"
#include "takt/sim/simulation.hpp"
#include "takt/spec/design_file.hpp"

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

// tests/data/unshaped_move_and_settle.toml: the unshaped time-optimal design for move-and-settle on
// the built-in robot watched for 3 s. Its recommendation converged (the same to 0.5 % whatever the
// seed), and what it scores is what `takt simulate`, noise included, measures. Before the seeds,
// the search beyond NSGA-II and the noise margin, seeds 1, 2, 3 gave 1.589, 1.592, 1.536 s in the
// model and 1.647, 1.691, 1.591 s simulated.
TEST(TimeOptimalMoveAndSettleDesign, ConvergesWhateverTheSeedAndSettlesInTheSimulationAsScored) {
  const std::string path = std::string(TAKT_EXAMPLES_DIR) + "/../tests/data/unshaped_move_and_settle.toml";
  std::vector<double> scored;
  for (const unsigned seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(seed);
    DesignSpec spec = load_design_spec(path);
    spec.optimizer.seed = seed;
    const RobotModel robot = design_robot(spec, path);
    const DesignRun run = run_design(spec, robot, path);
    scored.push_back(run.front.rows[run.best][0]);
    const SimulationResult sim = simulate(run.best_profile, robot);
    ASSERT_TRUE(sim.settling_time);
    EXPECT_LE(sim.travel_time + *sim.settling_time, 1.01 * scored.back());
    // The design cannot beat the move that ignores settling: the trapezoid at its limits.
    EXPECT_GT(scored.back(), 680.0 / 800.0 + 800.0 / 1709.14);
  }
  const auto [least, most] = std::minmax_element(scored.begin(), scored.end());
  EXPECT_LE(*most, 1.005 * *least);
  EXPECT_LE(*least, 1.425);  // 1.536 s at its best before
}

}  // namespace
}  // namespace takt
