#include "takt/sim/settling_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "takt/profile/scurve.hpp"
#include "takt/profile/shaped_profile.hpp"
#include "takt/profile/time_optimal.hpp"
#include "takt/profile/trapezoid.hpp"
#include "takt/sim/simulation.hpp"
#include "takt/spec/profile_file.hpp"

namespace takt {
namespace {

// The simulation as the settling model sees it: no laser noise, one repeat.
RobotModel noise_free(RobotModel robot) {
  robot.sensor_noise = 0.0;
  robot.settling.repeats = 1;
  robot.wafer.reset();
  return robot;
}

void expect_agreement(const Profile& profile, const RobotModel& robot, const char* what) {
  const SettlingModel model(robot);
  const SettlingPrediction p = model.predict(profile);
  const SimulationResult s = simulate(profile, robot);
  // Time stepping (exact ZOH, the P loop sampled at the rate) against the convolution integral:
  // settling within 2 ms; the envelope bounds the residual from above (it sums every pole's share,
  // servo poles included, so it is loose while those last).
  EXPECT_GE(p.residual_amplitude, 0.99 * s.residual_peak - 1e-5) << what;
  ASSERT_EQ(p.settling_time.has_value(), s.settling_time.has_value()) << what;
  if (p.settling_time) EXPECT_NEAR(*p.settling_time, *s.settling_time, 2e-3) << what;
  EXPECT_GE(p.envelope_settling, p.settling_time.value_or(0.0) - 1e-9) << what;
}

TEST(SettlingModel, AgreesWithTheTimeSteppedSimulation) {
  const RobotModel p_servo = noise_free(default_robot());
  RobotModel ideal = p_servo;
  ideal.servo.kind = ServoModel::Kind::kIdeal;
  for (const char* name : {"cubic_linear", "quintic_linear", "quintic_cubic_linear", "scurve_cubic_linear",
                           "time_optimal_linear", "zvd_cubic_linear"}) {
    const Profile profile = load_profile_spec(std::string(TAKT_EXAMPLES_DIR) + "/" + name + ".toml");
    expect_agreement(profile, p_servo, name);
    expect_agreement(profile, ideal, name);
  }
  RobotModel longer = p_servo;
  longer.settling.window = 3.0;  // the quintic settles within it
  expect_agreement(load_profile_spec(std::string(TAKT_EXAMPLES_DIR) + "/quintic_linear.toml"), longer,
                   "quintic");
}

TEST(SettlingModel, ClosedFormForAnIdealServoAndOneUndampedStepOfAcceleration) {
  // An ideal servo, one mode, acceleration a0 over [0, t1] then −a0 over [t1, 2t1] (a bang-bang move):
  // the mode's residual amplitude is g·a0·|1 − 2e^{−iωt1} + e^{−2iωt1}| = g·a0·4 sin²(ωt1/2).
  RobotModel robot = noise_free(default_robot());
  robot.servo.kind = ServoModel::Kind::kIdeal;
  robot.modes = {{10.0, 0.0, 0.002}};  // undamped: the closed form holds exactly
  const double a0 = 1000.0, t1 = 0.537;
  const MotionLimits limits{.velocity = 1e6, .acceleration = a0, .deceleration = a0};
  const Profile bang(ProfileKind::kTrapezoid, trapezoid_profile(a0 * t1 * t1, limits));
  const double w = 2 * M_PI * 10.0;
  const double expected = 0.002 * a0 * 4 * std::pow(std::sin(w * t1 / 2), 2);
  const SettlingPrediction p = SettlingModel(robot).predict(bang);
  EXPECT_NEAR(p.residual_amplitude, expected, 1e-9 * expected);
  EXPECT_FALSE(p.settling_time);  // an undamped residual over the band never settles
}

TEST(SettlingModel, AZeroVibrationShaperLeavesNoResidualOnTheIdealServo) {
  RobotModel robot = noise_free(default_robot());
  robot.servo.kind = ServoModel::Kind::kIdeal;
  const ArmMode& mode = robot.modes.front();
  const auto base = std::make_shared<const Profile>(
      ProfileKind::kTimeOptimal,
      time_optimal_profile(
          680.0,
          {.velocity = 800, .acceleration = 1700, .deceleration = 1700, .jerk = 20000, .decel_jerk = 20000}));
  const SettlingModel model(robot);
  const double plain = model.predict(*base).residual_amplitude;
  const double shaped =
      model.predict(Profile(ShapedProfile(base, {InputShaper::Kind::kZv, mode.frequency, mode.damping})))
          .residual_amplitude;
  EXPECT_GT(plain, 0.01);
  EXPECT_LT(shaped, 1e-6 * plain);
}

}  // namespace
}  // namespace takt
