#include "takt/profile/input_shaper.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "takt/error.hpp"
#include "takt/metrics/profile_metrics.hpp"
#include "takt/profile/profile.hpp"
#include "takt/profile/scurve.hpp"
#include "takt/sim/simulation.hpp"

namespace takt {
namespace {

Profile base_move() {
  return Profile(ProfileKind::kSCurve, scurve_profile(680.0, 748.9721, {0.4554, 2.0 / 3.0}));
}

Profile shaped(const InputShaper& s) {
  return Profile(ShapedProfile(std::make_shared<const Profile>(base_move()), s));
}

// Residual peak of an ideal axis carrying one mode (noise off).
double residual(const Profile& p, double frequency, double damping) {
  RobotModel robot;
  robot.servo.kind = ServoModel::Kind::kIdeal;
  robot.modes = {ArmMode{frequency, damping, 0.004}};
  robot.sensor_noise = 0.0;
  robot.settling.repeats = 1;
  robot.settling.window = 1.0;
  return simulate(p, robot).residual_peak;
}

TEST(InputShaper, ImpulsesOfTheUndampedZvAndZvd) {
  const ShaperImpulses zv = shaper_impulses({InputShaper::Kind::kZv, 10.0, 0.0});
  ASSERT_EQ(zv.count, 2);
  EXPECT_DOUBLE_EQ(zv.amplitude[0], 0.5);
  EXPECT_DOUBLE_EQ(zv.time[1], 0.05);
  const ShaperImpulses zvd = shaper_impulses({InputShaper::Kind::kZvd, 10.0, 0.1});
  double sum = 0.0;
  for (int i = 0; i < zvd.count; ++i) sum += zvd.amplitude[size_t(i)];
  EXPECT_NEAR(sum, 1.0, 1e-15);
  EXPECT_NEAR(zvd.duration(), 1.0 / (10.0 * std::sqrt(1 - 0.01)), 1e-15);
  EXPECT_THROW((void)shaper_impulses({InputShaper::Kind::kZv, -1.0, 0.0}), InputError);
}

TEST(InputShaper, ShapedMoveStaysRestToRestAndAddsTheShaperDuration) {
  const Profile p = shaped({InputShaper::Kind::kMzv, 12.1, 0.02});
  const ShaperImpulses impulses = shaper_impulses({InputShaper::Kind::kMzv, 12.1, 0.02});
  EXPECT_NEAR(p.duration(), base_move().duration() + impulses.duration(), 1e-15);
  EXPECT_NEAR(p.at(p.duration() - 1e-9).position, 680.0, 1e-6);
  EXPECT_EQ(p.at(p.duration()).position, 680.0);
  const ProfileMetrics m = compute_metrics(p);
  EXPECT_LE(m.peak_velocity, 748.9721 * (1 + 1e-12));
  EXPECT_NEAR(m.accel_time + m.cruise_time + m.decel_time, p.duration(), 1e-12);
}

// 12.5 Hz: half a period is exactly 400 steps at 10 kHz, so the shifted copies share the grid.
TEST(InputShaper, ZvCancelsAnUndampedModeAndZvdIsMoreRobust) {
  const double f = 12.5;
  const double plain = residual(base_move(), f, 0.0);
  ASSERT_GT(plain, 1e-3);
  EXPECT_LT(residual(shaped({InputShaper::Kind::kZv, f, 0.0}), f, 0.0), 1e-6 * plain);
  for (const double error : {0.9, 1.1}) {
    const double zv = residual(shaped({InputShaper::Kind::kZv, f, 0.0}), error * f, 0.0);
    const double zvd = residual(shaped({InputShaper::Kind::kZvd, f, 0.0}), error * f, 0.0);
    EXPECT_LT(zvd, zv) << "frequency error " << error;
  }
}

TEST(InputShaper, DampedShapersCancelTheirDesignMode) {
  const double f = 12.5, zeta = 0.05;
  const double plain = residual(base_move(), f, zeta);
  EXPECT_LT(residual(shaped({InputShaper::Kind::kZvd, f, zeta}), f, zeta), 1e-4 * plain);
  EXPECT_LT(residual(shaped({InputShaper::Kind::kMzv, f, zeta}), f, zeta), 1e-2 * plain);
  EXPECT_LT(residual(shaped({InputShaper::Kind::kEi, f, zeta}), f, zeta), 0.1 * plain);
}

}  // namespace
}  // namespace takt
