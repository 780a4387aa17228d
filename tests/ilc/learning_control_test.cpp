#include "takt/ilc/learning_control.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "takt/error.hpp"
#include "takt/profile/bezier_profile.hpp"
#include "takt/sim/simulation.hpp"

namespace takt {
namespace {

const Profile kCubic(BezierProfile(680.0, 647.8219, {3, 1.0469, {0.4032}}));

// A P servo with a motor lag and no arm vibration: a known linear plant.
RobotModel plant() {
  RobotModel robot;
  robot.modes = {ArmMode{12.1, 0.02, 0.0}};
  robot.sensor_noise = 0.0;
  robot.settling.repeats = 1;
  robot.wafer.reset();
  return robot;
}

TEST(Ilc, DefaultGainAndFilterCutTheErrorEveryIteration) {
  const IlcRun run = run_ilc(kCubic, plant(), IlcSettings{});
  ASSERT_EQ(run.iterations.size(), 6u);
  EXPECT_TRUE(run.converged) << run.status;
  EXPECT_LT(run.convergence_bound, 1.0);
  for (size_t i = 1; i < run.iterations.size(); ++i) {
    EXPECT_LT(run.iterations[i].rms_error, run.iterations[i - 1].rms_error) << "iteration " << i;
  }
  EXPECT_LE(run.iterations.back().rms_error, 0.2 * run.iterations.front().rms_error);
  // The learned input still starts at rest at 0 and ends at rest at the distance, to what the
  // zero-phase filter spreads of the correction.
  const auto& u = run.input;
  const double rate = plant().rate;
  EXPECT_NEAR(u.front(), 0.0, 1e-5 * 680.0);
  EXPECT_NEAR(u.back(), 680.0, 1e-5 * 680.0);
  EXPECT_NEAR((u[1] - u[0]) * rate, 0.0, 1e-3 * 647.8);
  EXPECT_NEAR((u.back() - u[u.size() - 2]) * rate, 0.0, 1e-3 * 647.8);
}

TEST(Ilc, AGainThatBreaksTheConditionIsReportedAsDiverging) {
  const IlcSettings greedy{3.0, 500.0, 8};
  EXPECT_GE(ilc_convergence_bound(plant(), greedy), 1.0);
  const IlcRun run = run_ilc(kCubic, plant(), greedy);
  EXPECT_FALSE(run.converged);
  EXPECT_EQ(run.status.rfind("diverging", 0), 0u) << run.status;
  EXPECT_LT(run.iterations.size(), 9u);  // stopped early
}

TEST(Ilc, UpdateLeavesAPerfectRunAloneAndRejectsMismatchedLogs) {
  const std::vector<double> r = {0.0, 1.0, 2.0, 3.0};
  const auto next = ilc_update(r, r, r, 1000.0, IlcSettings{});
  for (size_t i = 0; i < r.size(); ++i) EXPECT_NEAR(next[i], r[i], 1e-12);
  const std::vector<double> short_log = {0.0, 1.0};
  EXPECT_THROW((void)ilc_update(r, r, short_log, 1000.0, IlcSettings{}), InputError);
  EXPECT_THROW((void)ilc_update(r, r, r, 1000.0, IlcSettings{-1.0, 10.0, 1}), InputError);
}

}  // namespace
}  // namespace takt
