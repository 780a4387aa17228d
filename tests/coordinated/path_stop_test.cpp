// The stop that follows the path (docs/method.md §26), checked without its own formulas: the states
// sampled from it start at the motion's own state, end at rest, lie on the motion's curve (found
// again here by inverting r), keep the limits by finite differences and keep the slip margin; a
// one-axis move's stop against the closed-form brake of that axis; every axis braked alone against
// its own closed form, and off the path.
#include "takt/coordinated/path_stop.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/input_error.hpp"
#include "takt/coordinated/axis_brake.hpp"
#include "takt/profile/time_optimal.hpp"

namespace takt {
namespace {

constexpr double kStopRate = 10000.0;
// The wafer's slip limit μg/SF for μ = 0.21, SF = 1.2 is 1716 mm/s²: 1500 keeps it.
const MotionLimits kStopRadial{600.0, 1500.0, 1500.0, 20000.0, 20000.0};
const MotionLimits kStopTurn{2.0, 3.0, 3.0, 40.0, 40.0};

AxisSpec stop_axis(double distance, const MotionLimits& l) {
  return {Profile(ProfileKind::kTimeOptimal, time_optimal_profile(distance, l)), l, 0.0};
}

MoveSpec stop_wafer_move() {
  MoveSpec spec;
  spec.sync = Sync::kTime;
  spec.wafer = {0.21, 1.2, kStandardGravityMm};
  return spec;
}

// A radial retraction alone: r from 650 to 250 mm.
Path stop_radial() {
  MoveSpec spec = stop_wafer_move();
  spec.start = {{650.0, 0.0, 0.0}};
  spec.target = {{250.0, 0.0, 0.0}};
  spec.axes[Axis::kR] = stop_axis(400.0, kStopRadial);
  return Path(Move(spec));
}

// A retraction while turning, slow enough to keep the safety factor.
Path stop_turning() {
  MoveSpec spec = stop_wafer_move();
  spec.start = {{500.0, 0.0, 0.0}};
  spec.target = {{300.0, 1.2, 0.0}};
  spec.axes[Axis::kR] = stop_axis(200.0, kStopRadial);
  spec.axes[Axis::kTheta] = stop_axis(1.2, kStopTurn);
  return Path(Move(spec));
}

StopLimits stop_limits_of(bool with_theta) {
  StopLimits l;
  l[Axis::kR] = kStopRadial;
  if (with_theta) l[Axis::kTheta] = kStopTurn;
  return l;
}

// The plan's τ where its r equals `r` (r falls monotonically along both paths).
double stop_tau_of(const Path& path, double r) {
  double lo = 0.0, hi = path.duration();
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (path.axis_at(Axis::kR, mid).position > r ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

void expect_a_stop_on_the_path(const Path& path, double at, const StopLimits& limits) {
  const PathStop stop = fastest_stop(path, at, limits, kStopRate);
  const MoveState first = stop.at(0.0), plan = path.at(at), last = stop.at(stop.duration());
  for (const Axis a : kAllAxes) {
    EXPECT_NEAR(first.axes[a].position, plan.axes[a].position, 1e-12);
    EXPECT_NEAR(first.axes[a].velocity, plan.axes[a].velocity, 1e-9);
    EXPECT_NEAR(first.axes[a].acceleration, plan.axes[a].acceleration, 1e-9);
    EXPECT_EQ(last.axes[a].velocity, 0.0);
    EXPECT_EQ(last.axes[a].acceleration, 0.0);
  }
  // The safety factor, or where the plan itself goes below it the plan's own least margin.
  const double floor = stop.kept_margin();
  EXPECT_GE(floor, required_margin(path, at, kStopRate) * (1 - 1e-9));
  const double h = 1.0 / kStopRate;
  const auto position = [&](Axis a, double t) { return stop.at(t).axes[a].position; };
  for (double t = 0.0; t + 2 * h < stop.duration(); t += h) {
    const MoveState s = stop.at(t);
    // On the curve: θ and z where the plan has this r.
    const double tau = stop_tau_of(path, s.axes[Axis::kR].position);
    EXPECT_NEAR(path.axis_at(Axis::kTheta, tau).position, s.axes[Axis::kTheta].position, 1e-7) << t;
    // The limits by central differences of the positions alone.
    for (const Axis a : kAllAxes) {
      if (!limits[a]) continue;
      const double v = (position(a, t + 2 * h) - position(a, t)) / (2 * h);
      const double acc = (position(a, t + 2 * h) - 2 * position(a, t + h) + position(a, t)) / (h * h);
      EXPECT_LE(std::abs(v), limits[a]->velocity * (1 + 1e-6)) << t;
      EXPECT_LE(std::abs(acc), std::max(limits[a]->acceleration, limits[a]->deceleration) * (1 + 1e-3)) << t;
    }
    // The margin from the states' own kinematics, written out here.
    const State &r = s.axes[Axis::kR], &th = s.axes[Axis::kTheta];
    const double ar = r.acceleration - r.position * th.velocity * th.velocity;
    const double at_ = r.position * th.acceleration + 2 * r.velocity * th.velocity;
    const double margin = 0.21 * kStandardGravityMm / std::hypot(ar, at_);
    EXPECT_GE(margin, floor * (1 - 1e-9)) << t;
  }
}

TEST(PathStop, ARadialStopIsTheAxisBrakeAtItsDriveLimits) {
  const Path path = stop_radial();
  const double at = 0.5 * path.duration();  // mid-cruise at 600 mm/s
  ASSERT_NEAR(path.axis_at(Axis::kR, at).velocity, -600.0, 1e-9);
  const PathStop stop = fastest_stop(path, at, stop_limits_of(false), kStopRate);
  // The fastest brake from 600 mm/s at 1500 mm/s² and 20000 mm/s³: 600/1500 + 1500/20000 s.
  const double brake = 600.0 / 1500.0 + 1500.0 / 20000.0;
  EXPECT_EQ(stop.kept_margin(), 1.2);  // 1500 mm/s² keeps the wafer
  EXPECT_GE(stop.duration(), brake * (1 - 1e-3));
  EXPECT_LE(stop.duration(), brake * 1.05);
  expect_a_stop_on_the_path(path, at, stop_limits_of(false));
}

TEST(PathStop, AStopWhileTurningStaysOnTheCurveAndKeepsTheWafer) {
  const Path path = stop_turning();
  for (const double share : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    SCOPED_TRACE(share);
    expect_a_stop_on_the_path(path, share * path.duration(), stop_limits_of(true));
    const PathStop stop = fastest_stop(path, share * path.duration(), stop_limits_of(true), kStopRate);
    EXPECT_LE(stop.duration(), path.duration() * (1 - share) + 1e-9);  // never slower than the plan
  }
}

TEST(PathStop, AStopAtRestOrAtTheEndIsImmediate) {
  const Path path = stop_radial();
  EXPECT_EQ(fastest_stop(path, path.duration(), stop_limits_of(false), kStopRate).duration(), 0.0);
}

TEST(PathStop, EveryAxisBrakedAloneMeetsItsClosedFormAndLeavesThePath) {
  const Path path = stop_turning();
  const double at = 0.5 * path.duration();
  const AxisBrakes brakes = axis_brakes(path, at, stop_limits_of(true));
  for (const Axis a : {Axis::kR, Axis::kTheta}) {
    const State s = path.axis_at(a, at);
    const MotionLimits& l = a == Axis::kR ? kStopRadial : kStopTurn;
    const JerkTrajectory& b = brakes.axes[a];
    EXPECT_NEAR(b.end().velocity, 0.0, 1e-9);
    EXPECT_NEAR(b.end().acceleration, 0.0, 1e-9);
    if (s.acceleration == 0.0 && std::abs(s.velocity) >= l.deceleration * l.deceleration / l.jerk) {
      EXPECT_NEAR(b.duration(), std::abs(s.velocity) / l.deceleration + l.deceleration / l.jerk, 1e-9);
    }
  }
  // Braked alone, r and θ stop at different moments: the wafer leaves the plan's curve.
  const MoveState mid = brakes.at(0.5 * brakes.duration);
  const double tau = stop_tau_of(path, mid.axes[Axis::kR].position);
  EXPECT_GT(std::abs(path.axis_at(Axis::kTheta, tau).position - mid.axes[Axis::kTheta].position), 1e-4);
}

TEST(PathStop, RefusesAnInstantOutsideTheMotionAndAnAxisWithoutLimits) {
  const Path path = stop_turning();
  test::expect_input_error([&] { (void)fastest_stop(path, -0.1, stop_limits_of(true), kStopRate); },
                           {"--at"});
  test::expect_input_error(
      [&] { (void)fastest_stop(path, path.duration() + 1, stop_limits_of(true), kStopRate); }, {"--at"});
  test::expect_input_error([&] { (void)fastest_stop(path, 0.5, stop_limits_of(false), kStopRate); },
                           {"limits", "theta"});
}

}  // namespace
}  // namespace takt
