#include "takt/profile/synchronization.hpp"

#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "takt/error.hpp"
#include "takt/profile/time_optimal.hpp"
#include "takt/profile/trapezoid.hpp"

namespace takt {
namespace {

// The velocity limit is found to full double precision; the root finder needs far fewer steps.
constexpr std::uintmax_t kMaxRootIterations = 200;

PiecewiseJerkProfile stretched(const PiecewiseJerkProfile& p, double k) {
  std::vector<JerkSegment> segments;
  for (const PiecewiseJerkProfile::Piece& piece : p.pieces()) {
    segments.push_back(
        {piece.duration * k, piece.entry.acceleration / (k * k), piece.entry.jerk / (k * k * k)});
  }
  const Phases& ph = p.phases();
  return {p.distance(), segments, {ph.accel * k, ph.cruise * k, ph.decel * k}};
}

RampShape scaled_ramp(const BezierRamp& ramp, double k) {
  const auto ratios = ramp.ratios();
  return {ramp.degree(), ramp.time() * k, {ratios.begin(), ratios.end()}};
}

// The velocity limit under which the limit-driven profile lasts `duration`: the travel time
// T(v) = d/v + (ramp times)/2 falls strictly in v up to the profile's own peak, and T(d/duration) >
// duration, so [d/duration, velocity limit] brackets the one root (T is flat above the peak).
Profile with_velocity_for(const Profile& profile, MotionLimits limits, double duration) {
  const auto travel_time_gap = [&](double v) {
    limits.velocity = v;
    return limit_driven_profile(profile.kind(), profile.distance(), limits).duration() - duration;
  };
  const double hi = limits.velocity;
  const double lo = profile.distance() / duration;
  std::uintmax_t iterations = kMaxRootIterations;
  const auto [a, b] = boost::math::tools::toms748_solve(
      travel_time_gap, lo, hi, boost::math::tools::eps_tolerance<double>(), iterations);
  // Of the two ends, the one whose travel time is not shorter than asked.
  const double v = travel_time_gap(b) >= 0.0 ? b : a;
  limits.velocity = v;
  return limit_driven_profile(profile.kind(), profile.distance(), limits);
}

}  // namespace

Profile limit_driven_profile(ProfileKind kind, double distance, const MotionLimits& limits) {
  if (kind == ProfileKind::kTimeOptimal) return {kind, time_optimal_profile(distance, limits)};
  return {kind, trapezoid_profile(distance, limits)};
}

Profile time_scaled(const Profile& profile, double k) {
  if (const ShapedProfile* s = profile.shaped()) {
    return Profile(ShapedProfile(std::make_shared<const Profile>(time_scaled(s->base(), k)), s->shaper()));
  }
  if (const BezierProfile* b = profile.bezier()) {
    return Profile(BezierProfile(b->distance(), b->velocity() / k, scaled_ramp(b->accel(), k),
                                 scaled_ramp(b->decel(), k)));
  }
  return {profile.kind(), stretched(*profile.piecewise(), k)};
}

Profile with_travel_time(const Profile& profile, const std::optional<MotionLimits>& limits, double duration) {
  if (!(duration >= profile.duration()))
    throw InputError("cannot synchronize: the travel time asked for is shorter than the profile's own");
  if (const ShapedProfile* s = profile.shaped()) {
    // (base + span) − span may round below base: the slowest axis keeps its base as it is.
    const double base_duration = std::max(s->base().duration(), duration - s->impulses().duration());
    const Profile base = with_travel_time(s->base(), limits, base_duration);
    return Profile(ShapedProfile(std::make_shared<const Profile>(base), s->shaper()));
  }
  if (duration == profile.duration()) return profile;
  if (limit_driven(profile.kind())) {
    if (!limits)
      throw InputError("cannot synchronize a " + std::string(to_string(profile.kind())) +
                       " profile without its limits");
    return with_velocity_for(profile, *limits, duration);
  }
  return time_scaled(profile, duration / profile.duration());
}

namespace {

// One segment as its shape: the jump in acceleration at its start (a trapezoid's steps; 0 where
// the acceleration is continuous) and its jerk, which a phase's scale multiplies alike.
struct ShapeSegment {
  double duration = 0.0;
  double step = 0.0;
  double jerk = 0.0;
};

// A run of segments from rest: its velocity gain, distance, end acceleration, duration, peak |a|,
// and the segments as a profile takes them (entry accelerations).
struct PhaseRun {
  double gain = 0.0;
  double distance = 0.0;
  double end_acceleration = 0.0;
  double duration = 0.0;
  double peak_acceleration = 0.0;
  std::vector<JerkSegment> segments;
};

PhaseRun run_from_rest(const std::vector<ShapeSegment>& shape, double scale) {
  PhaseRun r;
  State s;
  for (const ShapeSegment& g : shape) {
    s.acceleration += scale * g.step;
    s.jerk = scale * g.jerk;
    r.segments.push_back({g.duration, s.acceleration, s.jerk});
    r.peak_acceleration = std::max(r.peak_acceleration, std::abs(s.acceleration));
    s = advance(s, g.duration);
    r.peak_acceleration = std::max(r.peak_acceleration, std::abs(s.acceleration));
    r.duration += g.duration;
  }
  r.gain = s.velocity;
  r.distance = s.position;
  r.end_acceleration = s.acceleration;
  return r;
}

// A phase's acceleration this small against its peak has returned to zero.
constexpr double kPhaseEndTolerance = 1e-9;
// A rescaled profile may pass the original's peaks by this share (rounding).
constexpr double kPeakRounding = 1e-12;

}  // namespace

std::optional<Profile> with_segments_on_ticks(const Profile& profile, double period) {
  const PiecewiseJerkProfile* p = profile.piecewise();
  if (p == nullptr) return std::nullopt;
  const Phases& phases = p->phases();
  const double merge = kPhaseEndTolerance * p->duration();
  std::vector<ShapeSegment> accel, decel, accel_before, decel_before;
  double cruise = 0.0, end_acceleration = 0.0;
  for (const auto& piece : p->pieces()) {
    // Each phase starts from zero acceleration: its first step is its entry acceleration.
    const bool phase_start = std::abs(piece.start - phases.accel) <= merge ||
                             std::abs(piece.start - phases.accel - phases.cruise) <= merge;
    if (phase_start) end_acceleration = 0.0;
    const ShapeSegment before{piece.duration, piece.entry.acceleration - end_acceleration, piece.entry.jerk};
    const ShapeSegment g{rounded_up_duration(piece.duration, period), before.step, before.jerk};
    end_acceleration = advance(piece.entry, piece.duration).acceleration;
    if (piece.start < phases.accel - merge) {
      accel.push_back(g);
      accel_before.push_back(before);
    } else if (piece.start < phases.accel + phases.cruise - merge) {
      cruise += g.duration;
    } else {
      decel.push_back(g);
      decel_before.push_back(before);
    }
  }
  const PhaseRun up = run_from_rest(accel, 1.0), down = run_from_rest(decel, 1.0);
  const PhaseRun up_before = run_from_rest(accel_before, 1.0), down_before = run_from_rest(decel_before, 1.0);
  // Without steps each phase must end at zero acceleration (a trapezoid's steps it down at the end).
  const auto ends_still = [&](const PhaseRun& r) {
    return p->has_acceleration_steps() ||
           std::abs(r.end_acceleration) <= kPhaseEndTolerance * r.peak_acceleration;
  };
  if (!(up.gain > 0.0 && down.gain < 0.0) || !ends_still(up) || !ends_still(down)) return std::nullopt;
  // Scaled by a = v/gain each phase reaches (or leaves) the cruise velocity v; the distance fixes v.
  const double v =
      p->distance() / (up.distance / up.gain + cruise + down.duration + down.distance / -down.gain);
  const double a = v / up.gain, d = v / -down.gain;
  std::vector<JerkSegment> segments = run_from_rest(accel, a).segments;
  if (cruise > 0.0) segments.push_back({cruise, 0.0, 0.0});
  for (const JerkSegment& g : run_from_rest(decel, d).segments) segments.push_back(g);
  const double tolerance = 1.0 + kPeakRounding;
  if (v > up_before.gain * tolerance || a * up.peak_acceleration > up_before.peak_acceleration * tolerance ||
      d * down.peak_acceleration > down_before.peak_acceleration * tolerance)
    return std::nullopt;
  return Profile(profile.kind(),
                 PiecewiseJerkProfile(p->distance(), segments, {up.duration, cruise, down.duration}));
}

double rounded_up_duration(double duration, double multiple) {
  if (!(std::isfinite(multiple) && multiple > 0.0))
    throw InputError("duration_multiple must be a finite number > 0 (got " + format_number(multiple) + ")");
  // ceil(T/S) may land one tick high when T/S rounds just above a whole number.
  const double ticks = std::ceil(duration / multiple);
  return (ticks - 1.0) * multiple >= duration ? (ticks - 1.0) * multiple : ticks * multiple;
}

Profile with_duration_multiple(const Profile& profile, const std::optional<MotionLimits>& limits,
                               double multiple) {
  return with_travel_time(profile, limits, rounded_up_duration(profile.duration(), multiple));
}

}  // namespace takt
