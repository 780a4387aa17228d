// Transfers on a frog-leg arm: every run keeps the motors (checked on the test's own closed form of
// the linkage), the references bound the design, and the polar equivalent and the time-optimal
// traversal of a path match what is derived here by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "support/test_cell.hpp"
#include "takt/cell/path_lower_bound.hpp"
#include "takt/cell/polar_equivalent.hpp"
#include "takt/cell/transfer_design.hpp"
#include "takt/profile/synchronization.hpp"

namespace takt {
namespace motor_limited_transfer_test {

using test::frog_leg_test_cell;
using test::kTestHand;
using test::kTestLink;
using test::kTestMotor;

// The frog-leg with equal links and no pin offset, by hand: β = acos((r − c)/2L), q = θ ± β.
double fold(double r) {
  return std::acos((r - kTestHand) / (2.0 * kTestLink));
}
// Frog-leg: q = θ ± β; SCARA: the shoulder at θ − β, the elbow at 2β.
std::array<double, 2> motors(double r, double theta, KinematicsKind kind) {
  if (kind == KinematicsKind::kScara) return {theta - fold(r), 2.0 * fold(r)};
  return {theta + fold(r), theta - fold(r)};
}

// The largest motor velocity and acceleration of a path, by central differences of the motors'
// angles on a fine grid.
std::array<double, 2> sampled_motor_peaks(const Path& path, KinematicsKind kind) {
  constexpr double h = 1e-4;
  const auto q = [&](double t) {
    const MoveState s = path.at(std::clamp(t, 0.0, path.duration()));
    return motors(s.axes[Axis::kR].position, s.axes[Axis::kTheta].position, kind);
  };
  std::array<double, 2> peak{};
  for (double t = h; t + h <= path.duration(); t += h) {
    const auto a = q(t - h), b = q(t), c = q(t + h);
    for (std::size_t m = 0; m < 2; ++m) {
      peak[0] = std::max(peak[0], std::abs(c[m] - a[m]) / (2.0 * h));
      peak[1] = std::max(peak[1], std::abs(c[m] - 2.0 * b[m] + a[m]) / (h * h));
    }
  }
  return peak;
}

void expect_motors_kept(const Path& path, const char* what, KinematicsKind kind = KinematicsKind::kFrogLeg) {
  const std::array<double, 2> peak = sampled_motor_peaks(path, kind);
  EXPECT_LE(peak[0], kTestMotor.velocity * (1.0 + 1e-4)) << what;
  EXPECT_LE(peak[1], kTestMotor.acceleration * (1.0 + 1e-2)) << what;
}

TransferLeg leg(const Cell& c, const char* from, const char* to, bool loaded) {
  return plan_leg(c, c.station(from, "from"), c.station(to, "to"), loaded, std::nullopt, "to");
}

TEST(MotorLimitedTransfer, EveryRunKeepsTheMotorsAndTheReferencesBoundTheDesign) {
  const Cell c = frog_leg_test_cell();
  for (const bool loaded : {false, true}) {
    const TransferLeg l = leg(c, "a", "c", loaded);
    const TransferDesign d = design_transfer(c, l, test::quick_search());
    expect_motors_kept(Path(d.designed.path), "designed");
    expect_motors_kept(Path(d.sequential.path), "sequential");
    ASSERT_TRUE(d.designed.motors);
    EXPECT_TRUE(d.designed.motors->limits_ok());
    EXPECT_NEAR(d.designed.motors->extremes.min_fold, fold(700.0), 1e-9);  // c's radius is the largest
    EXPECT_TRUE(d.designed.keep_out.ok) << d.designed.keep_out.violation;
    // The scaled polar reference runs on the arm, slowed until its motors fit; the design is never slower.
    ASSERT_TRUE(d.scaled_polar);
    EXPECT_GE(d.scaled_polar->factor, 1.0);
    expect_motors_kept(Path(d.scaled_polar->run.path), "scaled polar");
    ASSERT_TRUE(d.scaled_polar->run.settled_time());
    EXPECT_LE(d.designed.transfer_time, *d.scaled_polar->run.settled_time());
    // No traversal of the travel's own curve beats the time-optimal one.
    ASSERT_TRUE(d.path_lower_bound);
    EXPECT_GE(d.designed.travel_time, d.path_lower_bound->time * (1.0 - kPathBoundAccuracy));
    EXPECT_GT(d.designed.travel_time, 0.5 * d.path_lower_bound->time);
  }
}

// A SCARA turns the elbow twice as far as a frog-leg turns each upper arm: its transfers keep those
// motors too.
TEST(MotorLimitedTransfer, AScarasTransferKeepsItsMotors) {
  Cell c = frog_leg_test_cell();
  c.kinematics =
      Kinematics(KinematicsKind::kScara,
                 {.upper_arm = kTestLink, .forearm = kTestLink, .hand = kTestHand, .fold_limit = 0.1});
  const TransferDesign d = design_transfer(c, leg(c, "a", "c", true), test::quick_search());
  expect_motors_kept(Path(d.designed.path), "designed", KinematicsKind::kScara);
  expect_motors_kept(Path(d.sequential.path), "sequential", KinematicsKind::kScara);
  ASSERT_TRUE(d.scaled_polar && d.scaled_polar->run.settled_time());
  EXPECT_GT(d.scaled_polar->factor, 1.05);  // the motors bind: the polar design runs over them
  EXPECT_LE(d.designed.transfer_time, *d.scaled_polar->run.settled_time());
}

// The trapezoid: the least time over distance D at velocity V and acceleration A, jerk unbounded.
double trapezoid_time(double distance, double velocity, double acceleration) {
  if (distance >= velocity * velocity / acceleration) return distance / velocity + velocity / acceleration;
  return 2.0 * std::sqrt(distance / acceleration);
}

// One axis moving alone, jerk-limited, from a point of the cell.
Path one_axis(const Cell& c, PolarPoint start, Axis axis, double target) {
  PathSpec spec;
  spec.start = start;
  spec.wafer = c.wafer;
  // Slow, whatever the drives allow: the bound depends on the curve alone.
  const MotionLimits l = axis == Axis::kR ? MotionLimits{100.0, 200.0, 200.0, 2000.0, 2000.0}
                                          : MotionLimits{0.1, 0.5, 0.5, 2.0, 2.0};
  spec.axes[axis].push_back(
      {target, 0.0, limit_driven_profile(ProfileKind::kTimeOptimal, std::abs(target - start[axis]), l), l});
  return Path(spec);
}

TEST(PathLowerBound, IsTheTrapezoidOfTheAxisOrMotorThatMoves) {
  const Cell frog = frog_leg_test_cell();
  const double tolerance = 2.0 * kPathBoundAccuracy;
  // A turn at fixed r moves both motors as θ: the motors' trapezoid over the turn.
  const Path turn = one_axis(frog, {{400.0, 0.0, 0.0}}, Axis::kTheta, 1.5);
  const double turn_time = trapezoid_time(1.5, kTestMotor.velocity, kTestMotor.acceleration);
  EXPECT_NEAR(path_lower_bound(turn, frog, false).time, turn_time, tolerance * turn_time);
  // An extension moves them opposite, each through the change of the fold.
  const Path extend = one_axis(frog, {{300.0, 0.0, 0.0}}, Axis::kR, 650.0);
  const double extend_time =
      trapezoid_time(fold(300.0) - fold(650.0), kTestMotor.velocity, kTestMotor.acceleration);
  EXPECT_NEAR(path_lower_bound(extend, frog, false).time, extend_time, tolerance * extend_time);
  // A polar robot's r, loaded: its acceleration capped by friction, μg/SF.
  const Cell polar = test::test_cell();
  const Path radial = one_axis(polar, {{300.0, 0.0, 0.0}}, Axis::kR, 650.0);
  const MotionLimits& r = polar.limits[Axis::kR];
  const double mu_g = polar.wafer.friction_coefficient * polar.wafer.gravity / polar.wafer.safety_factor;
  const double radial_time = trapezoid_time(350.0, r.velocity, std::min(r.acceleration, mu_g));
  EXPECT_NEAR(path_lower_bound(radial, polar, true).time, radial_time, tolerance * radial_time);
  const double unloaded = trapezoid_time(350.0, r.velocity, r.acceleration);
  EXPECT_NEAR(path_lower_bound(radial, polar, false).time, unloaded, tolerance * unloaded);
}

TEST(PolarEquivalent, IsWhatTheMotorsGiveAtHomeAtRest) {
  const Cell frog = frog_leg_test_cell();
  const Cell polar = polar_equivalent(frog);
  EXPECT_TRUE(polar.kinematics.polar());
  // r = c + 2L·cos β: ṙ = −2L·sin β·β̇, each motor turning at β̇.
  const double per_beta = 2.0 * kTestLink * std::sin(fold(frog.home_radius));
  EXPECT_NEAR(polar.limits[Axis::kR].velocity, kTestMotor.velocity * per_beta, 1e-9);
  EXPECT_NEAR(polar.limits[Axis::kR].deceleration, kTestMotor.acceleration * per_beta, 1e-9);
  EXPECT_NEAR(polar.limits[Axis::kR].decel_jerk, kTestMotor.jerk * per_beta, 1e-6);
  EXPECT_NEAR(polar.limits[Axis::kTheta].velocity, kTestMotor.velocity, 1e-12);  // both motors at θ̇
  EXPECT_NEAR(polar.limits[Axis::kTheta].acceleration, kTestMotor.acceleration, 1e-12);
  // SCARA: a rotation moves motor 1 alone; an extension turns the elbow (motor 2) at 2β̇ and the
  // shoulder back at β̇.
  Cell scara = frog;
  scara.kinematics =
      Kinematics(KinematicsKind::kScara,
                 {.upper_arm = kTestLink, .forearm = kTestLink, .hand = kTestHand, .fold_limit = 0.1});
  scara.motor_limits[0].velocity = 3.0;
  const Cell s = polar_equivalent(scara);
  EXPECT_NEAR(s.limits[Axis::kTheta].velocity, 3.0, 1e-12);
  EXPECT_NEAR(s.limits[Axis::kR].velocity, std::min(3.0, kTestMotor.velocity / 2.0) * per_beta, 1e-9);
}

}  // namespace motor_limited_transfer_test
}  // namespace takt
