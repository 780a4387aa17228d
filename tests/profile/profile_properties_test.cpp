// Properties every profile kind keeps over random valid inputs (rapidcheck; the case count comes from
// TAKT_RANDOM_CASES): rest to rest, the distance closes, velocity within the cruise velocity, sampled
// acceleration and jerk within the reported peaks, limits respected, and no S-curve beats the
// time-optimal profile under the same limits.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/tolerances.hpp"
#include "takt/error.hpp"
#include "takt/metrics/profile_metrics.hpp"
#include "takt/profile/scurve.hpp"
#include "takt/profile/time_optimal.hpp"
#include "takt/profile/trapezoid.hpp"
#include "takt/profile/valid_ranges.hpp"

namespace takt {
namespace {

using test::kDistanceClosure;

constexpr int kResolution = 1 << 30;
constexpr int kSamplesPerCase = 48;
// Sampled figures may exceed the exact peaks by rounding only.
constexpr double kPeakSlack = 1e-9;

double uniform(double lo, double hi) {
  return lo + (hi - lo) * double(*rc::gen::inRange(0, kResolution + 1)) / kResolution;
}
double log_uniform(double lo, double hi) {
  return std::exp(uniform(std::log(lo), std::log(hi)));
}

struct Expectation {
  double velocity;
  double max_acceleration;
  double max_deceleration;
  double max_jerk;  // +inf when unbounded
  bool accel_steps;
};

// Checks a profile against its own metrics and an outside bound on velocity, acceleration and jerk.
void check_profile(const Profile& p, const Expectation& bound) {
  const ProfileMetrics m = compute_metrics(p);
  const double T = p.duration();
  const double S = p.distance();
  RC_ASSERT(T > 0.0);
  RC_ASSERT(std::abs(m.accel_time + m.cruise_time + m.decel_time - T) <= 1e-12 * T);

  // Rest to rest.
  const State start = p.at(0.0);
  RC_ASSERT(start.position == 0.0 && start.velocity == 0.0);
  const State end = p.at(T);
  RC_ASSERT(end.position == S && end.velocity == 0.0);
  // The move's own formulas close the distance just before the end and start at rest.
  const double delta = 1e-9 * T;
  const State near_end = p.at(T - delta);
  RC_ASSERT(std::abs(near_end.position - S) <= kDistanceClosure * S + m.peak_velocity * delta * 2);
  const State near_start = p.at(delta);
  RC_ASSERT(std::abs(near_start.velocity) <= m.peak_acceleration * delta * 2 + 1e-15 * m.peak_velocity);
  if (!bound.accel_steps) {
    const double jerk_bound = std::isfinite(m.peak_jerk) ? m.peak_jerk : 0.0;
    RC_ASSERT(std::abs(near_start.acceleration) <= jerk_bound * delta * 2 + 1e-9 * m.peak_acceleration);
    RC_ASSERT(std::abs(near_end.acceleration) <= jerk_bound * delta * 2 + 1e-9 * m.peak_deceleration);
  }

  // The figures respect the outside bounds.
  RC_ASSERT(m.peak_velocity <= bound.velocity * (1 + kPeakSlack));
  RC_ASSERT(m.peak_acceleration <= bound.max_acceleration * (1 + kPeakSlack));
  RC_ASSERT(m.peak_deceleration <= bound.max_deceleration * (1 + kPeakSlack));
  RC_ASSERT(m.peak_jerk <= bound.max_jerk * (1 + kPeakSlack));

  // Samples, in order with a warm start and at random, stay within the reported peaks.
  std::vector<double> times(kSamplesPerCase);
  for (double& t : times) t = uniform(0.0, T);
  std::sort(times.begin(), times.end());
  Profile::Hint hint;
  double last_position = 0.0;
  const double accel_scale = std::max(m.peak_acceleration, m.peak_deceleration);
  for (const double t : times) {
    const State s = p.at(t, hint);
    const State r = p.at(t);
    RC_ASSERT(std::abs(s.position - r.position) <= 1e-11 * S);
    RC_ASSERT(std::abs(s.velocity - r.velocity) <= 1e-12 * m.peak_velocity);
    RC_ASSERT(s.velocity >= -1e-12 * m.peak_velocity);
    RC_ASSERT(s.velocity <= m.peak_velocity * (1 + kPeakSlack));
    // Rounding slack relative to the move's own scale: the envelope spans accelerations of 1e-12…1e9.
    RC_ASSERT(s.acceleration <= m.peak_acceleration * (1 + kPeakSlack) + test::kRoundoff * accel_scale);
    RC_ASSERT(-s.acceleration <= m.peak_deceleration * (1 + kPeakSlack) + test::kRoundoff * accel_scale);
    if (std::isfinite(m.peak_jerk)) RC_ASSERT(std::abs(s.jerk) <= m.peak_jerk * (1 + kPeakSlack));
    RC_ASSERT(s.position >= last_position - 1e-12 * S && s.position <= S * (1 + 1e-12));
    last_position = s.position;
  }
}

RampShape random_ramp(double time) {
  const int degree = 3 + 2 * *rc::gen::inRange(0, 5);
  RampShape shape{degree, time, std::vector<double>(size_t(degree - 2))};
  for (size_t i = 0; i < shape.ratios.size(); ++i) {
    shape.ratios[i] = (i == 0 || i % 2 == 1) ? uniform(0.02, 0.7) : uniform(0.0, 1.0);
  }
  return shape;
}

// The whole envelope of docs/valid-ranges.md: distances, times, velocities and limits log-uniform
// over their stated ranges. A case whose derived figures leave the envelope (a velocity or travel
// time out of range) is not one takt promises anything for, and is drawn again.
double random_distance() {
  return log_uniform(kDistanceRange.lo, kDistanceRange.hi);
}
double random_ramp_time() {
  return log_uniform(kRampTimeRange.lo, kRampTimeRange.hi);
}
bool in_range(double value, const ValidRange& r) {
  return value >= r.lo && value <= r.hi;
}

TEST(ProfileProperties, BezierProfilesAreRestToRestAndWithinTheirPeaks) {
  const bool ok = rc::check("bezier", [] {
    const double distance = random_distance();
    const bool symmetric = *rc::gen::arbitrary<bool>();
    const RampShape accel = random_ramp(random_ramp_time());
    const std::optional<RampShape> decel =
        symmetric ? std::nullopt : std::optional(random_ramp(random_ramp_time()));
    const double ramp_times = accel.time + (decel ? decel->time : accel.time);
    const double velocity = uniform(0.001, 1.0) * 2 * distance / ramp_times;
    RC_PRE(in_range(velocity, kVelocityRange) && distance / velocity < kTravelTimeRange.hi / 2);
    std::optional<BezierProfile> bezier;
    try {
      bezier.emplace(distance, velocity, accel, decel);
    } catch (const InputError&) {
      RC_DISCARD("ratios make t'(u) <= 0");
    }
    RC_ASSERT(std::abs(bezier->duration() - (ramp_times / 2 + distance / velocity)) <=
              1e-12 * bezier->duration());
    check_profile(Profile(*bezier), {velocity, INFINITY, INFINITY, INFINITY, false});
  });
  EXPECT_TRUE(ok);
}

struct RandomSCurve {
  double distance;
  double velocity;
  PiecewiseJerkProfile profile;
};

RandomSCurve random_scurve() {
  const double distance = random_distance();
  const SCurveRamp accel{random_ramp_time(), uniform(0.01, 1.0)};
  const SCurveRamp decel{random_ramp_time(), uniform(0.01, 1.0)};
  const double velocity = uniform(0.001, 1.0) * 2 * distance / (accel.time + decel.time);
  RC_PRE(in_range(velocity, kVelocityRange) && distance / velocity < kTravelTimeRange.hi / 2);
  return {distance, velocity, scurve_profile(distance, velocity, accel, decel)};
}

TEST(ProfileProperties, SCurvesAreRestToRestAndWithinTheirPeaks) {
  const bool ok = rc::check("scurve", [] {
    const RandomSCurve s = random_scurve();
    check_profile(Profile(ProfileKind::kSCurve, s.profile),
                  {s.velocity, INFINITY, INFINITY, INFINITY, false});
  });
  EXPECT_TRUE(ok);
}

MotionLimits random_limits() {
  const auto acceleration = [] { return log_uniform(kAccelerationRange.lo, kAccelerationRange.hi); };
  const auto jerk = [] { return log_uniform(kJerkRange.lo, kJerkRange.hi); };
  return {log_uniform(kVelocityRange.lo, kVelocityRange.hi), acceleration(), acceleration(), jerk(), jerk()};
}

// The limit-driven kinds: a move that would outlast the travel-time range is refused, and redrawn.
template <class Make>
PiecewiseJerkProfile within_travel_time(Make make) {
  try {
    return make();
  } catch (const InputError& e) {
    RC_PRE(std::string(e.what()).find("travel time") == std::string::npos);
    throw;
  }
}

TEST(ProfileProperties, TimeOptimalProfilesRespectTheirLimits) {
  const bool ok = rc::check("time-optimal", [] {
    const double distance = random_distance();
    const MotionLimits l = random_limits();
    const Profile p(ProfileKind::kTimeOptimal,
                    within_travel_time([&] { return time_optimal_profile(distance, l); }));
    check_profile(p, {l.velocity, l.acceleration, l.deceleration, std::max(l.jerk, l.decel_jerk), false});
    // Each ramp's jerk stays within its own limit.
    for (const auto& piece : p.piecewise()->pieces()) {
      const bool accelerating = advance(piece.entry, piece.duration / 2).acceleration > 0.0;
      const double limit = accelerating ? l.jerk : l.decel_jerk;
      RC_ASSERT(std::abs(piece.entry.jerk) <= limit * (1 + kPeakSlack) || piece.entry.jerk == 0.0);
    }
  });
  EXPECT_TRUE(ok);
}

TEST(ProfileProperties, TrapezoidsRespectTheirLimits) {
  const bool ok = rc::check("trapezoid", [] {
    const double distance = random_distance();
    const MotionLimits l = random_limits();
    const Profile p(ProfileKind::kTrapezoid,
                    within_travel_time([&] { return trapezoid_profile(distance, l); }));
    check_profile(p, {l.velocity, l.acceleration, l.deceleration, INFINITY, true});
    const double delta = 1e-9 * p.duration();
    RC_ASSERT(std::abs(p.at(p.duration() - delta).velocity) <=
              2 * l.deceleration * delta + 1e-12 * l.velocity);
  });
  EXPECT_TRUE(ok);
}

TEST(ProfileProperties, NoSCurveBeatsTheTimeOptimalProfileUnderItsOwnLimits) {
  const bool ok = rc::check("time-optimal <= scurve", [] {
    const RandomSCurve random = random_scurve();
    const PiecewiseJerkProfile& s = random.profile;
    const double distance = random.distance;
    const ProfileMetrics m = compute_metrics(Profile(ProfileKind::kSCurve, s));
    // The S-curve's own figures (ramp by ramp) are the limits; loosen them at random.
    const double accel_jerk = s.pieces()[0].entry.jerk;
    const double decel_jerk = std::abs(s.pieces()[s.pieces().size() - 1].entry.jerk);
    const MotionLimits l{m.peak_velocity * uniform(1.0, 2.0), m.peak_acceleration * uniform(1.0, 2.0),
                         m.peak_deceleration * uniform(1.0, 2.0), accel_jerk * uniform(1.0, 2.0),
                         decel_jerk * uniform(1.0, 2.0)};
    RC_PRE(in_range(l.velocity, kVelocityRange) && in_range(l.acceleration, kAccelerationRange) &&
           in_range(l.deceleration, kAccelerationRange) && in_range(l.jerk, kJerkRange) &&
           in_range(l.decel_jerk, kJerkRange));
    const PiecewiseJerkProfile best = within_travel_time([&] { return time_optimal_profile(distance, l); });
    RC_ASSERT(best.duration() <= s.duration() * (1 + 1e-12));
  });
  EXPECT_TRUE(ok);
}

}  // namespace
}  // namespace takt
