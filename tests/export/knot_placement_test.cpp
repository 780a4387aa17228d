// Knot tables as a controller runs them: re-interpolated here with the Hermite basis functions
// (written out independently of hermite_segment), densely, against the exact profile. The tolerance
// holds between knots; velocity and acceleration stay within the exact peaks; greedy knots are
// fewer than uniform ones at the same tolerance; a period grid holds; PVAT rejects an acceleration step.
#include "takt/export/knot_placement.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

#include "support/input_error.hpp"
#include "support/paper_moves.hpp"
#include "takt/metrics/profile_metrics.hpp"
#include "takt/profile/profile.hpp"
#include "takt/profile/synchronization.hpp"
#include "takt/profile/time_optimal.hpp"

namespace takt {
namespace {

constexpr int kReinterpolationPoints = 100;  // per interval, in the independent re-interpolation

Profile table5() {
  return Profile(BezierProfile(680.0, 647.8219, {3, 1.0469, {0.4032}}));
}
using test::table9;
const MotionLimits kLimits{800.0, 1709.0, 1689.0, 20000.0, 20000.0};
Profile time_optimal() {
  return limit_driven_profile(ProfileKind::kTimeOptimal, 680.0, kLimits);
}

// The controller's interpolant at s ∈ [0, 1] of an interval of length h, by the Hermite basis
// functions (cubic: h00, h10, h01, h11; quintic: the six of position, velocity, acceleration).
State hermite(KnotInterpolation kind, const State& a, const State& b, double h, double s) {
  if (kind == KnotInterpolation::kCubicHermite) {
    const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
    const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
    const double d00 = 6 * s * s - 6 * s, d10 = 3 * s * s - 4 * s + 1, d01 = -d00, d11 = 3 * s * s - 2 * s;
    const double e00 = 12 * s - 6, e10 = 6 * s - 4, e01 = -e00, e11 = 6 * s - 2;
    return {h00 * a.position + h * h10 * a.velocity + h01 * b.position + h * h11 * b.velocity,
            (d00 * a.position + h * d10 * a.velocity + d01 * b.position + h * d11 * b.velocity) / h,
            (e00 * a.position + h * e10 * a.velocity + e01 * b.position + h * e11 * b.velocity) / (h * h),
            0.0};
  }
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  const double p0 = 1 - 10 * s3 + 15 * s4 - 6 * s5, v0 = s - 6 * s3 + 8 * s4 - 3 * s5;
  const double a0 = 0.5 * (s2 - 3 * s3 + 3 * s4 - s5), p1 = 10 * s3 - 15 * s4 + 6 * s5;
  const double v1 = -4 * s3 + 7 * s4 - 3 * s5, a1 = 0.5 * (s3 - 2 * s4 + s5);
  const double dp0 = -30 * s2 + 60 * s3 - 30 * s4, dv0 = 1 - 18 * s2 + 32 * s3 - 15 * s4;
  const double da0 = 0.5 * (2 * s - 9 * s2 + 12 * s3 - 5 * s4), dp1 = -dp0;
  const double dv1 = -12 * s2 + 28 * s3 - 15 * s4, da1 = 0.5 * (3 * s2 - 8 * s3 + 5 * s4);
  const double ep0 = -60 * s + 180 * s2 - 120 * s3, ev0 = -36 * s + 96 * s2 - 60 * s3;
  const double ea0 = 0.5 * (2 - 18 * s + 36 * s2 - 20 * s3), ep1 = -ep0;
  const double ev1 = -24 * s + 84 * s2 - 60 * s3, ea1 = 0.5 * (6 * s - 24 * s2 + 20 * s3);
  const double h2 = h * h;
  return {p0 * a.position + h * v0 * a.velocity + h2 * a0 * a.acceleration + p1 * b.position +
              h * v1 * b.velocity + h2 * a1 * b.acceleration,
          (dp0 * a.position + h * dv0 * a.velocity + h2 * da0 * a.acceleration + dp1 * b.position +
           h * dv1 * b.velocity + h2 * da1 * b.acceleration) /
              h,
          (ep0 * a.position + h * ev0 * a.velocity + h2 * ea0 * a.acceleration + ep1 * b.position +
           h * ev1 * b.velocity + h2 * ea1 * b.acceleration) /
              h2,
          0.0};
}

struct Replay {
  double position_error = 0.0;
  double max_velocity = -1e300, min_velocity = 1e300, max_acceleration = -1e300, min_acceleration = 1e300;
};

Replay replay(const Profile& p, KnotInterpolation kind, const std::vector<double>& times,
              const std::vector<State>& knots) {
  Replay r;
  for (std::size_t i = 0; i + 1 < times.size(); ++i) {
    const double h = times[i + 1] - times[i];
    for (int k = 0; k <= kReinterpolationPoints; ++k) {
      const double s = double(k) / kReinterpolationPoints;
      const State x = hermite(kind, knots[i], knots[i + 1], h, s);
      r.position_error = std::max(r.position_error, std::abs(x.position - p.at(times[i] + s * h).position));
      r.max_velocity = std::max(r.max_velocity, x.velocity);
      r.min_velocity = std::min(r.min_velocity, x.velocity);
      r.max_acceleration = std::max(r.max_acceleration, x.acceleration);
      r.min_acceleration = std::min(r.min_acceleration, x.acceleration);
    }
  }
  return r;
}

// Does a replay keep the tolerance and the exact peaks (velocity to 1e-4, acceleration to 1e-6)?
bool keeps(const Replay& r, const ProfileMetrics& m, double tolerance) {
  return r.position_error <= tolerance && r.max_velocity <= m.peak_velocity * (1 + 1e-4) &&
         r.min_velocity >= -1e-4 * m.peak_velocity &&
         r.max_acceleration <= m.peak_acceleration * (1 + 1e-6) &&
         r.min_acceleration >= -m.peak_deceleration * (1 + 1e-6);
}

// The fewest uniform intervals (knots at exact states) that keep the same conditions, up to a cap
// (uniform knots that land on a peak of the acceleration overshoot it at any count).
constexpr int kUniformCap = 300;
int uniform_intervals(const Profile& p, KnotInterpolation kind, double tolerance) {
  const ProfileMetrics m = compute_metrics(p);
  for (int n = 1; n < kUniformCap; ++n) {
    std::vector<double> times;
    std::vector<State> knots;
    for (int i = 0; i <= n; ++i) {
      times.push_back(p.duration() * i / n);
      knots.push_back(p.at(times.back()));
    }
    if (keeps(replay(p, kind, times, knots), m, tolerance)) return n;
  }
  return kUniformCap;
}

struct Case {
  const char* name;
  Profile (*make)();
  KnotInterpolation kind;
  double tolerance;
};

class KnotPlacement : public ::testing::TestWithParam<Case> {};

TEST_P(KnotPlacement, KeepsTheToleranceAndThePeaksBetweenKnots) {
  const Case c = GetParam();
  const Profile p = c.make();
  const PlacedKnots placed = place_knots(knot_source(p), {c.kind, c.tolerance});
  const KnotTable& t = placed.table;
  ASSERT_GE(t.knots(), 2u);
  EXPECT_EQ(t.times.front(), 0.0);
  EXPECT_EQ(t.times.back(), p.duration());
  EXPECT_EQ(t.lanes[0].back().position, p.distance());
  EXPECT_EQ(t.lanes[0].front().velocity, 0.0);
  EXPECT_EQ(t.lanes[0].back().velocity, 0.0);
  const Replay r = replay(p, c.kind, t.times, t.lanes[0]);
  EXPECT_LE(r.position_error, c.tolerance);
  // The dense check the sidecar states finds what the independent replay finds, to its sampling.
  EXPECT_NEAR(placed.errors.position, r.position_error, 0.2 * c.tolerance);
  const ProfileMetrics m = compute_metrics(p);
  EXPECT_TRUE(keeps(r, m, c.tolerance))
      << r.max_velocity << " " << r.min_velocity << " " << r.max_acceleration << " " << r.min_acceleration;
  const int uniform = uniform_intervals(p, c.kind, c.tolerance);
  EXPECT_LT(int(t.knots()) - 1, uniform) << c.name;
  std::cout << c.name << ": " << t.knots() << " knots (uniform: " << uniform + 1 << "), position error "
            << r.position_error << '\n';
}

INSTANTIATE_TEST_SUITE_P(
    Profiles, KnotPlacement,
    ::testing::Values(Case{"table5_pvt_1um", table5, KnotInterpolation::kCubicHermite, 1e-3},
                      Case{"table5_pvat_10um", table5, KnotInterpolation::kQuinticHermite, 1e-2},
                      Case{"table9_pvt_1um", table9, KnotInterpolation::kCubicHermite, 1e-3},
                      Case{"table9_pvt_10um", table9, KnotInterpolation::kCubicHermite, 1e-2},
                      Case{"table9_pvat_1um", table9, KnotInterpolation::kQuinticHermite, 1e-3},
                      Case{"time_optimal_pvt_1um", time_optimal, KnotInterpolation::kCubicHermite, 1e-3},
                      Case{"time_optimal_pvat_1um", time_optimal, KnotInterpolation::kQuinticHermite, 1e-3}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(KnotPlacement, TimeOptimalKnotsAreItsSegmentEndsAndExact) {
  const Profile p = time_optimal();
  const PlacedKnots placed = place_knots(knot_source(p), {KnotInterpolation::kCubicHermite, 1e-3});
  EXPECT_EQ(placed.table.knots(), p.piecewise()->pieces().size() + 1);
  EXPECT_LT(
      replay(p, KnotInterpolation::kCubicHermite, placed.table.times, placed.table.lanes[0]).position_error,
      1e-9);
}

TEST(KnotPlacement, APeriodMakesEveryIntervalAWholeNumberOfPeriods) {
  constexpr double kPeriod = 0.001;
  const Profile p = with_duration_multiple(table9(), std::nullopt, kPeriod);
  const PlacedKnots placed = place_knots(knot_source(p), {KnotInterpolation::kCubicHermite, 1e-3, kPeriod});
  const auto& times = placed.table.times;
  for (std::size_t i = 1; i < times.size(); ++i) {
    const double ticks = (times[i] - times[i - 1]) / kPeriod;
    EXPECT_NEAR(ticks, std::round(ticks), 1e-6) << i;
    EXPECT_GE(std::round(ticks), 1.0);
  }
  EXPECT_LE(replay(p, KnotInterpolation::kCubicHermite, times, placed.table.lanes[0]).position_error, 1e-3);
  // A travel time that is no whole number of periods is refused.
  test::expect_input_error(
      [&] {
        (void)place_knots(knot_source(table9()), {KnotInterpolation::kCubicHermite, 1e-3, kPeriod});
      },
      {"--period", "whole number"});
}

TEST(KnotPlacement, RefusesABadToleranceAndAPvatOfAnAccelerationStep) {
  test::expect_input_error(
      [] {
        (void)place_knots(knot_source(table9()), {KnotInterpolation::kCubicHermite, 0.0});
      },
      {"--tolerance"});
  test::expect_input_error(
      [] {
        (void)place_knots(knot_source(table9()), {KnotInterpolation::kCubicHermite, std::nan("")});
      },
      {"--tolerance"});
  const Profile trapezoid = limit_driven_profile(ProfileKind::kTrapezoid, 680.0, kLimits);
  test::expect_input_error(
      [&] {
        (void)place_knots(knot_source(trapezoid), {KnotInterpolation::kQuinticHermite, 1e-3});
      },
      {"--format", "pvt"});
}

TEST(DurationMultiple, EveryKindEndsOnATickWithinItsLimitsAtRest) {
  constexpr double kTick = 0.004;
  const MotionLimits limits = kLimits;
  for (const Profile& p :
       {table9(), time_optimal(), limit_driven_profile(ProfileKind::kTrapezoid, 680.0, limits)}) {
    const Profile q =
        with_duration_multiple(p, limit_driven(p.kind()) ? std::optional(limits) : std::nullopt, kTick);
    const double ticks = q.duration() / kTick;
    EXPECT_NEAR(ticks, std::round(ticks), 1e-9);
    EXPECT_GE(q.duration(), p.duration());
    EXPECT_LT(q.duration(), p.duration() + kTick + 1e-12);
    EXPECT_NEAR(q.at(q.duration()).position, p.distance(), 1e-9);
    EXPECT_EQ(q.at(q.duration()).velocity, 0.0);
    const ProfileMetrics m = compute_metrics(q), m0 = compute_metrics(p);
    EXPECT_LE(m.peak_velocity, m0.peak_velocity * (1 + 1e-12));
    EXPECT_LE(m.peak_acceleration, m0.peak_acceleration * (1 + 1e-12));
    EXPECT_LE(m.peak_deceleration, m0.peak_deceleration * (1 + 1e-12));
  }
  // Already on a tick: unchanged.
  EXPECT_EQ(rounded_up_duration(1.5, 0.5), 1.5);
  EXPECT_EQ(rounded_up_duration(1.25, 0.5), 1.5);
  test::expect_input_error([] { (void)rounded_up_duration(1.0, 0.0); }, {"duration_multiple", "> 0"});
}

TEST(SegmentsOnTicks, EverySegmentEndOnATickTheDistanceAtRestWithinThePeaksAndAnExactTable) {
  constexpr double kTick = 0.001;
  for (const ProfileKind kind : {ProfileKind::kTimeOptimal, ProfileKind::kTrapezoid}) {
    const Profile p = limit_driven_profile(kind, 680.0, kLimits);
    const std::optional<Profile> q = with_segments_on_ticks(p, kTick);
    ASSERT_TRUE(q.has_value());
    for (const auto& piece : q->piecewise()->pieces()) {
      EXPECT_NEAR(piece.start / kTick, std::round(piece.start / kTick), 1e-9);
      EXPECT_NEAR(piece.duration / kTick, std::round(piece.duration / kTick), 1e-9);
    }
    EXPECT_GE(q->duration(), p.duration());
    EXPECT_LE(q->duration(), p.duration() + 7 * kTick);
    const State end = q->at(q->duration() * (1 - 1e-15));
    EXPECT_NEAR(end.position, 680.0, 1e-9);
    EXPECT_NEAR(end.velocity, 0.0, 1e-9);
    const ProfileMetrics m = compute_metrics(*q), m0 = compute_metrics(p);
    EXPECT_LE(m.peak_velocity, m0.peak_velocity * (1 + 1e-12));
    EXPECT_LE(m.peak_acceleration, m0.peak_acceleration * (1 + 1e-12));
    EXPECT_LE(m.peak_deceleration, m0.peak_deceleration * (1 + 1e-12));
    if (kind == ProfileKind::kTimeOptimal) EXPECT_LE(m.peak_jerk, m0.peak_jerk * (1 + 1e-12));
    const PlacedKnots placed = place_knots(knot_source(*q), {KnotInterpolation::kCubicHermite, 1e-3, kTick});
    EXPECT_EQ(placed.table.knots(), q->piecewise()->pieces().size() + 1);
    EXPECT_LT(replay(*q, KnotInterpolation::kCubicHermite, placed.table.times, placed.table.lanes[0])
                  .position_error,
              1e-9);
  }
  EXPECT_FALSE(with_segments_on_ticks(table9(), kTick).has_value());
}

}  // namespace
}  // namespace takt
