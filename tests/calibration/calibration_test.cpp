// The calibration against synthetic logs of a known robot: the simulator's own runs of it, with
// Gaussian sensor noise added here.
#include "takt/calibration/calibration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "takt/error.hpp"
#include "takt/profile/time_optimal.hpp"
#include "takt/sim/settling_model.hpp"
#include "takt/sim/simulation.hpp"

namespace takt {
namespace {

constexpr double kLaserNoise = 0.002;    // [mm]
constexpr double kEncoderNoise = 0.001;  // [mm]

const std::vector<std::string> kFiveParameters = {"servo.position_gain", "servo.motor_time_constant",
                                                  "mode.frequency", "mode.damping", "mode.gain"};

// The robot the logs come from: every fitted number away from the built-in robot's.
RobotModel true_robot() {
  RobotModel r;
  r.rate = 1000.0;
  r.settling.window = 1.0;
  r.servo.position_gain = 45.0;
  r.servo.motor_time_constant = 0.008;
  r.modes = {ArmMode{.frequency = 10.5, .damping = 0.035, .gain = 0.0052}};
  return r;
}

// Where the fit starts: the built-in robot's numbers at the logs' rate.
RobotModel starting_robot() {
  RobotModel r;
  r.rate = 1000.0;
  r.settling.window = 1.0;
  return r;
}

Profile move(double distance, double acceleration) {
  return Profile(ProfileKind::kTimeOptimal,
                 time_optimal_profile(distance, {.velocity = 800.0,
                                                 .acceleration = acceleration,
                                                 .deceleration = acceleration,
                                                 .jerk = 30.0 * acceleration,
                                                 .decel_jerk = 30.0 * acceleration}));
}

const std::vector<Profile>& moves() {
  static const std::vector<Profile> m = {move(300.0, 3000.0), move(680.0, 1700.0), move(150.0, 5000.0),
                                         move(500.0, 2500.0)};
  return m;
}

// A logged run of `profile` on `robot`: simulate()'s encoder and tip with noise of the given seed.
struct LogNoise {
  double encoder = kEncoderNoise;  // [mm]
  double laser = kLaserNoise;      // [mm]
};

CalibrationRun logged_run(const Profile& profile, const RobotModel& robot, unsigned seed, bool laser = true,
                          LogNoise noise = {}) {
  const SimulationResult sim = simulate(profile, robot, true);
  std::mt19937_64 engine(seed);
  std::normal_distribution<double> normal;
  CalibrationRun run;
  run.name = "synthetic";
  run.profile = profile;
  run.end_of_move = profile.duration();
  for (const SimulationSample& s : sim.timeseries) {
    run.command.push_back(profile.at(s.t));
    run.encoder.push_back(s.encoder + noise.encoder * normal(engine));
    if (laser) run.laser.push_back(s.tip + noise.laser * normal(engine));
  }
  return run;
}

CalibrationData logs(std::size_t runs, unsigned seed, bool laser = true) {
  CalibrationData data;
  for (std::size_t i = 0; i < runs; ++i) {
    data.runs.push_back(logged_run(moves()[i], true_robot(), seed * 101 + unsigned(i), laser));
  }
  return data;
}

std::vector<RobotParameter> parameters(const std::vector<std::string>& names, const RobotModel& robot) {
  std::vector<RobotParameter> out;
  for (const auto& n : names) out.emplace_back(n, robot);
  return out;
}

double truth(const std::string& name) {
  return RobotParameter(name, true_robot()).get(true_robot());
}

TEST(Calibration, RecoversAKnownRobotFromNoisyLogs) {
  const RobotModel start = starting_robot();
  const CalibrationResult fit = calibrate(start, parameters(kFiveParameters, start), logs(2, 1));
  EXPECT_TRUE(fit.converged);
  EXPECT_TRUE(fit.identifiable);
  for (const FittedParameter& p : fit.parameters) {
    SCOPED_TRACE(p.name);
    ASSERT_TRUE(p.std_error);
    EXPECT_NEAR(p.value, truth(p.name), 0.02 * truth(p.name));
    EXPECT_NEAR(p.value, truth(p.name), 5.0 * *p.std_error);
  }
  // The noise estimates are the added noise's rms.
  ASSERT_TRUE(fit.noise.laser && fit.noise.encoder);
  EXPECT_NEAR(*fit.noise.laser, kLaserNoise, 0.05 * kLaserNoise);
  EXPECT_NEAR(*fit.noise.encoder, kEncoderNoise, 0.05 * kEncoderNoise);
  EXPECT_EQ(fit.robot.sensor_noise, *fit.noise.laser);
  EXPECT_FALSE(fit.noise.accelerometer);
  ASSERT_EQ(fit.runs.size(), 2u);
  EXPECT_GT(*fit.runs[0].laser_r2, 0.99);
}

TEST(Calibration, IntervalsCoverTheTruthAtTheirLevel) {
  const RobotModel start = starting_robot();
  const auto free = parameters(kFiveParameters, start);
  constexpr int kSeeds = 40;
  std::vector<int> covered(free.size(), 0);
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const CalibrationResult fit = calibrate(start, free, logs(2, unsigned(seed) + 1000), {.starts = 2});
    for (std::size_t i = 0; i < free.size(); ++i) {
      const auto& ci = fit.parameters[i].ci95;
      ASSERT_TRUE(ci);
      const double t = truth(free[i].name());
      covered[i] += ci->first <= t && t <= ci->second;
    }
  }
  for (std::size_t i = 0; i < free.size(); ++i) {
    SCOPED_TRACE(free[i].name());
    EXPECT_GE(covered[i], int(std::ceil(0.85 * kSeeds)));
  }
}

TEST(Calibration, IntervalsShrinkAsRunsAreAdded) {
  const RobotModel start = starting_robot();
  const auto free = parameters(kFiveParameters, start);
  const CalibrationResult one = calibrate(start, free, logs(1, 7), {.starts = 2});
  const CalibrationResult four = calibrate(start, free, logs(4, 7), {.starts = 2});
  for (std::size_t i = 0; i < free.size(); ++i) {
    SCOPED_TRACE(free[i].name());
    EXPECT_LT(*four.parameters[i].std_error, 0.8 * *one.parameters[i].std_error);
  }
}

TEST(Calibration, ANearlyNoiseFreeEncoderBesideANoisyLaserLeavesEveryParameterIdentifiable) {
  // The encoder's weight outweighs the laser's by orders of magnitude: JᵀJ's eigenvalues spread
  // with the weights, not with how well the data pin each parameter down.
  constexpr LogNoise kQuietEncoderNoisyLaser{.encoder = 0.0, .laser = 0.01};
  CalibrationData data;
  for (std::size_t i = 0; i < 3; ++i)
    data.runs.push_back(
        logged_run(moves()[i], true_robot(), 11 + unsigned(i), true, kQuietEncoderNoisyLaser));
  const RobotModel start = starting_robot();
  const CalibrationResult fit = calibrate(start, parameters(kFiveParameters, start), data, {.starts = 2});
  EXPECT_TRUE(fit.identifiable);
  EXPECT_TRUE(fit.unidentifiable_parameters.empty());
  for (const FittedParameter& p : fit.parameters) {
    SCOPED_TRACE(p.name);
    EXPECT_TRUE(p.identifiable);
    ASSERT_TRUE(p.std_error && p.ci95);
    EXPECT_NEAR(p.value, truth(p.name), 0.02 * truth(p.name));
    EXPECT_NEAR(p.value, truth(p.name), 5.0 * *p.std_error);
    EXPECT_LT(*p.std_error, 0.05 * std::abs(p.value));
  }
}

TEST(Calibration, ModeWithoutALaserIsUnidentifiable) {
  const RobotModel start = starting_robot();
  const CalibrationResult fit =
      calibrate(start, parameters(kFiveParameters, start), logs(2, 3, false), {.starts = 2});
  EXPECT_FALSE(fit.identifiable);
  EXPECT_EQ(fit.unidentifiable_parameters,
            (std::vector<std::string>{"mode.frequency", "mode.damping", "mode.gain"}));
  EXPECT_FALSE(fit.noise.laser);
  // The servo is still fitted from the encoder, with intervals.
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(fit.parameters[i].std_error);
    EXPECT_NEAR(fit.parameters[i].value, truth(fit.parameters[i].name), 0.02 * truth(fit.parameters[i].name));
  }
}

