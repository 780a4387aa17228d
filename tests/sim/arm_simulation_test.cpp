#include "takt/sim/arm_simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "takt/kinematics/arm_kinematics.hpp"
#include "takt/profile/synchronization.hpp"
#include "takt/sim/simulation.hpp"

namespace takt {
namespace {

// A radial path of one time-optimal segment.
Path radial_path(const Profile& p, double from) {
  PathSpec spec;
  spec.start[Axis::kR] = from;
  spec.axes[Axis::kR].push_back({from + p.distance(), 0.0, p, std::nullopt});
  return Path(spec);
}

RobotModel quiet_robot(ServoModel::Kind kind) {
  RobotModel robot = default_robot();
  robot.servo.kind = kind;
  robot.sensor_noise = 0.0;  // noise-free: the arm's settling is
  robot.settling.repeats = 1;
  robot.settling.window = 3.0;  // long enough to settle
  return robot;
}

// θ and z still, one mode of constant frequency: the arm run is the one-axis simulation.
void expect_same_as_one_axis(ServoModel::Kind kind) {
  const Profile p =
      limit_driven_profile(ProfileKind::kTimeOptimal, 300.0, {800.0, 3000.0, 3000.0, 30000.0, 30000.0});
  const RobotModel robot = quiet_robot(kind);
  const SimulationResult one = simulate(p, robot, true);
  const Path path = radial_path(p, 300.0);
  const ArmDynamics arm(arm_of(robot, Direction::kRadial), robot.rate, FrequencyModel::kPerStep, 300.0,
                        600.0);
  const ArmRun run = simulate_arm(path, arm, p.duration(), true);
  ASSERT_EQ(run.timeseries.size(), one.timeseries.size());
  double largest = 0.0;
  for (const auto& s : one.timeseries) largest = std::max(largest, std::abs(s.tip));
  ASSERT_GT(largest, 0.01);
  for (std::size_t k = 0; k < one.timeseries.size(); ++k) {
    ASSERT_NEAR(run.timeseries[k].deflection[0], one.timeseries[k].tip, 1e-9 * largest) << k;
    ASSERT_NEAR(run.timeseries[k].actual[Axis::kR] - 300.0, one.timeseries[k].encoder, 1e-9) << k;
  }
  ASSERT_TRUE(one.settling_time && run.settling_time);
  EXPECT_NEAR(*run.settling_time, *one.settling_time, 1e-12);
  EXPECT_NEAR(run.residual_magnitude, one.residual_peak, 1e-9 * largest);
}

TEST(ArmSimulation, RadialMoveOnAConstantModeIsTheOneAxisSimulationThroughAPServo) {
  expect_same_as_one_axis(ServoModel::Kind::kProportional);
}

TEST(ArmSimulation, RadialMoveOnAConstantModeIsTheOneAxisSimulationOnAnIdealServo) {
  expect_same_as_one_axis(ServoModel::Kind::kIdeal);
}

// A steady turn at constant r: the tip of a radial mode driven by a_r settles at −gain·(−rω²).
TEST(ArmSimulation, SteadyTurnDeflectsTheRadialModeByItsCentripetalAcceleration) {
  const double r = 400.0, speed = 0.5;  // [mm], [rad/s]
  // θ accelerates to a cruise lasting many mode periods; during the cruise only the centripetal term acts.
  const Profile p = limit_driven_profile(ProfileKind::kTimeOptimal, 6.0, {speed, 20.0, 20.0, 400.0, 400.0});
  PathSpec spec;
  spec.start[Axis::kR] = r;
  spec.axes[Axis::kTheta].push_back({6.0, 0.0, p, std::nullopt});
  ArmModel arm;
  arm.servo.kind = ServoModel::Kind::kIdeal;
  arm.modes = {{Direction::kRadial, Direction::kRadial, FrequencyCurve{{{0.0, 12.0}}}, 0.2, 0.004}};
  const ArmDynamics dynamics(arm, 10000.0, FrequencyModel::kPerStep, r, r);
  const ArmRun run = simulate_arm(Path(spec), dynamics, p.duration(), true);
  const double cruise_middle = p.duration() / 2.0;
  const auto k = std::size_t(std::round(cruise_middle * 10000.0));
  EXPECT_NEAR(run.timeseries[k].deflection[0], -0.004 * (-r * speed * speed), 1e-6);
}

// A window whose last tick falls where the ringing mode crosses zero: inside the band there, yet the
// arm has not settled; the run says so (the tick after leaves the band).
TEST(ArmSimulation, AWindowEndingAtAZeroCrossingOfTheRingingIsNotSettled) {
  const Profile p =
      limit_driven_profile(ProfileKind::kTimeOptimal, 300.0, {800.0, 3000.0, 3000.0, 30000.0, 30000.0});
  ArmModel arm;
  arm.rate = 2000.0;
  arm.servo.kind = ServoModel::Kind::kIdeal;
  arm.modes = {{Direction::kRadial, Direction::kRadial, FrequencyCurve{{{0.0, 12.0}}}, 0.005, 0.004}};
  arm.settling.window = 3.0;
  const Path path = radial_path(p, 300.0);
  const auto dynamics = [&] { return ArmDynamics(arm, arm.rate, FrequencyModel::kPerStep, 300.0, 600.0); };
  const ArmRun ringing = simulate_arm(path, dynamics(), p.duration(), true);
  // The residual halves in ln 2 / ζω ≈ 1.8 s: a band of half of it is reached well inside 3 s.
  arm.settling.band = 0.5 * ringing.residual_magnitude;
  const ArmRun settled = simulate_arm(path, dynamics(), p.duration(), true);
  ASSERT_TRUE(settled.settling_time);
  EXPECT_GT(*settled.settling_time, 1.0);
  // A tick half a second after the travel where |deflection| is well inside the band, between two
  // swings outside it.
  std::size_t k = std::size_t(std::ceil((p.duration() + 0.5) * arm.rate));
  while (settled.timeseries[k].deflection_magnitude > 0.25 * arm.settling.band) ++k;
  arm.settling.window = (double(k) - 0.1) / arm.rate - p.duration();
  const ArmRun cut = simulate_arm(path, dynamics(), p.duration(), true);
  ASSERT_EQ(cut.timeseries.size(), k + 1);
  EXPECT_LT(cut.timeseries.back().deflection_magnitude, arm.settling.band);
  EXPECT_FALSE(cut.settling_time);
}

// The per-step and the tabulated models agree closely on a mode whose frequency varies with r.
TEST(ArmSimulation, TabulatedFrequenciesFollowThePerStepModel) {
  const Profile p =
      limit_driven_profile(ProfileKind::kTimeOptimal, 400.0, {800.0, 3000.0, 3000.0, 30000.0, 30000.0});
  ArmModel arm;
  arm.modes = {{Direction::kVertical, Direction::kRadial, FrequencyCurve{{{250.0, 19.0}, {660.0, 12.1}}},
                0.02, 0.0041}};
  const Path path = radial_path(p, 250.0);
  const ArmRun exact =
      simulate_arm(path, ArmDynamics(arm, 10000.0, FrequencyModel::kPerStep, 250.0, 650.0), p.duration());
  const ArmRun fast =
      simulate_arm(path, ArmDynamics(arm, 10000.0, FrequencyModel::kTabulated, 250.0, 650.0), p.duration());
  EXPECT_NEAR(fast.residual_magnitude, exact.residual_magnitude, 0.02 * exact.residual_magnitude);
  // A mode of constant frequency at the target's extension leaves a different residual: the
  // frequency's change over the stroke matters.
  ArmModel frozen = arm;
  frozen.modes[0].frequency = FrequencyCurve{{{0.0, 19.0}}};
  const ArmRun held =
      simulate_arm(path, ArmDynamics(frozen, 10000.0, FrequencyModel::kPerStep, 250.0, 650.0), p.duration());
  EXPECT_GT(std::abs(held.residual_magnitude - exact.residual_magnitude), 0.05 * exact.residual_magnitude);
}

// On a frog-leg both motors follow their commands through the same servo: a turn at fixed r moves
// them alike, so the fold (and r) never lags and θ lags as a polar θ axis would; an extension moves
// them opposite, so θ never moves.
TEST(ArmSimulation, AFrogLegsServosFollowItsMotors) {
  ArmModel arm;
  arm.rate = 5000.0;
  arm.modes = {{Direction::kTangential, Direction::kTangential, FrequencyCurve{{{0.0, 15.0}}}, 0.03, 0.0015}};
  const Kinematics frog(KinematicsKind::kFrogLeg,
                        {.upper_arm = 320.0, .forearm = 320.0, .hand = 100.0, .fold_limit = 0.1});
  const auto run = [&](const Path& path, const Kinematics& k) {
    return simulate_arm(path, ArmDynamics(arm, arm.rate, FrequencyModel::kPerStep, 250.0, 650.0, k),
                        path.duration());
  };
  PathSpec turn;
  turn.start = {{400.0, 0.0, 0.0}};
  turn.axes[Axis::kTheta].push_back(
      {1.2, 0.0, limit_driven_profile(ProfileKind::kTimeOptimal, 1.2, {2.0, 12.0, 12.0, 200.0, 200.0}), {}});
  const ArmRun polar_turn = run(Path(turn), Kinematics());
  const ArmRun frog_turn = run(Path(turn), frog);
  EXPECT_LT(frog_turn.max_tracking_error[Axis::kR], 1e-9);
  EXPECT_GT(polar_turn.max_tracking_error[Axis::kTheta], 1e-3);
  EXPECT_NEAR(frog_turn.max_tracking_error[Axis::kTheta], polar_turn.max_tracking_error[Axis::kTheta], 1e-9);
  EXPECT_NEAR(frog_turn.residual_magnitude, polar_turn.residual_magnitude,
              0.01 * polar_turn.residual_magnitude);
  const Profile p =
      limit_driven_profile(ProfileKind::kTimeOptimal, 300.0, {800.0, 3000.0, 3000.0, 30000.0, 30000.0});
  const ArmRun polar_extend = run(radial_path(p, 300.0), Kinematics());
  const ArmRun frog_extend = run(radial_path(p, 300.0), frog);
  EXPECT_LT(frog_extend.max_tracking_error[Axis::kTheta], 1e-12);
  // r lags through the linkage: not as the r axis would, but near it.
  const double r_lag = polar_extend.max_tracking_error[Axis::kR];
  EXPECT_GT(std::abs(frog_extend.max_tracking_error[Axis::kR] - r_lag), 1e-6 * r_lag);
  EXPECT_NEAR(frog_extend.max_tracking_error[Axis::kR], r_lag, 0.1 * r_lag);
}

TEST(ArmModel, FrequencyCurveIsLinearBetweenPointsAndHeldOutside) {
  const FrequencyCurve f{{{250.0, 19.0}, {660.0, 12.1}}};
  EXPECT_DOUBLE_EQ(f.at(100.0), 19.0);
  EXPECT_DOUBLE_EQ(f.at(700.0), 12.1);
  EXPECT_NEAR(f.at(455.0), (19.0 + 12.1) / 2.0, 1e-12);
}

}  // namespace
}  // namespace takt
