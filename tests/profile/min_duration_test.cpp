// Motions of a given duration (docs/method.md, "Motions of a given duration"): the shortest motion
// from any state that takes at least min_duration, checked with the phases integrated in the test,
// against what rest-to-rest motion allows (any duration past the fastest) and against a peer online
// generator's stored time-synchronized durations, blocked intervals included.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "support/any_state.hpp"
#include "support/input_error.hpp"
#include "support/random_cases.hpp"
#include "support/tolerances.hpp"
#include "takt/profile/boundary_profile.hpp"
#include "takt/profile/time_optimal.hpp"

namespace takt {
namespace {

using test::Case;
using test::CaseDraw;
using test::expect_reaches_within_limits;

using test::kPeerAgreement;

// A duration asked for is met to rounding.
constexpr double kDurationRoundoff = 1e-12;

TEST(MinDuration, RestToRestTakesExactlyTheDurationAsked) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> distance(-50.0, 50.0), limit(0.08, 16.0), stretch(1.0, 4.0);
  for (int i = 0; i < 5000; ++i) {
    const StateLimits l{limit(random), -limit(random), limit(random), -limit(random), limit(random)};
    const Case c{{}, {distance(random), 0.0, 0.0, 0.0}, l};
    const double fastest = time_optimal_profile(c.start, c.target, l).duration();
    const double asked = fastest * stretch(random);
    const JerkTrajectory t = time_optimal_profile(c.start, c.target, l, asked);
    SCOPED_TRACE("case " + std::to_string(i));
    ASSERT_NEAR(t.duration(), asked, kDurationRoundoff * asked);
    expect_reaches_within_limits(c, t);
    if (HasFatalFailure()) return;
  }
}

TEST(MinDuration, ShorterThanTheFastestMotionChangesNothing) {
  const Case c{{0.0, 0.4, -0.2, 0.0}, {3.0, 0.1, 0.0, 0.0}, {1, -1, 1, -1, 2}};
  const JerkTrajectory fastest = time_optimal_profile(c.start, c.target, c.limits);
  const JerkTrajectory asked = time_optimal_profile(c.start, c.target, c.limits, 0.5 * fastest.duration());
  EXPECT_EQ(asked.duration(), fastest.duration());
}

// On a controller's tick: the shortest motion whose duration is a whole multiple, past a multiple
// that lies in a blocked interval, checked by the count of ticks and the phases integrated here.
TEST(MinDuration, MotionsOnAMultipleEndOnATick) {
  CaseDraw draw(20261226);
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> share(0.05, 1.5);
  for (int i = 0; i < 2000; ++i) {
    const Case c = draw.next();
    SCOPED_TRACE("case " + std::to_string(i));
    const double fastest = time_optimal_profile(c.start, c.target, c.limits).duration();
    const double multiple = fastest * share(random);
    const JerkTrajectory t = time_optimal_on_multiple(c.start, c.target, c.limits, multiple);
    const double ticks = t.duration() / multiple;
    ASSERT_NEAR(ticks, std::round(ticks), 1e-9 * std::max(1.0, ticks));
    ASSERT_GE(t.duration(), fastest * (1 - kDurationRoundoff));
    expect_reaches_within_limits(c, t);
    if (HasFatalFailure()) return;
  }
}

TEST(MinDuration, RandomStatesTakeAtLeastTheDurationAsked) {
  CaseDraw draw(20261225);
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> stretch(1.0, 3.0);
  const int cases = test::random_cases();
  int longer = 0;
  for (int i = 0; i < cases; ++i) {
    const Case c = draw.next();
    SCOPED_TRACE("case " + std::to_string(i));
    const double asked = time_optimal_profile(c.start, c.target, c.limits).duration() * stretch(random);
    const JerkTrajectory t = time_optimal_profile(c.start, c.target, c.limits, asked);
    ASSERT_GE(t.duration(), asked * (1 - kDurationRoundoff));
    if (t.duration() > asked * (1 + kPeerAgreement)) ++longer;
    expect_reaches_within_limits(c, t);
    if (HasFatalFailure()) return;
  }
  // Longer only where no motion lasts that long (a blocked interval): rare on this draw (0.2 % by
  // the peer generator's count on 2·10⁵ cases).
  EXPECT_LT(longer, cases / 100 + 1);
}

// The peer generator's minimum-duration results (its release 0.17.3) on cases drawn as above, each
// asked 0.5–3.5 or 1–1.3 times its fastest duration; a quarter of them lie in blocked intervals,
// where the motion is the interval's end.
TEST(MinDuration, MatchesAPeerGeneratorsDurationsBlockedIntervalsIncluded) {
  const std::vector<std::vector<double>> rows = test::peer_rows("peer_min_durations.csv");
  int blocked = 0;
  for (const std::vector<double>& x : rows) {
    ASSERT_EQ(x.size(), 13u);
    const Case c = test::case_of(x);
    const double asked = x[11], peer = x[12];
    const JerkTrajectory t = time_optimal_profile(c.start, c.target, c.limits, asked);
    EXPECT_LE(t.duration(), peer * (1 + kPeerAgreement)) << "asked " << asked << ", peer " << peer;
    EXPECT_GE(t.duration(), asked * (1 - kDurationRoundoff));
    expect_reaches_within_limits(c, t);
    if (peer > asked * (1 + kPeerAgreement)) ++blocked;
  }
  EXPECT_EQ(rows.size(), 400u);
  EXPECT_GE(blocked, 90);
}

TEST(MinDuration, ATargetAlreadyReachedIsHeldUntilTheEnd) {
  const State s{1.5, 0.0, 0.0, 0.0};
  const JerkTrajectory t = time_optimal_profile(s, s, {1, -1, 1, -1, 1}, 2.5);
  EXPECT_DOUBLE_EQ(t.duration(), 2.5);
  for (const double at : {0.0, 1.0, 2.5}) EXPECT_EQ(t.at(at).position, 1.5);
}

TEST(MinDuration, TheBrakeCountsTowardsTheDuration) {
  const Case c{{0.0, 1.8, 0.0, 0.0}, {3.0, 0.0, 0.0, 0.0}, {1.0, -1.0, 1.0, -1.0, 2.0}};
  const JerkTrajectory fastest = time_optimal_profile(c.start, c.target, c.limits);
  ASSERT_GT(fastest.brake_duration(), 0.0);
  const double asked = fastest.duration() + 1.0;
  const JerkTrajectory t = time_optimal_profile(c.start, c.target, c.limits, asked);
  EXPECT_EQ(t.brake_duration(), fastest.brake_duration());
  EXPECT_NEAR(t.duration(), asked, kDurationRoundoff * asked);
  expect_reaches_within_limits(c, t);
}

TEST(MinDuration, RefusesABadDurationNamingIt) {
  const StateLimits l{1, -1, 1, -1, 1};
  const State rest{}, there{1.0, 0.0, 0.0, 0.0};
  for (const double bad : {std::nan(""), -1.0, 2e6, std::numeric_limits<double>::infinity()}) {
    test::expect_input_error([&] { (void)time_optimal_profile(rest, there, l, bad); }, {"min_duration"});
  }
}

}  // namespace
}  // namespace takt