TEST(Calibration, AnAccelerometerAloneFitsTheMode) {
  // The tip's acceleration by its own second differences of simulate()'s tip, 50 mm/s² rms noise;
  // the encoder and laser left out, the servo known.
  RobotModel start = starting_robot();
  start.servo = true_robot().servo;
  CalibrationData data;
  std::mt19937_64 engine(5);
  std::normal_distribution<double> normal;
  for (std::size_t i = 0; i < 2; ++i) {
    CalibrationRun run = logged_run(moves()[i], true_robot(), 40 + unsigned(i));
    const SimulationResult sim = simulate(moves()[i], true_robot(), true);
    const double rate = true_robot().rate;
    run.accelerometer.assign(sim.timeseries.size(), 0.0);
    for (std::size_t k = 1; k + 1 < sim.timeseries.size(); ++k) {
      const double z2 = sim.timeseries[k + 1].tip - 2.0 * sim.timeseries[k].tip + sim.timeseries[k - 1].tip;
      run.accelerometer[k] = z2 * rate * rate + 50.0 * normal(engine);
    }
    run.accelerometer.front() = run.accelerometer[1];
    run.accelerometer.back() = run.accelerometer[run.accelerometer.size() - 2];
    run.encoder.clear();
    run.laser.clear();
    data.runs.push_back(run);
  }
  const CalibrationResult fit = calibrate(
      start, parameters({"mode.frequency", "mode.damping", "mode.gain"}, start), data, {.starts = 2});
  EXPECT_TRUE(fit.identifiable);
  for (const FittedParameter& p : fit.parameters) {
    SCOPED_TRACE(p.name);
    EXPECT_NEAR(p.value, truth(p.name), 5.0 * *p.std_error);
  }
  ASSERT_TRUE(fit.noise.accelerometer);
  EXPECT_NEAR(*fit.noise.accelerometer, 50.0, 5.0);
  EXPECT_FALSE(fit.noise.laser);
}

