// Known answers for the constant-jerk profiles: the paper's S-curve comparator, the time-optimal
// jerk-limited profile and the trapezoid.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "support/tolerances.hpp"
#include "takt/error.hpp"
#include "takt/metrics/profile_metrics.hpp"
#include "takt/profile/scurve.hpp"
#include "takt/profile/time_optimal.hpp"
#include "takt/profile/trapezoid.hpp"

namespace takt {
namespace {

using test::kRoundoff;

ProfileMetrics metrics_of(ProfileKind kind, const PiecewiseJerkProfile& p) {
  return compute_metrics(Profile(kind, p));
}

TEST(SCurve, PeakAccelerationAndJerkFollowFromRampTimeAndJerkFraction) {
  const double v = 748.9721, ta = 0.4554, r = 2.0 / 3.0;
  const auto p = scurve_profile(680.0, v, {ta, r});
  const ProfileMetrics m = metrics_of(ProfileKind::kSCurve, p);
  const double a = v / (ta * (1 - r / 2));
  EXPECT_NEAR(m.peak_acceleration, a, kRoundoff * a);
  EXPECT_NEAR(m.peak_deceleration, a, kRoundoff * a);
  EXPECT_NEAR(m.peak_jerk, a / (r * ta / 2), kRoundoff * a / ta);
  EXPECT_NEAR(m.peak_velocity, v, kRoundoff * v);
  EXPECT_NEAR(m.travel_time, ta + 680.0 / v, kRoundoff);  // matched to the Bezier: same T and x2
}

TEST(SCurve, AsymmetricRampsAndFullJerkFraction) {
  const auto p = scurve_profile(100.0, 50.0, {0.5, 1.0}, SCurveRamp{1.5, 0.25});
  const ProfileMetrics m = metrics_of(ProfileKind::kSCurve, p);
  EXPECT_NEAR(m.peak_acceleration, 50.0 / (0.5 * 0.5), kRoundoff * 200);  // triangular acceleration
  EXPECT_NEAR(m.peak_deceleration, 50.0 / (1.5 * 0.875), kRoundoff * 200);
  EXPECT_NEAR(m.travel_time, 1.0 + 100.0 / 50.0, kRoundoff);
  EXPECT_NEAR(p.at(p.duration() - 1e-9).position, 100.0, test::kDistanceClosure * 100.0);
}

TEST(SCurve, RejectsBadJerkFractionAndOverrun) {
  EXPECT_THAT(
      [] {
        (void)scurve_profile(100.0, 50.0, {0.5, 0.0});
      },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("accel.jerk_fraction")));
  EXPECT_THAT(
      [] {
        (void)scurve_profile(10.0, 50.0, {0.5, 0.5});
      },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("overrun")));
}

TEST(TimeOptimal, ReachesAllLimitsOnALongMove) {
  const MotionLimits l{800.0, 1709.0, 1709.0, 20000.0, 20000.0};
  const ProfileMetrics m = metrics_of(ProfileKind::kTimeOptimal, time_optimal_profile(680.0, l));
  EXPECT_NEAR(m.travel_time, 800.0 / 1709.0 + 1709.0 / 20000.0 + 680.0 / 800.0, kRoundoff);
  EXPECT_NEAR(m.peak_velocity, 800.0, kRoundoff * 800);
  EXPECT_NEAR(m.peak_acceleration, 1709.0, kRoundoff * 1709);
  EXPECT_NEAR(m.peak_jerk, 20000.0, kRoundoff * 20000);
}

TEST(TimeOptimal, ShortMoveReachesAccelerationButNotVelocity) {
  const double a = 1000.0, j = 10000.0, s = 100.0;
  // Two ramps to v cover v·(v/a + a/j) = s.
  const double v = 0.5 * a * (-a / j + std::sqrt(a * a / (j * j) + 4 * s / a));
  const ProfileMetrics m = metrics_of(ProfileKind::kTimeOptimal, time_optimal_profile(s, {1e4, a, a, j, j}));
  EXPECT_NEAR(m.peak_velocity, v, kRoundoff * v);
  EXPECT_NEAR(m.travel_time, 2 * (v / a + a / j), kRoundoff);
  EXPECT_NEAR(m.cruise_time, 0.0, kRoundoff);
}

