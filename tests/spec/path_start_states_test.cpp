// Path files whose [start] moves (docs/cell-spec.md, "Paths that start moving"): each moving axis'
// first segment runs from the start state, checked against a stop from the velocity limit whose
// duration follows from the limits by hand; the segments after it are the rest-to-rest profiles;
// the refusals name the key; the file writes back as the same path.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "support/input_error.hpp"
#include "takt/coordinated/path.hpp"
#include "takt/coordinated/replan.hpp"
#include "takt/profile/time_optimal.hpp"
#include "takt/spec/path_file.hpp"

namespace takt {
namespace {

using ::testing::HasSubstr;

const MotionLimits kRadial{800.0, 4000.0, 4000.0, 50000.0, 50000.0};
// Durations derived by hand hold to rounding.
constexpr double kByHand = 1e-12;

constexpr const char* kLimitsTable = R"(
velocity = 800.0
acceleration = 4000.0
jerk = 50000.0
)";

// r runs in at the velocity limit towards its first target, then out again; θ turns at the start
// and comes back to where it was.
std::string moving_path(const std::string& start_extra = "", const std::string& first_extra = "",
                        const std::string& first_kind = "time-optimal") {
  return "kind = \"path\"\n[start]\nr = 300.0\ntheta = 0.5\nr_velocity = -800.0\ntheta_velocity = 0.4\n" +
         start_extra + "\n[[axis.r.segment]]\ntarget = 100.0\nkind = \"" + first_kind + "\"\n" + first_extra +
         "[axis.r.segment.limits]" + kLimitsTable +
         "\n[[axis.r.segment]]\ntarget = 350.0\nkind = " + "\"time-optimal\"\n[axis.r.segment.limits]" +
         kLimitsTable +
         "\n[[axis.theta.segment]]\ntarget = 0.5\nkind = \"time-optimal\"\n[axis.theta.segment.limits]\n"
         "velocity = 3.0\nacceleration = 10.0\njerk = 100.0\n";
}

Path path_of(const std::string& text) {
  return make_path(parse_path_spec(text, "path.toml"), "path.toml");
}

TEST(PathStartStates, TheFirstSegmentsRunFromTheStartState) {
  const Path p = path_of(moving_path());
  const MoveState at0 = p.at(0.0);
  EXPECT_EQ(at0.axes[Axis::kR].velocity, -800.0);
  EXPECT_EQ(at0.axes[Axis::kTheta].velocity, 0.4);
  // From the velocity limit to rest over 200 mm: cruise, then the fastest ramp down (4000, 50000).
  const double down = 800.0 / 4000.0 + 4000.0 / 50000.0;
  const double stop = down + (200.0 - 800.0 * down / 2) / 800.0;
  const AxisMotion& first = p.segments(Axis::kR)[0];
  EXPECT_NEAR(first.profile.duration(), stop, kByHand);
  const State landed = p.axis_at(Axis::kR, stop);
  EXPECT_EQ(landed.position, 100.0);
  EXPECT_EQ(landed.velocity, 0.0);
  // The next segment is the rest-to-rest profile, from where the first ends.
  const AxisMotion& second = p.segments(Axis::kR)[1];
  EXPECT_EQ(second.start_time, first.profile.duration());
  EXPECT_EQ(second.profile.duration(), time_optimal_profile(250.0, kRadial).duration());
  // θ turns on, comes back and rests where it started.
  const State turned = p.axis_at(Axis::kTheta, p.duration());
  EXPECT_EQ(turned.position, 0.5);
  EXPECT_EQ(turned.velocity, 0.0);
  EXPECT_GT(p.segments(Axis::kTheta)[0].profile.duration(), 0.0);
}

TEST(PathStartStates, RefusalsNameTheKey) {
  using test::input_error_of;
  EXPECT_THAT(input_error_of([] { (void)path_of(moving_path("", "start_time = 0.1\n")); }),
              HasSubstr("axis.r.segment[0].start_time must be 0"));
  EXPECT_THAT(input_error_of([] { (void)path_of(moving_path("", "", "trapezoid")); }),
              HasSubstr("kind must be \"time-optimal\" where the motion starts moving"));
  EXPECT_THAT(input_error_of([] { (void)path_of(moving_path("z_velocity = 5.0\n")); }),
              HasSubstr("start.z_velocity: the axis moves at the start and has no segment"));
  EXPECT_THAT(input_error_of([] { (void)path_of(moving_path("r_jerk = 5.0\n")); }), HasSubstr("r_jerk"));
  // A spec built in code whose first profile was made from another start state.
  PathSpec other = parse_path_spec(moving_path(), "path.toml");
  other.start_rates.velocity[Axis::kR] = -700.0;
  EXPECT_THAT(
      input_error_of([&] { (void)Path(other); }),
      HasSubstr("axis.r.segment[0]: its profile does not start in the path's start state (start.r_velocity"));
}

TEST(PathStartStates, TheFileWritesBackAsTheSamePath) {
  const PathSpec spec = parse_path_spec(moving_path(), "path.toml");
  const PathSpec back = parse_path_spec(format_path_spec(spec), "written.toml");
  const Path a(spec), b(back);
  EXPECT_EQ(a.duration(), b.duration());
  for (const double t : {0.0, 0.1, 0.3, 0.9}) {
    for (const Axis axis : kAllAxes) {
      EXPECT_EQ(a.axis_at(axis, t).position, b.axis_at(axis, t).position);
      EXPECT_EQ(a.axis_at(axis, t).velocity, b.axis_at(axis, t).velocity);
    }
  }
  // A part from the start keeps the start state.
  const Path part(path_part(spec, 0.0, a.segments(Axis::kR)[0].profile.duration()));
  EXPECT_EQ(part.at(0.0).axes[Axis::kR].velocity, -800.0);
}

TEST(PathStartStates, ReplansFromItsStateWithinTheLimitsAtThatTime) {
  // A grip the path's own motion keeps (4000 mm/s² on the radius would slip a wafer at μ = 0.21).
  const Path p = path_of(moving_path() + "[wafer]\nfriction_coefficient = 1.0\n");
  const double t = 0.2;
  const DriveLimits limits = p.limits_at(t);
  ASSERT_TRUE(limits[Axis::kR] && limits[Axis::kTheta]);
  EXPECT_FALSE(limits[Axis::kZ]);
  EXPECT_EQ(limits[Axis::kR]->velocity, 800.0);
  EXPECT_EQ(limits[Axis::kTheta]->velocity, 3.0);
  const PolarPoint target{{200.0, 0.8, 0.0}};
  const Move m = p.replan(t, target);
  for (const Axis a : {Axis::kR, Axis::kTheta}) {
    const State was = p.axis_at(a, t), now = m.at(0.0).axes[a];
    EXPECT_EQ(now.position, was.position);
    EXPECT_NEAR(now.velocity, was.velocity, 1e-12 * std::max(1.0, std::abs(was.velocity)));
    EXPECT_NEAR(now.acceleration, was.acceleration, 1e-12 * std::max(1.0, std::abs(was.acceleration)));
    const State end = m.at(m.duration()).axes[a];
    EXPECT_EQ(end.position, target[a]);
    EXPECT_EQ(end.velocity, 0.0);
  }
  EXPECT_EQ(m.duration(), replan(p, t, target, limits, Sync::kTime).move.duration());
}

}  // namespace
}  // namespace takt
