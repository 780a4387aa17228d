#include "takt/sim/noisy_settling.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "takt/profile/time_optimal.hpp"
#include "takt/sim/simulation.hpp"

namespace takt {
namespace {

// A time-optimal S-curve whose residual swings at about 44 µm on the built-in robot (band 50 µm,
// laser noise 2 µm): some noisy repeats leave the band at a late peak, most do not.
Profile at_the_band_edge() {
  const MotionLimits limits{.velocity = 800.0,
                            .acceleration = 1721.6909984002307,
                            .deceleration = 1684.8244434146304,
                            .jerk = 19922.882261171566,
                            .decel_jerk = 20677.005198945695};
  return Profile(ProfileKind::kTimeOptimal, time_optimal_profile(680.0, limits));
}

double mean_noisy(const Profile& profile, const RobotModel& robot) {
  return *mean_noisy_settling(SettlingModel(robot).predict(profile), robot);
}

TEST(NoisySettling, IsTheMeanOfTheSimulationsNoisyRepeats) {
  RobotModel robot = default_robot();
  robot.wafer.reset();
  robot.settling.repeats = 2000;
  const Profile profile = at_the_band_edge();
  const SimulationResult s = simulate(profile, robot);
  ASSERT_TRUE(s.settling_time);
  std::vector<double> times;
  for (const auto& t : s.repeat_settling_times) times.push_back(t.value());
  const double late = double(std::count_if(times.begin(), times.end(), [&](double t) { return t > 0.05; }));
  ASSERT_GT(late, 10.0);  // the case is one where the noise decides
  ASSERT_LT(late, 0.5 * double(times.size()));
  const double n = double(times.size());
  const double mean = std::accumulate(times.begin(), times.end(), 0.0) / n;
  double squares = 0.0;
  for (double t : times) squares += (t - mean) * (t - mean);
  const double standard_error = std::sqrt(squares / (n - 1.0) / n);
  // Four standard errors of the repeats' mean, and the model's tip against the time-stepped one.
  EXPECT_NEAR(mean_noisy(profile, robot), mean, 4.0 * standard_error + 2e-4)
      << "standard error " << standard_error;
}

TEST(NoisySettling, WithoutNoiseIsTheNoiseFreeCrossing) {
  RobotModel robot = default_robot();
  robot.sensor_noise = 0.0;
  const SettlingPrediction p = SettlingModel(robot).predict(at_the_band_edge());
  ASSERT_TRUE(p.settling_time);
  EXPECT_EQ(mean_noisy_settling(p, robot), p.settling_time);
}

// Where a late peak of the residual crosses the band, the noise-free settling time jumps by a
// period's share; the mean over the noise moves smoothly, and grows as the band narrows.
TEST(NoisySettling, IsContinuousWhereTheNoiseFreeSettlingJumps) {
  RobotModel robot = default_robot();
  const Profile profile = at_the_band_edge();
  double previous = 0.0, jump = 0.0, steepest = 0.0, previous_crossing = 0.0;
  for (int i = 0; i <= 30; ++i) {
    robot.settling.band = 0.0445 - 5e-5 * double(i);  // 44.5 … 43.0 µm in 0.05 µm steps
    const SettlingPrediction p = SettlingModel(robot).predict(profile);
    ASSERT_TRUE(p.settling_time) << robot.settling.band;
    const double mean = *mean_noisy_settling(p, robot);
    if (i > 0) {
      EXPECT_GE(mean, previous - 1e-12) << robot.settling.band;
      steepest = std::max(steepest, mean - previous);
      jump = std::max(jump, *p.settling_time - previous_crossing);
    }
    previous = mean;
    previous_crossing = *p.settling_time;
  }
  ASSERT_GT(jump, 0.03);  // the noise-free settling jumped a peak over the range
  EXPECT_LT(steepest, 0.1 * jump);
}

}  // namespace
}  // namespace takt