// The true robot with its mode behind a compliant transmission (docs/robot-model.md).
RobotModel torque_driven_robot() {
  RobotModel r = true_robot();
  r.modes[0].inertia_ratio = 1.5;
  return r;
}

CalibrationData torque_driven_logs(bool laser) {
  CalibrationData data;
  for (std::size_t i = 0; i < 2; ++i)
    data.runs.push_back(logged_run(moves()[i], torque_driven_robot(), 60 + unsigned(i), laser));
  return data;
}

TEST(Calibration, RecoversAModeDrivenByMotorTorque) {
  const RobotModel start = starting_robot();  // a stiff transmission, μ = 0
  std::vector<std::string> names = kFiveParameters;
  names.push_back("mode.inertia_ratio");
  const CalibrationResult fit = calibrate(start, parameters(names, start), torque_driven_logs(true));
  EXPECT_TRUE(fit.identifiable);
  for (const FittedParameter& p : fit.parameters) {
    SCOPED_TRACE(p.name);
    const double t = RobotParameter(p.name, torque_driven_robot()).get(torque_driven_robot());
    ASSERT_TRUE(p.std_error);
    EXPECT_NEAR(p.value, t, 0.03 * t);
    EXPECT_NEAR(p.value, t, 5.0 * *p.std_error);
  }
}

