// Profile specs with boundary states (docs/profile-spec.md, "Boundary states"): a time-optimal
// profile from and to moving states, checked against motions whose shortest duration follows from
// the limits by hand (a cruise, a ramp to or from a cruise), its samples integrated here, and the
// spec's refusals.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "support/input_error.hpp"
#include "takt/metrics/profile_metrics.hpp"
#include "takt/profile/sampling.hpp"
#include "takt/spec/profile_file.hpp"

namespace takt {
namespace {

using ::testing::HasSubstr;

// The limits of every case: the jerk used is the lower of jerk and decel_jerk.
constexpr double kVelocity = 800.0, kAcceleration = 4000.0, kDeceleration = 3000.0, kJerk = 50000.0;
constexpr const char* kLimits = R"(
[limits]
velocity = 800.0
acceleration = 4000.0
deceleration = 3000.0
jerk = 50000.0
decel_jerk = 60000.0
)";
// Durations derived by hand hold to rounding.
constexpr double kExact = 1e-12;

std::string spec(double distance, const std::string& tables) {
  return "kind = \"time-optimal\"\ndistance = " + std::to_string(distance) + "\n" + tables + kLimits;
}

Profile parsed(const std::string& text) {
  return parse_profile_spec(text, "spec.toml");
}

// The time of the fastest S-ramp between rest and the cruise velocity V under acceleration A and
// jerk J (reaching A when V ≥ A²/J), and the distance it covers (its mean velocity is V/2).
double ramp_time(double v, double a) {
  return v / a + a / kJerk;
}

TEST(BoundaryStates, ACruiseFromAndToTheVelocityLimitTakesDistanceOverVelocity) {
  const Profile p = parsed(spec(400.0, "[start]\nvelocity = 800.0\n[target]\nvelocity = 800.0\n"));
  EXPECT_NEAR(p.duration(), 400.0 / kVelocity, kExact);
  const Profile back = parsed(spec(-400.0, "[start]\nvelocity = -800.0\n[target]\nvelocity = -800.0\n"));
  EXPECT_NEAR(back.duration(), 400.0 / kVelocity, kExact);
  EXPECT_FALSE(p.rest_to_rest());
}

TEST(BoundaryStates, RampsToAndFromACruiseTakeTheirHandDerivedDurations) {
  const double distance = 500.0;
  // From rest to the cruise velocity: the ramp first, then the cruise.
  const double up = ramp_time(kVelocity, kAcceleration);
  const Profile to_cruise = parsed(spec(distance, "[target]\nvelocity = 800.0\n"));
  EXPECT_NEAR(to_cruise.duration(), up + (distance - kVelocity * up / 2) / kVelocity, kExact);
  // From the cruise to rest: the cruise first, then the ramp down at the deceleration limit.
  const double down = ramp_time(kVelocity, kDeceleration);
  const Profile to_rest = parsed(spec(distance, "[start]\nvelocity = 800.0\n"));
  EXPECT_NEAR(to_rest.duration(), down + (distance - kVelocity * down / 2) / kVelocity, kExact);
  const ProfileMetrics m = compute_metrics(to_rest);
  EXPECT_NEAR(m.cruise_time, (distance - kVelocity * down / 2) / kVelocity, kExact);
  EXPECT_NEAR(m.accel_time + m.cruise_time + m.decel_time + m.brake_time, to_rest.duration(), kExact);
}

TEST(BoundaryStates, SamplesStartAndEndAtTheStatesAndIntegrateToTheDistance) {
  const Profile p = parsed(spec(-50.0,
                                "[start]\nvelocity = 300.0\nacceleration = 500.0\n"
                                "[target]\nvelocity = -100.0\nacceleration = 200.0\n"));
  const double rate = 10000.0;
  const std::vector<Sample> s = sample(p, rate);
  EXPECT_EQ(s.front().state.position, 0.0);
  EXPECT_EQ(s.front().state.velocity, 300.0);
  EXPECT_EQ(s.front().state.acceleration, 500.0);
  EXPECT_EQ(s.back().time, p.duration());
  EXPECT_EQ(s.back().state.position, -50.0);
  EXPECT_EQ(s.back().state.velocity, -100.0);
  EXPECT_EQ(s.back().state.acceleration, 200.0);
  // Trapezoidal integration of the velocity, within its error bound T·dt²·J/12.
  double position = 0.0, fastest = 0.0;
  for (std::size_t k = 1; k < s.size(); ++k) {
    const double dt = s[k].time - s[k - 1].time;
    position += dt * (s[k].state.velocity + s[k - 1].state.velocity) / 2;
    EXPECT_NEAR(s[k].state.position, position, p.duration() * kJerk / (12 * rate * rate) + 1e-9) << k;
    fastest = std::max(fastest, std::abs(s[k].state.velocity));
    // Signed bounds of a motion running backwards: the deceleration limit bounds the positive side.
    EXPECT_LE(s[k].state.acceleration, kDeceleration * (1 + 1e-9)) << k;
    EXPECT_GE(s[k].state.acceleration, -kAcceleration * (1 + 1e-9)) << k;
    EXPECT_LE(std::abs(s[k].state.jerk), kJerk * (1 + 1e-12)) << k;
  }
  // The start runs away from the target: the fastest instant is its own, above 300.
  const ProfileMetrics m = compute_metrics(p);
  EXPECT_GT(fastest, 300.0);
  EXPECT_GE(m.peak_velocity, fastest);
  EXPECT_LE(m.peak_velocity, fastest * (1 + 1e-6));
  EXPECT_LE(m.peak_velocity, kVelocity * (1 + 1e-12));
}

TEST(BoundaryStates, AStartAboveTheVelocityLimitBrakesFirst) {
  const Profile p = parsed(spec(1000.0, "[start]\nvelocity = 1000.0\n"));
  const ProfileMetrics m = compute_metrics(p);
  EXPECT_GT(m.brake_time, 0.0);
  EXPECT_LE(std::abs(p.at(m.brake_time).velocity), kVelocity * (1 + 1e-12));
  EXPECT_EQ(p.end_state().velocity, 0.0);
  EXPECT_EQ(p.distance(), 1000.0);
}

TEST(BoundaryStates, ADurationMultipleRoundsTheMotionUpToATick) {
  const Profile p = parsed("duration_multiple = 0.1\n" + spec(500.0, "[target]\nvelocity = 800.0\n"));
  const Profile fastest = parsed(spec(500.0, "[target]\nvelocity = 800.0\n"));
  EXPECT_NEAR(p.duration(), std::ceil(fastest.duration() / 0.1) * 0.1, kExact);
  const State end = p.at(p.duration() * (1 - 1e-15));
  EXPECT_NEAR(end.position, 500.0, 1e-6);
  EXPECT_NEAR(end.velocity, kVelocity, 1e-6);
}

TEST(BoundaryStates, StatesAtRestLeaveTheProfileAsItIs) {
  const Profile plain = parsed(spec(120.0, ""));
  const Profile at_rest = parsed(spec(120.0, "[start]\nvelocity = 0.0\n[target]\nacceleration = 0.0\n"));
  EXPECT_EQ(plain.duration(), at_rest.duration());
  EXPECT_TRUE(at_rest.rest_to_rest());
  // At rest, the distance is still a positive travel.
  EXPECT_THAT(test::input_error_of([] { (void)parsed(spec(-5.0, "[start]\nvelocity = 0.0\n")); }),
              HasSubstr("distance"));
}

TEST(BoundaryStates, RefusalsNameTheKey) {
  using test::input_error_of;
  const std::string bezier =
      "kind = \"bezier\"\ndistance = 10.0\nvelocity = 5.0\n[accel]\ndegree = 3\ntime = 0.5\nratios = "
      "[0.5]\n[start]\nvelocity = 1.0\n";
  EXPECT_THAT(input_error_of([&] { (void)parsed(bezier); }),
              HasSubstr("start is for kind \"time-optimal\" only"));
  EXPECT_THAT(
      input_error_of([] {
        (void)parsed(spec(10.0, "[start]\nvelocity = 1.0\n[shaper]\nkind = \"zv\"\nfrequency = 8.0\n"));
      }),
      HasSubstr("shaper is not allowed with moving boundary states"));
  EXPECT_THAT(input_error_of([] { (void)parsed(spec(10.0, "[target]\nvelocity = 900.0\n")); }),
              HasSubstr("target.velocity"));
  EXPECT_THAT(input_error_of([] { (void)parsed(spec(10.0, "[start]\njerk = 1.0\n")); }),
              HasSubstr("start.jerk"));
  EXPECT_THAT(input_error_of([] { (void)parsed(spec(10.0, "[start]\nvelocity = nan\n")); }),
              HasSubstr("start.velocity"));
  const Profile moving = parsed(spec(10.0, "[start]\nvelocity = 1.0\n"));
  EXPECT_THAT(input_error_of([&] { (void)rest_to_rest(moving, "spec.toml", "takt simulate"); }),
              HasSubstr("spec.toml: start: takt simulate takes profiles from rest to rest"));
}

}  // namespace
}  // namespace takt
