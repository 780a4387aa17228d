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