TEST(Calibration, TheEncoderAloneSeesAModeThatLoadsTheMotor) {
  // Without a laser, a mode behind a stiff transmission is invisible (above); one that loads the
  // motor shows its frequency, damping and inertia ratio on the encoder. Its tip gain stays unseen.
  RobotModel start = starting_robot();
  start.servo = true_robot().servo;
  start.modes[0].inertia_ratio = 1.0;
  const CalibrationResult fit =
      calibrate(start, parameters({"mode.frequency", "mode.damping", "mode.inertia_ratio"}, start),
                torque_driven_logs(false), {.starts = 2});
  EXPECT_TRUE(fit.identifiable);
  for (const FittedParameter& p : fit.parameters) {
    SCOPED_TRACE(p.name);
    const double t = RobotParameter(p.name, torque_driven_robot()).get(torque_driven_robot());
    EXPECT_NEAR(p.value, t, 5.0 * *p.std_error);
  }
  const CalibrationResult gain =
      calibrate(start, parameters({"mode.gain"}, start), torque_driven_logs(false));
  EXPECT_FALSE(gain.identifiable);
}

TEST(Calibration, GainAndDampingFromOneSettlingTimeAreUnidentifiable) {
  const RobotModel start = starting_robot();
  CalibrationRun run;
  run.name = "settling";
  run.profile = moves()[0];
  run.end_of_move = moves()[0].duration();
  run.settling_time = 0.30;
  run.settling_time_std = 0.01;
  const CalibrationResult fit =
      calibrate(start, parameters({"mode.damping", "mode.gain"}, start), {{run}, {}}, {.starts = 2});
  EXPECT_FALSE(fit.identifiable);
  EXPECT_EQ(fit.unidentifiable_parameters, (std::vector<std::string>{"mode.damping", "mode.gain"}));
  // The one settling time is met.
  ASSERT_TRUE(fit.runs[0].predicted_settling);
  EXPECT_NEAR(*fit.runs[0].predicted_settling, 0.30, 0.05);
}

TEST(Calibration, SettlingTimesAloneFitAGain) {
  // Settling times of the true robot (the settling model's): the gain is fitted from them within
  // the envelope surrogate's bias, under a period of the mode.
  RobotModel truth_robot = true_robot();
  truth_robot.settling.window = 3.0;
  RobotModel start = truth_robot;
  start.modes[0].gain = 0.003;
  CalibrationData data;
  for (const Profile& p : moves()) {
    const auto settling = SettlingModel(truth_robot).predict(p).settling_time;
    ASSERT_TRUE(settling);
    CalibrationRun run;
    run.name = "settling";
    run.profile = p;
    run.end_of_move = p.duration();
    run.settling_time = *settling;
    run.settling_time_std = 0.01;
    data.runs.push_back(run);
  }
  const CalibrationResult fit = calibrate(start, parameters({"mode.gain"}, start), data, {.starts = 2});
  EXPECT_TRUE(fit.identifiable);
  EXPECT_NEAR(fit.parameters[0].value, 0.0052, 0.25 * 0.0052);
  for (const RunFit& r : fit.runs) EXPECT_NEAR(*r.predicted_settling, *r.measured_settling, 1.0 / 10.5);
}

