// The time-optimal motion from any state (docs/method.md, "Motion from any state"), checked without
// the code under test's own formulas: the end state, the limits and the position as the integral of
// the velocity come from the phases integrated here; durations are checked against today's
// rest-to-rest closed form and against a peer online generator's stored results.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "support/any_state.hpp"
#include "support/input_error.hpp"
#include "support/random_cases.hpp"
#include "support/tolerances.hpp"
#include "takt/profile/time_optimal.hpp"

namespace takt {
namespace {

using test::Case;
using test::CaseDraw;
using test::expect_reaches_within_limits;

using test::kPeerAgreement;

TEST(TimeOptimalFromState, RestToRestEqualsTheClosedFormProfile) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> distance(1e-3, 50.0), limit(0.08, 16.0);
  for (int i = 0; i < 20000; ++i) {
    const MotionLimits m{limit(random), limit(random), limit(random), limit(random), 0.0};
    const MotionLimits rest{m.velocity, m.acceleration, m.deceleration, m.jerk, m.jerk};
    const double d = distance(random);
    const double expected = time_optimal_profile(d, rest).duration();
    const JerkTrajectory any =
        time_optimal_profile(State{}, State{d, 0.0, 0.0, 0.0},
                             StateLimits{m.velocity, -m.velocity, m.acceleration, -m.deceleration, m.jerk});
    ASSERT_NEAR(any.duration(), expected, test::kRoundoff * expected) << "case " << i;
    EXPECT_EQ(any.brake_duration(), 0.0);
  }
}

TEST(TimeOptimalFromState, RandomStatesReachTheTargetWithinTheLimits) {
  CaseDraw draw(20261224);
  const int cases = test::random_cases();
  for (int i = 0; i < cases; ++i) {
    const Case c = draw.next();
    SCOPED_TRACE("case " + std::to_string(i));
    expect_reaches_within_limits(c, time_optimal_profile(c.start, c.target, c.limits));
    if (HasFatalFailure()) return;
  }
}

// A peer online generator's durations on cases drawn as above with another seed (its release 0.17.3,
// its calculate() from each case, only the cases it solved): takt matches each or is shorter.
TEST(TimeOptimalFromState, MatchesOrBeatsAPeerGeneratorsDurations) {
  const std::vector<std::vector<double>> rows = test::peer_rows("peer_durations.csv");
  for (const std::vector<double>& x : rows) {
    ASSERT_EQ(x.size(), 12u);
    const Case c = test::case_of(x);
    const JerkTrajectory t = time_optimal_profile(c.start, c.target, c.limits);
    EXPECT_LE(t.duration(), x[11] * (1 + kPeerAgreement)) << "duration " << x[11];
    expect_reaches_within_limits(c, t);
  }
  EXPECT_GT(rows.size(), 100u);
}

// The peer generator fails on these two (its issue tracker); takt reaches both.
TEST(TimeOptimalFromState, SolvesCasesAPeerGeneratorFailsOn) {
  const std::vector<Case> cases = {
      {{1.1032599505208334, 0.36337812500000005, 0.8525, 0.0},
       {2.9033375720687795, 0.3477303818980908, -0.833942902, 0.0},
       {1, -1, 1, -1, 1}},
      {{-3.446, 0.551, 2.159, 0.0}, {1.382, 2.516, -2.2, 0.0}, {3, -3, 4, -4, 5}},
  };
  for (const Case& c : cases)
    expect_reaches_within_limits(c, time_optimal_profile(c.start, c.target, c.limits));
}

TEST(TimeOptimalFromState, AStartOutsideTheLimitsBrakesFirst) {
  const StateLimits l{1.0, -1.0, 1.0, -1.0, 2.0};
  const Case above{{0.0, 1.8, 0.0, 0.0}, {3.0, 0.0, 0.0, 0.0}, l};
  const JerkTrajectory t = time_optimal_profile(above.start, above.target, above.limits);
  EXPECT_GT(t.brake_duration(), 0.0);
  EXPECT_LE(t.phases().size(), 9u);
  expect_reaches_within_limits(above, t);
  // The brake lowers the acceleration at full jerk and holds it at its limit until the velocity is
  // back at v_max: 0.5 s of jerk to −1, then a hold while 0.8 − 0.25 is shed at 1 unit/s².
  EXPECT_NEAR(t.brake_duration(), 0.5 + 0.55, 1e-12);
  const Case accelerating{{0.0, 0.0, 1.6, 0.0}, {-2.0, 0.0, 0.0, 0.0}, l};
  expect_reaches_within_limits(accelerating,
                               time_optimal_profile(accelerating.start, accelerating.target, l));
}

// Over 2·10⁶ s at up to 10⁴ unit/s the states pass 10¹⁰: the double cannot end within 1e-8 of a target
// of size 20. Refused, not returned short of it.
TEST(TimeOptimalFromState, RefusesAMotionBeyondThePrecisionOfADouble) {
  const StateLimits l{7904.4511617425314, -7904.4511617425314, 0.0096875792763571889, -0.0096875792763571889,
                      16174.74048730793};
  test::expect_input_error(
      [&] {
        (void)time_optimal_profile({58.275192785135076, -9781.3434070084513, 0.0043443956671537611, 0.0},
                                   {19.629722870888351, 2835.4430802556026, 0.0079431325910330804, 0.0}, l);
      },
      {"target", "double precision"});
}

TEST(TimeOptimalFromState, ATargetAlreadyReachedTakesNoTime) {
  const State s{1.0, 0.0, 0.0, 0.0};
  EXPECT_EQ(time_optimal_profile(s, s, {1, -1, 1, -1, 1}).duration(), 0.0);
}

TEST(TimeOptimalFromState, RefusesBadInputNamingTheField) {
  const StateLimits l{1, -1, 1, -1, 1};
  const State rest{};
  test::expect_input_error(
      [&] {
        (void)time_optimal_profile({std::nan(""), 0, 0, 0}, rest, l);
      },
      {"start.position"});
  test::expect_input_error(
      [&] {
        (void)time_optimal_profile(rest, {0, 0, INFINITY, 0}, l);
      },
      {"target.acceleration"});
  test::expect_input_error(
      [&] {
        (void)time_optimal_profile(rest, rest, {1, 0.5, 1, -1, 1});
      },
      {"limits.v_min"});
  test::expect_input_error(
      [&] {
        (void)time_optimal_profile(rest, rest, {1, -1, -1, -1, 1});
      },
      {"limits.a_max"});
  test::expect_input_error(
      [&] {
        (void)time_optimal_profile(rest, rest, {1, -1, 1, -1, 0});
      },
      {"limits.j_max"});
  test::expect_input_error(
      [&] {
        (void)time_optimal_profile(rest, {1, 2, 0, 0}, l);
      },
      {"target.velocity", "2"});
  // Arriving at 0.9 unit/s while decelerating at 0.8 means 0.9 + 0.8²/2 = 1.22 > v_max just before.
  test::expect_input_error(
      [&] {
        (void)time_optimal_profile(rest, {1, 0.9, -0.8, 0}, l);
      },
      {"target.acceleration", "v_max"});
}

}  // namespace
}  // namespace takt
