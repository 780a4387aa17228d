// A mode driven by motor torque (inertia_ratio > 0) against a two-inertia axis written here in its
// own coordinates: the motor's and the arm's angles, a spring and a damper between them, the
// velocity loop's torque on the motor, integrated by classical Runge–Kutta at many substeps a tick.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "takt/profile/time_optimal.hpp"
#include "takt/sim/settling_model.hpp"
#include "takt/sim/simulation.hpp"

namespace takt {
namespace {

constexpr int kSubsteps = 100;  // Runge–Kutta steps per servo tick

RobotModel two_inertia_robot(double inertia_ratio) {
  RobotModel r;
  r.rate = 1000.0;
  r.sensor_noise = 0.0;
  r.settling.repeats = 1;
  r.settling.window = 3.0;
  r.wafer.reset();
  r.servo.position_gain = 40.0;
  r.servo.motor_time_constant = 0.006;
  r.servo.velocity_feedforward = 0.5;
  r.modes = {ArmMode{.frequency = 9.0, .damping = 0.03, .gain = 0.004, .inertia_ratio = inertia_ratio}};
  return r;
}

Profile move() {
  return Profile(ProfileKind::kTimeOptimal, time_optimal_profile(400.0, {.velocity = 900.0,
                                                                         .acceleration = 3000.0,
                                                                         .deceleration = 3000.0,
                                                                         .jerk = 60000.0,
                                                                         .decel_jerk = 60000.0}));
}

std::vector<State> sampled(const Profile& profile, const RobotModel& robot) {
  std::vector<State> out;
  const auto steps = simulation_steps(profile.duration(), robot);
  for (long long k = 0; k <= steps; ++k) out.push_back(profile.at(double(k) / robot.rate));
  return out;
}

// Motor of unit inertia, the arm μ of it on a spring k = J_arm·ω² with damper c = J_arm·2ζω (ω, ζ:
// the arm's mode with the motor held); the loop's torque (J_motor + J_arm)·(v_c − ω_motor)/τm with v_c
// held over a tick. The laser reads ω²·g·(θ_arm − θ_motor).
ResponseTrace two_inertia_response(std::span<const State> command, const RobotModel& robot) {
  const ArmMode& mode = robot.modes[0];
  const double w = 2.0 * std::numbers::pi * mode.frequency;
  const double motor = 1.0, arm = mode.inertia_ratio;
  const double spring = arm * w * w, damper = arm * 2.0 * mode.damping * w;
  const double tau = robot.servo.motor_time_constant, h = 1.0 / robot.rate / kSubsteps;
  using Angles = std::array<double, 4>;  // θ_motor, ω_motor, θ_arm, ω_arm
  Angles s{};
  ResponseTrace out;
  for (const State& c : command) {
    out.encoder.push_back(s[0]);
    out.tip.push_back(w * w * mode.gain * (s[2] - s[0]));
    const double v_c =
        robot.servo.position_gain * (c.position - s[0]) + robot.servo.velocity_feedforward * c.velocity;
    const auto rate = [&](const Angles& x) {
      const double torque = (motor + arm) * (v_c - x[1]) / tau;
      const double twist = spring * (x[2] - x[0]) + damper * (x[3] - x[1]);
      return Angles{x[1], (torque + twist) / motor, x[3], -twist / arm};
    };
    const auto along = [](const Angles& x, const Angles& d, double t) {
      return Angles{x[0] + t * d[0], x[1] + t * d[1], x[2] + t * d[2], x[3] + t * d[3]};
    };
    for (int i = 0; i < kSubsteps; ++i) {
      const Angles k1 = rate(s), k2 = rate(along(s, k1, h / 2)), k3 = rate(along(s, k2, h / 2)),
                   k4 = rate(along(s, k3, h));
      for (int j = 0; j < 4; ++j)
        s[size_t(j)] += h / 6.0 * (k1[size_t(j)] + 2 * k2[size_t(j)] + 2 * k3[size_t(j)] + k4[size_t(j)]);
    }
  }
  return out;
}

double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}

// The same, as a share of b's largest magnitude.
double relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double peak = 0.0;
  for (double v : b) peak = std::max(peak, std::abs(v));
  return largest_difference(a, b) / peak;
}

TEST(TorqueDrivenMode, IsATwoInertiaAxis) {
  for (double ratio : {0.3, 1.0, 4.0}) {
    SCOPED_TRACE(ratio);
    const RobotModel robot = two_inertia_robot(ratio);
    const std::vector<State> command = sampled(move(), robot);
    const ResponseTrace takt = trace_response(command, robot);
    const ResponseTrace physics = two_inertia_response(command, robot);
    // Runge–Kutta's own error at these steps is near 1e-8 of the signal.
    EXPECT_LT(relative_difference(takt.encoder, physics.encoder), 1e-10);
    EXPECT_LT(relative_difference(takt.tip, physics.tip), 3e-8);
    // The arm's reaction is there to see on the encoder: the stiff transmission's differs by far more.
    const ResponseTrace stiff = trace_response(command, two_inertia_robot(0.0));
    EXPECT_GT(largest_difference(takt.encoder, stiff.encoder), 1e-3);
  }
}

TEST(TorqueDrivenMode, TheSettlingModelAgreesWithTheSimulation) {
  for (double ratio : {0.5, 2.0}) {
    RobotModel robot = two_inertia_robot(ratio);
    robot.rate = 10000.0;  // the settling model's loop is continuous, the simulation's sampled
    const SettlingPrediction p = SettlingModel(robot).predict(move());
    const SimulationResult s = simulate(move(), robot);
    ASSERT_TRUE(p.settling_time && s.settling_time) << ratio;
    EXPECT_NEAR(*p.settling_time, *s.settling_time, 2e-3) << ratio;
    EXPECT_GE(p.residual_amplitude, 0.99 * s.residual_peak - 1e-5) << ratio;
  }
}

TEST(TorqueDrivenMode, AnIdealServoHoldsTheAxisSoTheRatioDoesNotMatter) {
  RobotModel coupled = two_inertia_robot(2.0), stiff = two_inertia_robot(0.0);
  coupled.servo.kind = stiff.servo.kind = ServoModel::Kind::kIdeal;
  const SimulationResult a = simulate(move(), coupled, true), b = simulate(move(), stiff, true);
  ASSERT_EQ(a.timeseries.size(), b.timeseries.size());
  for (std::size_t k = 0; k < a.timeseries.size(); ++k) EXPECT_EQ(a.timeseries[k].tip, b.timeseries[k].tip);
}

}  // namespace
}  // namespace takt
