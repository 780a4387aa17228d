// Moves from or to a moving state (docs/move-spec.md, "Boundary states"; docs/method.md §28),
// checked without the synchronization's own formulas: the first and last states are the boundary
// states, every axis runs to the end under time sync, the sampled finite differences keep the
// limits, phase sync keeps the straight line; a file's boundary keys read and written back.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/input_error.hpp"
#include "takt/coordinated/move.hpp"
#include "takt/profile/time_optimal.hpp"
#include "takt/profile/trapezoid.hpp"
#include "takt/spec/move_file.hpp"

namespace takt {
namespace {

const MotionLimits kEndsRadial{600.0, 1200.0, 1200.0, 20000.0, 20000.0};
const MotionLimits kEndsTurn{1.5, 1.5, 1.5, 20.0, 20.0};
constexpr double kEndsAgreement = 1e-9;
constexpr int kEndsSamples = 20000;

AxisSpec ends_axis(double distance, const MotionLimits& l) {
  return {Profile(ProfileKind::kTimeOptimal, time_optimal_profile(std::max(distance, 1.0), l)), l, 0.0};
}

MoveSpec moving_start_spec(Sync sync) {
  MoveSpec spec;
  spec.sync = sync;
  spec.wafer = {0.21, 1.2, kStandardGravityMm};
  spec.start = {{500.0, 0.0, 0.0}};
  spec.target = {{300.0, 1.2, 0.0}};
  spec.start_rates.velocity = {{-150.0, 0.4, 0.0}};
  spec.start_rates.acceleration = {{0.0, 0.5, 0.0}};
  spec.axes[Axis::kR] = ends_axis(200.0, kEndsRadial);
  spec.axes[Axis::kTheta] = ends_axis(1.2, kEndsTurn);
  return spec;
}

void expect_state(const State& s, double position, double velocity, double acceleration) {
  EXPECT_NEAR(s.position, position, kEndsAgreement * std::max(1.0, std::abs(position)));
  EXPECT_NEAR(s.velocity, velocity, kEndsAgreement * std::max(1.0, std::abs(velocity)));
  EXPECT_NEAR(s.acceleration, acceleration, kEndsAgreement * std::max(1.0, std::abs(acceleration)));
}

void expect_within_limits(const Move& m, Axis a, const MotionLimits& l) {
  const double dt = m.duration() / kEndsSamples;
  for (int k = 1; k < kEndsSamples; ++k) {
    const double t = k * dt;
    const double p0 = m.at(t - dt).axes[a].position, p1 = m.at(t).axes[a].position,
                 p2 = m.at(t + dt).axes[a].position;
    ASSERT_LE(std::abs(p2 - p0) / (2 * dt), l.velocity * (1 + 1e-6)) << "at " << t;
    ASSERT_LE(std::abs(p2 - 2 * p1 + p0) / (dt * dt), l.acceleration * 1.001 + 1e-6) << "at " << t;
  }
}

TEST(MovingEnds, StartsAtItsBoundaryStatesAndEndsTogether) {
  const MoveSpec spec = moving_start_spec(Sync::kTime);
  const Move m(spec);
  expect_state(m.at(0.0).axes[Axis::kR], 500.0, -150.0, 0.0);
  expect_state(m.at(0.0).axes[Axis::kTheta], 0.0, 0.4, 0.5);
  expect_state(m.at(m.duration()).axes[Axis::kR], 300.0, 0.0, 0.0);
  expect_state(m.at(m.duration()).axes[Axis::kTheta], 1.2, 0.0, 0.0);
  for (const Axis a : {Axis::kR, Axis::kTheta})
    EXPECT_NEAR(m.axis(a)->profile.duration(), m.duration(), 1e-12);
  // The slower axis is the time-optimal motion from its state.
  const double r_alone = time_optimal_profile({500.0, -150.0, 0.0, 0.0}, {300.0, 0.0, 0.0, 0.0},
                                              {600.0, -600.0, 1200.0, -1200.0, 20000.0})
                             .duration();
  const double theta_alone =
      time_optimal_profile({0.0, 0.4, 0.5, 0.0}, {1.2, 0.0, 0.0, 0.0}, {1.5, -1.5, 1.5, -1.5, 20.0})
          .duration();
  EXPECT_NEAR(m.duration(), std::max(r_alone, theta_alone), 1e-12);
  expect_within_limits(m, Axis::kR, kEndsRadial);
  expect_within_limits(m, Axis::kTheta, kEndsTurn);
}

TEST(MovingEnds, EndsAtAMovingTarget) {
  MoveSpec spec = moving_start_spec(Sync::kTime);
  spec.target_rates.velocity[Axis::kR] = -80.0;
  const Move m(spec);
  expect_state(m.at(m.duration()).axes[Axis::kR], 300.0, -80.0, 0.0);
  expect_state(m.at(m.duration()).axes[Axis::kTheta], 1.2, 0.0, 0.0);
  expect_within_limits(m, Axis::kR, kEndsRadial);
}

TEST(MovingEnds, PhaseSyncKeepsTheStraightLine) {
  MoveSpec spec = moving_start_spec(Sync::kPhase);
  // Velocities in proportion to the distances (−200 mm, 1.2 rad): the start points at the target.
  spec.start_rates.velocity = {{-100.0, 0.6, 0.0}};
  spec.start_rates.acceleration = {{0.0, 0.0, 0.0}};
  const Move m(spec);
  expect_state(m.at(0.0).axes[Axis::kTheta], 0.0, 0.6, 0.0);
  for (int k = 0; k <= 200; ++k) {
    const MoveState s = m.at(m.duration() * k / 200.0);
    const double along = (s.axes[Axis::kR].position - 500.0) / -200.0;
    EXPECT_NEAR(s.axes[Axis::kTheta].position, 1.2 * along, 1e-9) << k;
  }
  spec.start_rates.velocity = {{-100.0, 0.2, 0.0}};
  test::expect_input_error([&] { (void)Move(spec); }, {"sync", "proportion"});
}

TEST(MovingEnds, RefusesWhatCannotStartMoving) {
  MoveSpec spec = moving_start_spec(Sync::kTime);
  spec.axes[Axis::kZ].reset();
  spec.start_rates.velocity[Axis::kZ] = 5.0;
  test::expect_input_error([&] { (void)Move(spec); }, {"axis.z is missing"});
  spec = moving_start_spec(Sync::kTime);
  spec.start_rates.acceleration[Axis::kR] = std::numeric_limits<double>::quiet_NaN();
  test::expect_input_error([&] { (void)Move(spec); }, {"start.r_acceleration"});
  spec = moving_start_spec(Sync::kTime);
  const MotionLimits l = kEndsTurn;
  spec.axes[Axis::kTheta] = AxisSpec{Profile(ProfileKind::kTrapezoid, trapezoid_profile(1.2, l)), l, 0.0};
  test::expect_input_error([&] { (void)Move(spec); }, {"axis.theta.kind", "time-optimal"});
}

TEST(MovingEnds, AFilesBoundaryKeysReadAndWriteBack) {
  const std::string text = R"(kind = "move"
[start]
r = 500.0
r_velocity = -150.0
theta_velocity = 0.4
theta_acceleration = 0.5
[target]
r = 300.0
theta = 1.2
[axis.r]
kind = "time-optimal"
[axis.r.limits]
velocity = 600.0
acceleration = 1200.0
jerk = 20000.0
[axis.theta]
kind = "time-optimal"
[axis.theta.limits]
velocity = 1.5
acceleration = 1.5
jerk = 20.0
)";
  const MoveSpec spec = parse_move_spec(text, "moving.toml");
  EXPECT_EQ(spec.start_rates.velocity[Axis::kR], -150.0);
  EXPECT_EQ(spec.start_rates.acceleration[Axis::kTheta], 0.5);
  EXPECT_TRUE(spec.target_rates.at_rest());
  const MoveSpec again = parse_move_spec(format_move_spec(spec, ""), "again.toml");
  EXPECT_EQ(again.start_rates.velocity[Axis::kTheta], 0.4);
  EXPECT_EQ(Move(again).duration(), Move(spec).duration());
  std::string bad = text;
  bad.replace(bad.find("r_velocity"), 10, "r_jerk");
  test::expect_input_error([&] { (void)parse_move_spec(bad, "bad.toml"); }, {"bad.toml", "r_jerk"});
}

}  // namespace
}  // namespace takt
