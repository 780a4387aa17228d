// Replanning mid-move (docs/method.md §28), checked without the replan's own formulas: the new move
// starts at the old one's state and ends at rest on the target; sampled, its finite differences keep
// the lowered limits and the wafer's margin (written out in tests/support/polar_wafer.hpp) keeps
// the safety factor; the factor is the largest that does; from rest it is today's move; phase sync
// stays on the straight line.
#include "takt/coordinated/replan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/input_error.hpp"
#include "support/polar_wafer.hpp"
#include "takt/coordinated/wafer_extremes.hpp"
#include "takt/profile/time_optimal.hpp"

namespace takt {
namespace {

// The wafer's slip limit μg/SF for μ = 0.21, SF = 1.2 is 1716 mm/s²: the move keeps it.
const MotionLimits kRadial{600.0, 1200.0, 1200.0, 20000.0, 20000.0};
const MotionLimits kTurn{1.5, 1.5, 1.5, 20.0, 20.0};
const MotionLimits kLift{50.0, 300.0, 300.0, 6000.0, 6000.0};
// Drives strong enough that a replan under them slips unless lowered.
const MotionLimits kStrongTurn{6.0, 30.0, 30.0, 600.0, 600.0};

constexpr double kStateAgreement = 1e-9;
constexpr int kSamples = 20000;

AxisSpec replan_axis(double distance, const MotionLimits& l) {
  return {Profile(ProfileKind::kTimeOptimal, time_optimal_profile(distance, l)), l, 0.0};
}

Move turning_move(Sync sync = Sync::kTime) {
  MoveSpec spec;
  spec.sync = sync;
  spec.wafer = {0.21, 1.2, kStandardGravityMm};
  spec.start = {{500.0, 0.0, 0.0}};
  spec.target = {{300.0, 1.2, 6.0}};
  spec.axes[Axis::kR] = replan_axis(200.0, kRadial);
  spec.axes[Axis::kTheta] = replan_axis(1.2, kTurn);
  spec.axes[Axis::kZ] = replan_axis(6.0, kLift);
  return Move(spec);
}

bool near(double x, double want) {
  return std::abs(x - want) <= kStateAgreement * std::max(1.0, std::abs(want));
}

void expect_starts_where_it_was(const Move& old, double t, const Move& fresh) {
  const MoveState a = old.at(t), b = fresh.at(0.0);
  for (const Axis ax : kAllAxes) {
    EXPECT_TRUE(near(b.axes[ax].position, a.axes[ax].position)) << to_string(ax);
    EXPECT_TRUE(near(b.axes[ax].velocity, a.axes[ax].velocity)) << to_string(ax);
    EXPECT_TRUE(near(b.axes[ax].acceleration, a.axes[ax].acceleration)) << to_string(ax);
  }
}

void expect_ends_at_rest(const Move& fresh, const PolarPoint& target) {
  const MoveState e = fresh.at(fresh.duration());
  for (const Axis ax : kAllAxes) {
    EXPECT_TRUE(near(e.axes[ax].position, target[ax])) << to_string(ax);
    EXPECT_EQ(e.axes[ax].velocity, 0.0) << to_string(ax);
  }
}

// Sampled: velocities and accelerations by central differences of the positions within `limits`
// (a little slack for the differences' own error), and the margin written out here ≥ SF.
void expect_keeps_limits_and_wafer(const Move& m, const DriveLimits& limits) {
  const double dt = m.duration() / kSamples;
  const SlipCondition& w = m.wafer();
  for (int k = 1; k < kSamples; ++k) {
    const double t = k * dt;
    const MoveState s0 = m.at(t - dt), s1 = m.at(t), s2 = m.at(t + dt);
    for (const Axis ax : kAllAxes) {
      if (!limits[ax]) continue;
      const double v = (s2.axes[ax].position - s0.axes[ax].position) / (2 * dt);
      const double a = (s2.axes[ax].position - 2 * s1.axes[ax].position + s0.axes[ax].position) / (dt * dt);
      const MotionLimits& l = *limits[ax];
      ASSERT_LE(std::abs(v), l.velocity * (1 + 1e-6)) << to_string(ax) << " at " << t;
      ASSERT_LE(std::abs(a), std::max(l.acceleration, l.deceleration) * 1.001 + 1e-6)
          << to_string(ax) << " at " << t;
    }
    ASSERT_GE(test::margin_from_axes(s1, w.friction_coefficient, w.gravity), w.safety_factor * (1 - 1e-9))
        << "at " << t;
  }
}

DriveLimits limits_of(const MotionLimits& r, const MotionLimits& theta, const MotionLimits& z) {
  DriveLimits l;
  l[Axis::kR] = r;
  l[Axis::kTheta] = theta;
  l[Axis::kZ] = z;
  return l;
}

TEST(Replan, StartsAtTheMotionsStateAndEndsAtRestOnTheTarget) {
  const Move old = turning_move();
  const PolarPoint target{{420.0, 0.6, 2.0}};
  for (const double t : {0.0, 0.2, 0.5, 0.9, old.duration()}) {
    SCOPED_TRACE("t = " + std::to_string(t));
    const Replan r = replan(old, t, target, old.limits());
    expect_starts_where_it_was(old, t, r.move);
    expect_ends_at_rest(r.move, target);
    // Time sync: every moving axis runs until the end.
    for (const Axis ax : kAllAxes) {
      if (const AxisMotion* m = r.move.axis(ax)) EXPECT_NEAR(m->profile.duration(), r.move.duration(), 1e-12);
    }
    expect_keeps_limits_and_wafer(r.move, r.move.limits());
  }
}

TEST(Replan, FromRestToItsOwnTargetIsTodaysMove) {
  const Move old = turning_move();
  ASSERT_TRUE(slip_safe(old));
  const Replan r = replan(old, 0.0, old.target(), old.limits());
  EXPECT_EQ(r.limit_factor, 1.0);
  EXPECT_NEAR(r.move.duration(), old.duration(), 1e-12 * old.duration());
  for (const double t : {0.1, 0.4, 0.8}) {
    for (const Axis ax : kAllAxes)
      EXPECT_NEAR(r.move.at(t).axes[ax].position, old.at(t).axes[ax].position, 1e-9) << to_string(ax);
  }
}

TEST(Replan, LowersTheLimitsByTheLargestFactorThatKeepsTheWafer) {
  const Move old = turning_move();
  const PolarPoint target{{300.0, 2.4, 6.0}};
  const DriveLimits strong = limits_of(kRadial, kStrongTurn, kLift);
  const Replan r = replan(old, 0.3, target, strong);
  ASSERT_LT(r.limit_factor, 1.0);
  EXPECT_GE(wafer_extremes(r.move).min_margin, old.wafer().safety_factor);
  expect_keeps_limits_and_wafer(r.move, r.move.limits());
  // Under the drives lowered to that factor the full limits keep the wafer; lowered a little less,
  // they no longer do.
  const auto lowered = [&](double f) {
    DriveLimits l;
    for (const Axis ax : kAllAxes) {
      const MotionLimits& d = *strong[ax];
      l[ax] =
          MotionLimits{d.velocity * f, d.acceleration * f * f, d.deceleration * f * f, d.jerk, d.decel_jerk};
    }
    return l;
  };
  EXPECT_EQ(replan(old, 0.3, target, lowered(r.limit_factor)).limit_factor, 1.0);
  EXPECT_LT(replan(old, 0.3, target, lowered(r.limit_factor * 1.01)).limit_factor, 1.0);
}

// Along the whole move, where the start's velocity and acceleration make the slack kinked in the
// factor (the instant that binds changes as the factor falls): each replan keeps the wafer, and 1 %
// less lowering no longer does.
TEST(Replan, FindsTheFactorFromEveryMovingState) {
  const Move old = turning_move();
  const PolarPoint target{{300.0, 2.4, 6.0}};
  const DriveLimits strong = limits_of(kRadial, kStrongTurn, kLift);
  constexpr int kInstants = 40;
  constexpr double kLess = 1.01;
  for (int k = 1; k < kInstants; ++k) {
    const double t = old.duration() * k / kInstants;
    SCOPED_TRACE("t = " + std::to_string(t));
    const Replan r = replan(old, t, target, strong);
    ASSERT_LT(r.limit_factor, 1.0);
    expect_starts_where_it_was(old, t, r.move);
    expect_ends_at_rest(r.move, target);
    const SlipCondition& w = r.move.wafer();
    const double dt = r.move.duration() / kSamples;
    for (int n = 0; n <= kSamples; ++n)
      ASSERT_GE(test::margin_from_axes(r.move.at(n * dt), w.friction_coefficient, w.gravity),
                w.safety_factor * (1 - 1e-9));
    DriveLimits less;
    for (const Axis ax : kAllAxes) {
      const MotionLimits& d = *strong[ax];
      const double f = r.limit_factor * kLess;
      less[ax] =
          MotionLimits{d.velocity * f, d.acceleration * f * f, d.deceleration * f * f, d.jerk, d.decel_jerk};
    }
    EXPECT_LT(replan(old, t, target, less).limit_factor, 1.0);
  }
}

TEST(Replan, BrakesBackInsideLimitsBelowItsState) {
  const Move old = turning_move();
  const double t = 0.5 * old.duration();
  const double v = std::abs(old.at(t).axes[Axis::kR].velocity);
  MotionLimits slow = kRadial;
  slow.velocity = 0.5 * v;
  const Replan r = replan(old, t, old.target(), limits_of(slow, kTurn, kLift));
  expect_starts_where_it_was(old, t, r.move);
  expect_ends_at_rest(r.move, old.target());
  // Within 0.2 s (the brake from v at 1200 mm/s², jerk 2·10⁴) it is back inside, and stays.
  for (double s = 0.2; s < r.move.duration(); s += 1e-3)
    ASSERT_LE(std::abs(r.move.at(s).axes[Axis::kR].velocity), slow.velocity * r.limit_factor * (1 + 1e-9));
}

TEST(Replan, PhaseSyncStaysOnTheStraightLine) {
  const Move old = turning_move(Sync::kPhase);
  const double t = 0.4 * old.duration();
  const PolarPoint& from = old.start();
  // A target farther along the move's own line: the state at t points at it.
  PolarPoint target;
  for (const Axis ax : kAllAxes) target[ax] = from[ax] + 1.2 * (old.target()[ax] - from[ax]);
  const Replan r = replan(old, t, target, old.limits());
  expect_starts_where_it_was(old, t, r.move);
  expect_ends_at_rest(r.move, target);
  const PolarPoint at_t{{old.at(t).axes[Axis::kR].position, old.at(t).axes[Axis::kTheta].position,
                         old.at(t).axes[Axis::kZ].position}};
  for (int k = 0; k <= 100; ++k) {
    const MoveState s = r.move.at(r.move.duration() * k / 100.0);
    const double along = (s.axes[Axis::kR].position - at_t[Axis::kR]) / (target[Axis::kR] - at_t[Axis::kR]);
    for (const Axis ax : {Axis::kTheta, Axis::kZ}) {
      EXPECT_NEAR(s.axes[ax].position, at_t[ax] + along * (target[ax] - at_t[ax]), 1e-9) << k;
    }
  }
  // A target off that line: the states at t do not point at it.
  test::expect_input_error([&] { (void)replan(old, t, {{300.0, 0.2, 6.0}}, old.limits()); }, {"sync"});
}

TEST(Replan, RefusesBadRequestsNamingThem) {
  const Move old = turning_move();
  test::expect_input_error([&] { (void)replan(old, -0.1, old.target(), old.limits()); }, {"t must"});
  test::expect_input_error([&] { (void)replan(old, old.duration() + 1.0, old.target(), old.limits()); },
                           {"t must"});
  test::expect_input_error(
      [&] {
        (void)replan(old, 0.2, {{300.0, std::numeric_limits<double>::quiet_NaN(), 0.0}}, old.limits());
      },
      {"target.theta"});
  test::expect_input_error([&] { (void)replan(old, 0.2, {{-1.0, 0.0, 0.0}}, old.limits()); }, {"target.r"});
  DriveLimits without_r = old.limits();
  without_r[Axis::kR].reset();
  test::expect_input_error([&] { (void)replan(old, 0.2, old.target(), without_r); }, {"limits", "axis.r"});
}

TEST(Replan, RefusesAStateThatAlreadySlips) {
  MoveSpec spec;
  spec.wafer = {0.21, 1.2, kStandardGravityMm};
  spec.start = {{660.0, 0.0, 0.0}};
  spec.target = {{350.0, 1.5, 0.0}};
  spec.axes[Axis::kR] = replan_axis(310.0, {800.0, 3000.0, 3000.0, 30000.0, 30000.0});
  spec.axes[Axis::kTheta] = replan_axis(1.5, {3.0, 8.0, 8.0, 80.0, 80.0});
  const Move fast(spec);
  ASSERT_LT(wafer_extremes(fast).min_margin, 1.2);
  test::expect_input_error(
      [&] {
        (void)fast.replan(0.1, {{350.0, 1.0, 0.0}});
      },
      {"wafer.safety_factor", "already"});
}

}  // namespace
}  // namespace takt
