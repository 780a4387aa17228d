// Properties every coordinated move keeps over random moves (rapidcheck; the case count comes from
// TAKT_RANDOM_CASES): profile kinds, directions, shapers, offsets and the three syncs mixed. Each
// move starts and ends exactly at its ends, keeps its sync's promise, keeps every limit-driven axis
// within its limits, and its exact wafer extremes bound every sample, recomputed from the axes.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <memory>

#include "support/polar_wafer.hpp"
#include "support/tolerances.hpp"
#include "takt/coordinated/move.hpp"
#include "takt/coordinated/wafer_extremes.hpp"
#include "takt/error.hpp"
#include "takt/metrics/profile_metrics.hpp"
#include "takt/profile/scurve.hpp"
#include "takt/profile/time_optimal.hpp"
#include "takt/profile/trapezoid.hpp"

namespace takt {
namespace {

constexpr int kResolution = 1 << 30;
constexpr int kSamplesPerCase = 32;
constexpr double kSlack = 1e-9;  // sampled figures past the exact ones: rounding only
using test::kRoundoff;           // two evaluations of one value

double uniform(double lo, double hi) {
  return lo + (hi - lo) * double(*rc::gen::inRange(0, kResolution + 1)) / kResolution;
}
double log_uniform(double lo, double hi) {
  return std::exp(uniform(std::log(lo), std::log(hi)));
}

// Each axis' scale: r and z in mm, θ in rad.
struct AxisRange {
  double lo, hi, velocity;
};
constexpr PerAxis<AxisRange> kRanges{{{{20.0, 800.0, 800.0}, {-3.2, 3.2, 4.0}, {-30.0, 30.0, 150.0}}}};

MotionLimits random_limits(Axis a) {
  const double v = kRanges[a].velocity * uniform(0.2, 1.0);
  const double acc = v * log_uniform(2.0, 20.0);
  return {v, acc, acc * uniform(0.5, 1.5), acc * log_uniform(5.0, 50.0), acc * log_uniform(5.0, 50.0)};
}

enum class Kind { kTimeOptimal, kTrapezoid, kSCurve, kBezier };

Profile random_profile(Kind kind, double distance, const MotionLimits& l) {
  switch (kind) {
    case Kind::kTimeOptimal:
      return {ProfileKind::kTimeOptimal, time_optimal_profile(distance, l)};
    case Kind::kTrapezoid:
      return {ProfileKind::kTrapezoid, trapezoid_profile(distance, l)};
    case Kind::kSCurve:
    case Kind::kBezier:
      break;
  }
  // Ramp-time kinds: ramps of 10–500 ms at a velocity whose two ramps cover at most 90 % of the move.
  const double ramp = uniform(0.01, 0.5);
  const double velocity = std::min(l.velocity, uniform(0.1, 0.9) * distance / ramp);
  if (kind == Kind::kSCurve)
    return {ProfileKind::kSCurve, scurve_profile(distance, velocity, {ramp, uniform(0.2, 1.0)})};
  return Profile(BezierProfile(distance, velocity, RampShape{3, ramp, {uniform(0.05, 0.7)}}));
}

struct RandomMove {
  MoveSpec spec;
  bool limit_driven_only = true;
};

RandomMove random_move() {
  RandomMove m;
  MoveSpec& s = m.spec;
  s.sync = *rc::gen::element(Sync::kTime, Sync::kPhase, Sync::kNone);
  const Kind phase_kind = *rc::gen::element(Kind::kTimeOptimal, Kind::kTrapezoid);
  const bool phase_shaped = *rc::gen::inRange(0, 5) == 0;
  const InputShaper phase_shaper{InputShaper::Kind::kZv, uniform(2.0, 30.0), uniform(0.0, 0.2)};
  for (const Axis a : kAllAxes) {
    s.start[a] = uniform(kRanges[a].lo, kRanges[a].hi);
    const bool moves = *rc::gen::inRange(0, 4) > 0;
    s.target[a] = moves ? uniform(kRanges[a].lo, kRanges[a].hi) : s.start[a];
    // A move shorter than a thousandth of the axis' range stands still instead (kept in valid ranges).
    if (std::abs(s.target[a] - s.start[a]) < 1e-3 * (kRanges[a].hi - kRanges[a].lo)) s.target[a] = s.start[a];
    if (!(s.target[a] != s.start[a])) continue;
    const double distance = std::abs(s.target[a] - s.start[a]);
    const MotionLimits l = random_limits(a);
    const Kind kind = s.sync == Sync::kPhase ? phase_kind
                                             : *rc::gen::element(Kind::kTimeOptimal, Kind::kTrapezoid,
                                                                 Kind::kSCurve, Kind::kBezier);
    m.limit_driven_only = m.limit_driven_only && (kind == Kind::kTimeOptimal || kind == Kind::kTrapezoid);
    Profile p = random_profile(kind, distance, l);
    const bool shaped = s.sync == Sync::kPhase ? phase_shaped : *rc::gen::inRange(0, 5) == 0;
    const InputShaper shaper = s.sync == Sync::kPhase
                                   ? phase_shaper
                                   : InputShaper{InputShaper::Kind::kZvd, uniform(2.0, 30.0), 0.05};
    if (shaped) p = Profile(ShapedProfile(std::make_shared<const Profile>(p), shaper));
    const double offset = s.sync == Sync::kNone ? uniform(0.0, 0.5) : 0.0;
    s.axes[a] = AxisSpec{p, l, offset};
  }
  return m;
}

void check_ends(const Move& move, const MoveSpec& s) {
  const MoveState first = move.at(0.0);
  const MoveState last = move.at(move.duration());
  for (const Axis a : kAllAxes) {
    RC_ASSERT(first.axes[a].position == s.start[a]);
    RC_ASSERT(first.axes[a].velocity == 0.0);
    RC_ASSERT(last.axes[a].position == s.target[a]);
    RC_ASSERT(last.axes[a].velocity == 0.0 && last.axes[a].acceleration == 0.0);
  }
}

void check_sync(const Move& move, const MoveSpec& s, const MoveState& state) {
  const double T = move.duration();
  for (const Axis a : kAllAxes) {
    const AxisMotion* m = move.axis(a);
    if (m == nullptr) continue;
    if (s.sync == Sync::kTime) RC_ASSERT(std::abs(m->profile.duration() - T) <= kRoundoff * T);
    if (s.sync == Sync::kNone) RC_ASSERT(m->start_time == s.axes[a]->offset);
  }
  if (s.sync != Sync::kPhase) return;
  double share = NAN;
  for (const Axis a : kAllAxes) {
    if (move.axis(a) == nullptr) continue;
    const double q = (state.axes[a].position - s.start[a]) / (s.target[a] - s.start[a]);
    if (std::isnan(share)) share = q;
    RC_ASSERT(std::abs(q - share) <= kSlack);
  }
}

// A limit-driven axis of time or none sync stays within the limits it was made under.
void check_limits(const Move& move, const MoveSpec& s) {
  if (s.sync == Sync::kPhase) return;
  for (const Axis a : kAllAxes) {
    const AxisMotion* m = move.axis(a);
    if (m == nullptr || m->profile.shaped() || !(m->profile.kind() == ProfileKind::kTimeOptimal)) continue;
    const ProfileMetrics pm = compute_metrics(m->profile);
    const MotionLimits& l = *s.axes[a]->limits;
    RC_ASSERT(pm.peak_velocity <= l.velocity * (1 + kSlack));
    RC_ASSERT(pm.peak_acceleration <= l.acceleration * (1 + kSlack));
    RC_ASSERT(pm.peak_deceleration <= l.deceleration * (1 + kSlack));
    RC_ASSERT(pm.peak_jerk <= std::max(l.jerk, l.decel_jerk) * (1 + kSlack));
  }
}

TEST(MoveProperties, EveryMoveKeepsItsEndsSyncLimitsAndExtremes) {
  const bool ok = rc::check("move", [] {
    const RandomMove m = random_move();
    const Move move(m.spec);
    check_ends(move, m.spec);
    check_limits(move, m.spec);
    const WaferExtremes e = wafer_extremes(move);
    // The least margin alone, most stretches skipped by their bound, is the full search's.
    const double alone = least_margin(move);
    const bool same = std::isinf(e.min_margin)
                          ? std::isinf(alone)
                          : std::abs(alone - e.min_margin) <= kRoundoff * (1.0 + e.min_margin);
    RC_ASSERT(same);
    const double mu = m.spec.wafer.friction_coefficient;
    for (int k = 0; k < kSamplesPerCase; ++k) {
      const double t = uniform(0.0, move.duration());
      const MoveState s = move.at(t);
      check_sync(move, m.spec, s);
      const double a = test::wafer_from_axes(s);
      RC_ASSERT(std::abs(s.wafer.magnitude() - a) <= kRoundoff * (1.0 + a));
      RC_ASSERT(a <= e.peak_acceleration * (1 + kSlack) + kRoundoff);
      RC_ASSERT(e.min_margin <= test::margin_from_axes(s, mu, kStandardGravityMm) * (1 + kSlack));
    }
  });
  EXPECT_TRUE(ok);
}

}  // namespace
}  // namespace takt
