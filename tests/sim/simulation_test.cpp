#include "takt/sim/simulation.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/input_error.hpp"
#include "takt/error.hpp"
#include "takt/physics/slip.hpp"
#include "takt/profile/bezier_profile.hpp"
#include "takt/profile/trapezoid.hpp"
#include "takt/spec/robot_file.hpp"

namespace takt {
namespace {

using std::numbers::pi;

// Closed-form response of z″ + 2ζω z′ + ω² z = −ω² g a0 from rest to a step a0 at t = 0.
double step_response(const ArmMode& m, double a0, double t) {
  const double w = 2 * pi * m.frequency, z = m.damping, wd = w * std::sqrt(1 - z * z);
  return -m.gain * a0 *
         (1 - std::exp(-z * w * t) * (std::cos(wd * t) + z / std::sqrt(1 - z * z) * std::sin(wd * t)));
}

TEST(ModeChain, StepAndPulseMatchTheClosedForm) {
  const ArmMode mode{12.1, 0.05, 0.004};
  const double dt = 1e-4, a0 = 1500.0, width = 0.123;
  ModeChain chain({mode}, dt);
  for (int k = 1; k <= 8000; ++k) {
    const double t_start = (k - 1) * dt;
    const double z = chain.step(t_start < width - 1e-12 ? a0 : 0.0, 0.0);
    const double t = k * dt;
    // A pulse is a step up at 0 and a step down at its width (width is a whole number of steps).
    const double expected =
        step_response(mode, a0, t) - (t > width + 1e-12 ? step_response(mode, a0, t - width) : 0.0);
    ASSERT_NEAR(z, expected, 1e-9 * mode.gain * a0) << "t = " << t;
  }
}

TEST(ModeChain, LinearAccelerationIsIntegratedExactly) {
  // a(t) = j·t from rest: the particular solution is −g·j·(t − 2ζ/ω) plus the decaying homogeneous
  // part; compare against a far finer chain of the same input instead of a second closed form.
  const ArmMode mode{12.1, 0.02, 0.004};
  ModeChain coarse({mode}, 1e-3), fine({mode}, 1e-5);
  const double j = 5000.0;
  double z_fine = 0.0;
  for (int k = 0; k < 300; ++k) {
    const double z = coarse.step(j * k * 1e-3, j);
    for (int i = 0; i < 100; ++i) z_fine = fine.step(j * (k * 1e-3 + i * 1e-5), j);
    ASSERT_NEAR(z, z_fine, 1e-10 * std::abs(z_fine) + 1e-12);
  }
}

// The residual vibration of a profile on an ideal axis, by the convolution integral
// z(t) = −ω² g ∫ h(t − τ) a(τ) dτ with h(s) = e^{−ζωs} sin(ω_d s)/ω_d, by Simpson's rule.
double convolution_tip(const Profile& p, const ArmMode& m, double t) {
  const double w = 2 * pi * m.frequency, z = m.damping, wd = w * std::sqrt(1 - z * z);
  const int n = 200000;
  const double h = t / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double tau = i * h;
    const double f = std::exp(-z * w * (t - tau)) * std::sin(wd * (t - tau)) / wd * p.at(tau).acceleration;
    sum += (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2)) * f;
  }
  return -w * w * m.gain * sum * h / 3;
}

TEST(Simulation, IdealAxisResidualMatchesTheConvolutionIntegral) {
  RobotModel robot;
  robot.servo.kind = ServoModel::Kind::kIdeal;
  robot.sensor_noise = 0.0;
  robot.settling.repeats = 1;
  for (const Profile& p : {Profile(BezierProfile(680.0, 647.8219, {3, 1.0469, {0.4032}})),
                           Profile(BezierProfile(680.0, 748.9721, {5, 0.4554, {0.16, 0.24, 0.44}},
                                                 RampShape{3, 0.7890, {0.3972}}))}) {
    const SimulationResult r = simulate(p, robot, true);
    double peak = 0.0;
    for (const auto& s : r.timeseries) {
      if (s.t >= p.duration()) peak = std::max(peak, std::abs(s.tip));
    }
    EXPECT_NEAR(peak, r.residual_peak, 1e-12);
    for (const double after : {0.0, 0.05, 0.2}) {
      const auto k = static_cast<size_t>(std::ceil((p.duration() + after) * robot.rate));
      const double t = double(k) / robot.rate;
      EXPECT_NEAR(r.timeseries[k].tip, convolution_tip(p, robot.modes[0], t), 0.005 * r.residual_peak)
          << after;
    }
  }
}

TEST(Simulation, WaferSlipsOnlyAboveTheThresholdAndMoreForMore) {
  RobotModel robot;
  robot.servo.kind = ServoModel::Kind::kIdeal;
  robot.settling.repeats = 1;
  const Wafer wafer{
      .friction_coefficient = 0.21, .mass = 0.128, .tilt_accel_deg = 0.03711, .tilt_decel_deg = 0.07433};
  robot.wafer = wafer;
  const SlipLimits limits = tilt_slip_limits(wafer);
  auto slip_at = [&](double share) {
    const Profile p(ProfileKind::kTrapezoid, trapezoid_profile(680.0, {800.0, share * limits.acceleration,
                                                                       share * limits.deceleration, 0, 0}));
    return simulate(p, robot).wafer_slip;
  };
  EXPECT_EQ(slip_at(0.95), 0.0);
  const double small = slip_at(1.05), large = slip_at(1.3);
  EXPECT_GT(small, 0.0);
  EXPECT_GT(large, small);
}

TEST(RobotSpec, BadFilesNameTheKey) {
  using ::testing::HasSubstr;
  auto error_of = [](const std::string& text) {
    return test::input_error_of([&] { (void)parse_robot_spec(text, "robot.toml"); });
  };
  EXPECT_THAT(error_of("rate = 0\n"), HasSubstr("robot.toml: rate"));
  EXPECT_THAT(error_of("[[mode]]\nfrequency = 12\ndamping = -0.1\ngain = 0.001\n"),
              HasSubstr("mode[0].damping"));
  EXPECT_THAT(error_of("[settling]\nband = 0\n"), HasSubstr("settling.band"));
  EXPECT_THAT(error_of("[servo]\nkind = \"pid\"\n"), HasSubstr("servo.kind"));
  EXPECT_THAT(error_of("[sensor]\nnoise = 0.1\nbias = 2\n"), HasSubstr("unknown key 'sensor.bias'"));
  EXPECT_EQ(error_of("rate = 5000\n"), "");
}

}  // namespace
}  // namespace takt
