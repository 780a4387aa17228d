// Coordinated R-θ-Z moves against independent derivations: a pure rotation is r·√(α² + ω⁴) (the
// one-axis rotary check), a pure radial move |r̈|, z changes only the margin; the synchronizations
// keep their promises (end together within the limits, a straight line, offsets); the exact peak and
// margin agree with a dense bracketed search and bound every sample.
#include "takt/coordinated/move.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "support/dense_search.hpp"
#include "support/input_error.hpp"
#include "support/paper_moves.hpp"
#include "support/polar_wafer.hpp"
#include "support/tolerances.hpp"
#include "takt/coordinated/move_metrics.hpp"
#include "takt/coordinated/wafer_extremes.hpp"
#include "takt/metrics/profile_metrics.hpp"
#include "takt/metrics/rotary_acceleration.hpp"
#include "takt/profile/scurve.hpp"
#include "takt/profile/time_optimal.hpp"
#include "takt/profile/trapezoid.hpp"

namespace takt {
namespace {

constexpr double kExactAgreement = 1e-9;  // the "found to 1e-9 relative"
using test::kRoundoff;
constexpr int kDensePoints = 200000;
using test::kPaperFriction;
constexpr double kG = kStandardGravityMm;

AxisSpec time_optimal(double distance, const MotionLimits& l, double offset = 0.0) {
  return {Profile(ProfileKind::kTimeOptimal, time_optimal_profile(distance, l)), l, offset};
}
AxisSpec trapezoid(double distance, const MotionLimits& l) {
  return {Profile(ProfileKind::kTrapezoid, trapezoid_profile(distance, l)), l, 0.0};
}
AxisSpec bezier(double distance, double velocity, double ramp_time, double offset = 0.0) {
  return {Profile(BezierProfile(distance, velocity, RampShape{5, ramp_time, {0.2, 0.3, 0.6}})), std::nullopt,
          offset};
}
AxisSpec shaped(AxisSpec axis, double frequency) {
  const InputShaper shaper{InputShaper::Kind::kZvd, frequency, 0.05};
  axis.profile = Profile(ShapedProfile(std::make_shared<const Profile>(axis.profile), shaper));
  return axis;
}

const MotionLimits kRadial{800.0, 3000.0, 2500.0, 30000.0, 20000.0};
const MotionLimits kRotary{3.0, 8.0, 7.0, 80.0, 60.0};
const MotionLimits kVertical{100.0, 1000.0, 1000.0, 20000.0, 20000.0};

MoveSpec polar(double r0, double r1, double th0, double th1, double z0, double z1, Sync sync = Sync::kTime) {
  MoveSpec s;
  s.start[Axis::kR] = r0, s.target[Axis::kR] = r1;
  s.start[Axis::kTheta] = th0, s.target[Axis::kTheta] = th1;
  s.start[Axis::kZ] = z0, s.target[Axis::kZ] = z1;
  s.sync = sync;
  return s;
}

using test::wafer_from_axes;

double margin_from_axes(const MoveState& s) {
  return test::margin_from_axes(s, kPaperFriction, kG);
}

TEST(Move, PureRotationIsRadiusTimesTheRotaryPeak) {
  MoveSpec spec = polar(500.0, 500.0, 0.0, 1.2, 0.0, 0.0);
  spec.axes[Axis::kTheta] = bezier(1.2, 2.0, 0.5);
  const Move move(spec);
  const BezierProfile& b = *spec.axes[Axis::kTheta]->profile.bezier();
  const double per_radius =
      std::max(ramp_peak_rotary_acceleration(b.accel()), ramp_peak_rotary_acceleration(b.decel()));
  EXPECT_NEAR(wafer_extremes(move).peak_acceleration, 500.0 * per_radius,
              kExactAgreement * 500.0 * per_radius);

  // A time-optimal rotation: against a dense search over the θ profile on its own.
  spec.axes[Axis::kTheta] = time_optimal(1.2, kRotary);
  const Move to(spec);
  const Profile& p = spec.axes[Axis::kTheta]->profile;
  const auto rotary = [&](double t) {
    const State s = p.at(t);
    return 500.0 * std::hypot(s.acceleration, s.velocity * s.velocity);
  };
  const double dense = test::dense_max(rotary, 0.0, p.duration(), kDensePoints).value;
  EXPECT_NEAR(wafer_extremes(to).peak_acceleration, dense, kExactAgreement * dense);
}

TEST(Move, PureRadialMoveIsItsPeakAcceleration) {
  MoveSpec spec = polar(660.0, 300.0, 0.3, 0.3, 0.0, 0.0);
  spec.axes[Axis::kR] = time_optimal(360.0, kRadial);
  const MoveMetrics m = compute_move_metrics(Move(spec));
  const ProfileMetrics r = compute_metrics(spec.axes[Axis::kR]->profile);
  const double peak = std::max(r.peak_acceleration, r.peak_deceleration);
  EXPECT_NEAR(m.peak_wafer_acceleration, peak, kRoundoff * peak);
  EXPECT_NEAR(*m.min_slip_margin, kPaperFriction * kG / peak, kExactAgreement);
  EXPECT_EQ(m.axes[Axis::kR].distance, 360.0);
  EXPECT_EQ(m.axes[Axis::kTheta].travel_time, 0.0);
}

TEST(Move, VerticalMotionChangesOnlyTheMargin) {
  MoveSpec flat = polar(660.0, 300.0, 0.0, 0.0, 0.0, 0.0, Sync::kNone);
  flat.axes[Axis::kR] = time_optimal(360.0, kRadial);
  MoveSpec lowered = flat;
  lowered.target[Axis::kZ] = -10.0;  // down while r accelerates hardest: less normal force
  lowered.axes[Axis::kZ] = time_optimal(10.0, kVertical);
  const Move a(flat);
  const Move b(lowered);
  for (int k = 1; k < 400; ++k) {
    const double t = a.duration() * k / 400.0;
    const MoveState sa = a.at(t);
    const MoveState sb = b.at(t);
    EXPECT_NEAR(sa.wafer.magnitude(), sb.wafer.magnitude(), kRoundoff * (1 + sa.wafer.magnitude()));
    if (sa.wafer.magnitude() == 0.0) continue;  // cruising: both margins infinite
    EXPECT_NEAR(margin_from_axes(sb) / margin_from_axes(sa), (kG + sb.axes[Axis::kZ].acceleration) / kG,
                kRoundoff);
  }
  const MoveMetrics ma = compute_move_metrics(a);
  const MoveMetrics mb = compute_move_metrics(b);
  EXPECT_NEAR(ma.peak_wafer_acceleration, mb.peak_wafer_acceleration, kRoundoff * ma.peak_wafer_acceleration);
  EXPECT_LT(*mb.min_slip_margin, *ma.min_slip_margin);

  MoveSpec z_only = polar(400.0, 400.0, 0.0, 0.0, 0.0, -10.0);
  z_only.axes[Axis::kZ] = time_optimal(10.0, kVertical);
  const MoveMetrics z = compute_move_metrics(Move(z_only));
  EXPECT_EQ(z.peak_wafer_acceleration, 0.0);
  EXPECT_FALSE(z.min_slip_margin.has_value());
  EXPECT_TRUE(z.slip_ok);
}

TEST(Move, LiftOffIsAZeroMargin) {
  MoveSpec spec = polar(400.0, 300.0, 0.0, 0.0, 0.0, -50.0);
  spec.axes[Axis::kR] = time_optimal(100.0, kRadial);
  spec.axes[Axis::kZ] = time_optimal(50.0, {500.0, 20000.0, 20000.0, 1e6, 1e6});
  spec.sync = Sync::kNone;
  EXPECT_EQ(*compute_move_metrics(Move(spec)).min_slip_margin, 0.0);
}

TEST(Move, TimeSyncEndsEveryAxisTogetherWithinItsLimits) {
  MoveSpec spec = polar(660.0, 350.0, 0.0, 1.5707963267948966, 0.0, 8.0);
  spec.axes[Axis::kR] = time_optimal(310.0, kRadial);
  spec.axes[Axis::kTheta] = bezier(1.5707963267948966, 2.0, 0.4);
  spec.axes[Axis::kZ] = trapezoid(8.0, kVertical);
  const Move move(spec);
  const double T = move.duration();
  for (const Axis a : kAllAxes)
    EXPECT_NEAR(move.axis(a)->profile.duration(), T, kRoundoff * T) << to_string(a);
  const ProfileMetrics r = compute_metrics(move.axis(Axis::kR)->profile);
  EXPECT_LE(r.peak_velocity, kRadial.velocity);
  EXPECT_LE(r.peak_acceleration, kRadial.acceleration * (1 + kRoundoff));
  EXPECT_LE(r.peak_jerk, kRadial.jerk * (1 + kRoundoff));
  const ProfileMetrics z = compute_metrics(move.axis(Axis::kZ)->profile);
  EXPECT_LE(z.peak_acceleration, kVertical.acceleration * (1 + kRoundoff));
  // The Bezier axis is its own profile run slower: velocity · T0/T.
  const double t0 = spec.axes[Axis::kTheta]->profile.duration();
  EXPECT_NEAR(compute_metrics(move.axis(Axis::kTheta)->profile).peak_velocity, 2.0 * t0 / T, 1e-12);
  // A shaper keeps its impulse times: the base shortens by the shaper's span.
  spec.axes[Axis::kZ] = shaped(time_optimal(8.0, kVertical), 20.0);
  const Move shaped_move(spec);
  const ShapedProfile* s = shaped_move.axis(Axis::kZ)->profile.shaped();
  ASSERT_NE(s, nullptr);
  EXPECT_NEAR(s->duration(), shaped_move.duration(), kRoundoff * T);
  EXPECT_EQ(s->impulses().duration(), shaper_impulses(s->shaper()).duration());
}

TEST(Move, PhaseSyncMovesOnAStraightLine) {
  MoveSpec spec = polar(660.0, 350.0, 0.5, -1.0, 0.0, 8.0, Sync::kPhase);
  spec.axes[Axis::kR] = time_optimal(310.0, kRadial);
  spec.axes[Axis::kTheta] = time_optimal(1.5, kRotary);
  spec.axes[Axis::kZ] = time_optimal(8.0, kVertical);
  const Move move(spec);
  for (int k = 0; k <= 1000; ++k) {
    const MoveState s = move.at(move.duration() * k / 1000.0);
    const auto share = [&](Axis a) {
      return (s.axes[a].position - spec.start[a]) / (spec.target[a] - spec.start[a]);
    };
    EXPECT_NEAR(share(Axis::kR), share(Axis::kTheta), kRoundoff);
    EXPECT_NEAR(share(Axis::kR), share(Axis::kZ), kRoundoff);
  }
  // Each axis within its own limits, and one of them at a limit (the path is time-optimal).
  bool at_limit = false;
  for (const Axis a : kAllAxes) {
    const MotionLimits& l = *spec.axes[a]->limits;
    const MoveMetrics m = compute_move_metrics(move);
    EXPECT_LE(m.axes[a].peak_velocity, l.velocity * (1 + kRoundoff));
    EXPECT_LE(m.axes[a].peak_acceleration, l.acceleration * (1 + kRoundoff));
    EXPECT_LE(m.axes[a].peak_jerk, l.jerk * (1 + kRoundoff));
    at_limit = at_limit || std::abs(m.axes[a].peak_acceleration - l.acceleration) < 1e-9 * l.acceleration;
  }
  EXPECT_TRUE(at_limit);
}

TEST(Move, NoSyncStartsEachAxisAtItsOffset) {
  MoveSpec spec = polar(660.0, 300.0, 0.0, 3.0, 0.0, 0.0, Sync::kNone);
  spec.axes[Axis::kR] = time_optimal(360.0, kRadial);
  spec.axes[Axis::kTheta] = time_optimal(3.0, kRotary, 0.4);
  const Move move(spec);
  EXPECT_EQ(move.at(0.39).axes[Axis::kTheta].position, 0.0);
  EXPECT_GT(move.at(0.41).axes[Axis::kTheta].position, 0.0);
  EXPECT_DOUBLE_EQ(move.duration(), 0.4 + spec.axes[Axis::kTheta]->profile.duration());
  const MoveState end = move.at(move.duration());
  for (const Axis a : kAllAxes) {
    EXPECT_EQ(end.axes[a].position, spec.target[a]);
    EXPECT_EQ(end.axes[a].velocity, 0.0);
  }
}

TEST(Move, EvaluationAgreesWithTheAxisProfiles) {
  MoveSpec spec = polar(600.0, 200.0, 1.0, -0.5, 5.0, 0.0, Sync::kNone);
  spec.axes[Axis::kR] = time_optimal(400.0, kRadial, 0.1);
  spec.axes[Axis::kTheta] = bezier(1.5, 2.5, 0.3, 0.2);
  spec.axes[Axis::kZ] = shaped(time_optimal(5.0, kVertical), 15.0);
  const Move move(spec);
  for (int k = 0; k <= 500; ++k) {
    const double t = move.duration() * k / 500.0;
    const MoveState s = move.at(t);
    for (const Axis a : kAllAxes) {
      const AxisSpec& axis = *spec.axes[a];
      const double sign = spec.target[a] > spec.start[a] ? 1.0 : -1.0;
      const State p = axis.profile.at(t - axis.offset);
      const double scale = std::abs(spec.target[a] - spec.start[a]) + std::abs(spec.start[a]);
      EXPECT_NEAR(s.axes[a].position, spec.start[a] + sign * p.position, kRoundoff * scale);
      EXPECT_NEAR(s.axes[a].velocity, sign * p.velocity, kRoundoff * scale * 100);
    }
    EXPECT_NEAR(s.wafer.magnitude(), wafer_from_axes(s), kRoundoff * (1 + s.wafer.magnitude()));
  }
}

// The exact search against the dense one, on moves of every kind of stretch.
void expect_exact_extremes(const Move& move) {
  const WaferExtremes e = wafer_extremes(move);
  const auto acc = [&](double t) { return wafer_from_axes(move.at(t)); };
  const auto low = [&](double t) { return -margin_from_axes(move.at(t)); };
  const test::DenseMax dense = test::dense_max(acc, 0.0, move.duration(), kDensePoints);
  EXPECT_NEAR(e.peak_acceleration, dense.value, kExactAgreement * dense.value);
  EXPECT_GE(e.peak_acceleration, dense.value * (1 - kRoundoff));
  EXPECT_NEAR(acc(e.peak_time), e.peak_acceleration, kExactAgreement * e.peak_acceleration);
  const test::DenseMax least = test::dense_max(low, 0.0, move.duration(), kDensePoints);
  EXPECT_NEAR(e.min_margin, -least.value, kExactAgreement * e.min_margin);
  EXPECT_LE(e.min_margin, -least.value * (1 + kRoundoff));
}

TEST(Move, ExactExtremesAgreeWithADenseSearch) {
  MoveSpec spec = polar(660.0, 350.0, 0.0, 1.5707963267948966, 0.0, 8.0);
  spec.axes[Axis::kR] = time_optimal(310.0, kRadial);
  spec.axes[Axis::kTheta] = time_optimal(1.5707963267948966, kRotary);
  spec.axes[Axis::kZ] = time_optimal(8.0, kVertical);
  expect_exact_extremes(Move(spec));
  spec.sync = Sync::kNone;
  spec.axes[Axis::kTheta] = time_optimal(1.5707963267948966, kRotary, 0.3);
  spec.axes[Axis::kZ] = shaped(time_optimal(8.0, kVertical), 12.0);
  expect_exact_extremes(Move(spec));
  spec.axes[Axis::kR] = bezier(310.0, 500.0, 0.4, 0.05);
  spec.axes[Axis::kZ] = trapezoid(8.0, kVertical);
  expect_exact_extremes(Move(spec));
  spec.axes[Axis::kR] = {Profile(ProfileKind::kSCurve, scurve_profile(310.0, 600.0, {0.3, 0.5})),
                         std::nullopt, 0.0};
  expect_exact_extremes(Move(spec));
}

TEST(Move, RejectsWhatCannotBeSynchronized) {
  MoveSpec spec = polar(660.0, 350.0, 0.0, 1.0, 0.0, 0.0);
  spec.axes[Axis::kR] = time_optimal(310.0, kRadial);
  spec.axes[Axis::kTheta] = time_optimal(1.0, kRotary, 0.2);
  test::expect_input_error([&] { (void)Move(spec); }, {"axis.theta.offset", "sync = \"none\""});
  spec.axes[Axis::kTheta] = bezier(1.0, 2.0, 0.3);
  spec.sync = Sync::kPhase;
  test::expect_input_error([&] { (void)Move(spec); }, {"sync = \"phase\"", "axis.theta is bezier"});
  spec.sync = Sync::kTime;
  spec.axes[Axis::kTheta].reset();
  test::expect_input_error([&] { (void)Move(spec); }, {"axis.theta is missing"});
  spec.start[Axis::kR] = -1.0;
  test::expect_input_error([&] { (void)Move(spec); }, {"start.r", ">= 0"});
  MoveSpec wrong = polar(660.0, 350.0, 0.0, 0.0, 0.0, 0.0);
  wrong.axes[Axis::kR] = time_optimal(300.0, kRadial);
  test::expect_input_error([&] { (void)Move(wrong); }, {"axis.r", "|target − start| = 310"});
  wrong.axes[Axis::kR] = time_optimal(310.0, kRadial);
  wrong.wafer.safety_factor = 0.5;
  test::expect_input_error([&] { (void)Move(wrong); }, {"wafer.safety_factor"});
}

}  // namespace
}  // namespace takt