TEST(TimeOptimal, VeryShortMoveReachesNeitherLimit) {
  const double j = 5000.0, s = 0.01;
  const ProfileMetrics m =
      metrics_of(ProfileKind::kTimeOptimal, time_optimal_profile(s, {1e4, 1e4, 1e4, j, j}));
  EXPECT_NEAR(m.travel_time, 4 * std::cbrt(s / (2 * j)), kRoundoff);
}

// Independent check: the time-optimal move is the fastest over every peak velocity v, each ramp
// taking its fastest jerk-limited time to v and the rest cruised.
double brute_force_time(double s, const MotionLimits& l) {
  auto ramp_time = [](double v, double a, double j) {
    return v * j >= a * a ? v / a + a / j : 2 * std::sqrt(v / j);
  };
  auto ramps = [&](double v) {
    return 0.5 * v * (ramp_time(v, l.acceleration, l.jerk) + ramp_time(v, l.deceleration, l.decel_jerk));
  };
  auto travel = [&](double v) {
    return ramp_time(v, l.acceleration, l.jerk) + ramp_time(v, l.deceleration, l.decel_jerk) +
           (s - ramps(v)) / v;
  };
  // The largest feasible peak velocity, by bisection on the ramps' distance.
  double lo = 0.0, hi = l.velocity;
  if (ramps(hi) > s) {
    for (int i = 0; i < 200; ++i) (ramps(0.5 * (lo + hi)) > s ? hi : lo) = 0.5 * (lo + hi);
  } else {
    lo = hi;
  }
  double best = travel(lo);
  constexpr int kGrid = 2000;
  for (int k = 1; k < kGrid; ++k) {
    const double v = lo * k / kGrid;
    best = std::min(best, travel(v));
  }
  return best;
}

TEST(TimeOptimal, AsymmetricLimitsMatchABruteForceSearch) {
  for (const auto& [s, l] : {std::pair{680.0, MotionLimits{800, 1709, 1689, 20000, 8000}},
                             std::pair{50.0, MotionLimits{800, 1709, 400, 20000, 3000}},
                             std::pair{3.0, MotionLimits{800, 1709, 900, 2000, 30000}},
                             std::pair{1.2, MotionLimits{2, 5, 1, 40, 2}}}) {
    const double t = time_optimal_profile(s, l).duration();
    EXPECT_NEAR(t, brute_force_time(s, l), 1e-6 * t) << "distance " << s;
  }
}

TEST(Trapezoid, KnownTravelTimes) {
  // Reaches the velocity limit: T = v/(2a) + v/(2d) + S/v.
  const auto p = trapezoid_profile(680.0, {800.0, 1709.0, 1689.0, 0, 0});
  EXPECT_NEAR(p.duration(), 400.0 / 1709.0 + 400.0 / 1689.0 + 680.0 / 800.0, kRoundoff);
  // Too short to reach it: T = 2·√(S/a).
  const auto q = trapezoid_profile(10.0, {800.0, 1000.0, 1000.0, 0, 0});
  EXPECT_NEAR(q.duration(), 2 * std::sqrt(10.0 / 1000.0), kRoundoff);
  EXPECT_TRUE(std::isinf(metrics_of(ProfileKind::kTrapezoid, q).peak_jerk));
}

TEST(LimitProfiles, RejectNonPositiveOrNonFiniteLimits) {
  EXPECT_THAT(
      [] {
        (void)time_optimal_profile(1.0, {1, 1, 1, 0, 1});
      },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("limits.jerk")));
  EXPECT_THAT(
      [] {
        (void)trapezoid_profile(1.0, {1, NAN, 1, 0, 0});
      },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("limits.acceleration")));
  EXPECT_THAT(
      [] {
        (void)trapezoid_profile(0.0, {1, 1, 1, 0, 0});
      },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("distance")));
}

}  // namespace
}  // namespace takt