TEST(Calibration, ImpactTestsPinTheModesFrequencyAndDamping) {
  // Free decays of the true mode at 2 kHz with noise; the mode's frequency and damping alone.
  const RobotModel start = starting_robot();
  const double w = 2.0 * std::numbers::pi * 10.5, zeta = 0.035, wd = w * std::sqrt(1 - zeta * zeta);
  CalibrationData data;
  for (unsigned i = 0; i < 3; ++i) {
    std::mt19937_64 engine(i + 11);
    std::normal_distribution<double> normal;
    ImpactTest test{"impact", {}};
    for (int k = 0; k < 4000; ++k) {
      const double t = k / 2000.0;
      test.record.t.push_back(t);
      const double decay =
          t < 0.1 ? 0.0 : 0.4 * std::exp(-zeta * w * (t - 0.1)) * std::sin(wd * (t - 0.1) + 1.2);
      test.record.z.push_back(decay + 0.002 * normal(engine));
    }
    data.impacts.push_back(test);
  }
  const CalibrationResult fit =
      calibrate(start, parameters({"mode.frequency", "mode.damping"}, start), data, {.starts = 2});
  EXPECT_TRUE(fit.identifiable);
  EXPECT_NEAR(fit.parameters[0].value, 10.5, 4.0 * *fit.parameters[0].std_error);
  EXPECT_NEAR(fit.parameters[1].value, 0.035, 4.0 * *fit.parameters[1].std_error);
  EXPECT_LT(*fit.parameters[0].std_error, 0.01);
  ASSERT_TRUE(fit.noise.impact);
  EXPECT_NEAR(*fit.noise.impact, 0.002, 0.0002);
}

TEST(Calibration, SameResultWhateverTheThreads) {
  const RobotModel start = starting_robot();
  const auto free = parameters(kFiveParameters, start);
  const CalibrationData data = logs(2, 5);
  const CalibrationResult a = calibrate(start, free, data, {.starts = 4, .seed = 3, .threads = 1});
  const CalibrationResult b = calibrate(start, free, data, {.starts = 4, .seed = 3, .threads = 2});
  ASSERT_EQ(a.parameters.size(), b.parameters.size());
  for (std::size_t i = 0; i < a.parameters.size(); ++i) {
    EXPECT_EQ(a.parameters[i].value, b.parameters[i].value);
    EXPECT_EQ(a.parameters[i].std_error, b.parameters[i].std_error);
  }
  EXPECT_EQ(a.start_costs, b.start_costs);
  EXPECT_EQ(a.cost, b.cost);
}

TEST(Calibration, RefusesParametersItCannotFit) {
  const RobotModel robot = starting_robot();
  EXPECT_THROW(RobotParameter("servo.kp", robot), InputError);
  EXPECT_THROW(RobotParameter("mode[2].frequency", robot), InputError);
  EXPECT_THROW(RobotParameter("mode[0].gain", robot), InputError);
  EXPECT_THROW(RobotParameter("sensor.noise", robot), InputError);
  EXPECT_EQ(RobotParameter("mode[1].damping", robot).get(robot), robot.modes[0].damping);
  RobotModel ideal = robot;
  ideal.servo.kind = ServoModel::Kind::kIdeal;
  EXPECT_THROW(RobotParameter("servo.position_gain", ideal), InputError);
  const auto twice = parameters({"mode.gain", "mode[1].gain"}, robot);
  EXPECT_THROW((void)calibrate(robot, twice, logs(1, 1)), InputError);
}

// docs/calibration.md's valid ranges, which the fit keeps: a position gain in (0, rate], a motor lag
// from one servo tick to 1 s, 0 ≤ ζ < 1, a mode below half the rate, a feed-forward in [0, 1].
TEST(Calibration, EachParameterKeepsItsDocumentedRange) {
  const RobotModel robot = starting_robot();
  const auto range = [&](const char* name) {
    const RobotParameter p(name, robot);
    return std::pair{p.lower(robot), p.upper(robot)};
  };
  const auto [gain_lo, gain_hi] = range("servo.position_gain");
  EXPECT_GT(gain_lo, 0.0);
  EXPECT_EQ(gain_hi, robot.rate);
  EXPECT_EQ(range("servo.motor_time_constant"), std::pair(1.0 / robot.rate, 1.0));
  EXPECT_EQ(range("servo.velocity_feedforward"), std::pair(0.0, 1.0));
  const auto [damping_lo, damping_hi] = range("mode.damping");
  EXPECT_EQ(damping_lo, 0.0);
  EXPECT_LT(damping_hi, 1.0);
  EXPECT_LT(range("mode.frequency").second, 0.5 * robot.rate);
}

}  // namespace
}  // namespace takt
