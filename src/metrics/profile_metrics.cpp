#include "takt/metrics/profile_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "takt/metrics/ramp_extrema.hpp"
#include "takt/metrics/shaped_peaks.hpp"

namespace takt {
namespace {

ProfileMetrics bezier_metrics(const BezierProfile& p) {
  const RampExtrema up = ramp_extrema(p.accel());
  const RampExtrema down = p.symmetric() ? up : ramp_extrema(p.decel());
  ProfileMetrics m;
  // Velocity ratios in [0, 1] keep v(u) inside the control polygon's hull: it never exceeds x2.
  m.peak_velocity = p.velocity();
  // The decel ramp runs the shape backwards, so its acceleration is the shape's negated.
  m.peak_acceleration = std::max({up.max_acceleration, -down.min_acceleration, 0.0});
  m.peak_deceleration = std::max({down.max_acceleration, -up.min_acceleration, 0.0});
  m.peak_jerk = std::max(up.max_abs_jerk, down.max_abs_jerk);
  m.accel_time = p.accel().time();
  m.cruise_time = p.cruise_time();
  m.decel_time = p.decel().time();
  return m;
}

ProfileMetrics piecewise_metrics(const PiecewiseJerkProfile& p) {
  ProfileMetrics m;
  for (const auto& piece : p.pieces()) {
    const State& a = piece.entry;
    const State b = advance(a, piece.duration);
    // The speed: a motion with boundary states may run backwards.
    m.peak_velocity = std::max({m.peak_velocity, std::abs(a.velocity), std::abs(b.velocity)});
    // Velocity is quadratic within a piece: an interior extreme where the acceleration crosses zero.
    if (a.jerk != 0.0) {
      const double tau = -a.acceleration / a.jerk;
      if (tau > 0.0 && tau < piece.duration)
        m.peak_velocity = std::max(m.peak_velocity, std::abs(advance(a, tau).velocity));
    }
    m.peak_acceleration = std::max({m.peak_acceleration, a.acceleration, b.acceleration});
    m.peak_deceleration = std::max({m.peak_deceleration, -a.acceleration, -b.acceleration});
    m.peak_jerk = std::max(m.peak_jerk, std::abs(a.jerk));
  }
  if (p.has_acceleration_steps()) m.peak_jerk = std::numeric_limits<double>::infinity();
  m.accel_time = p.phases().accel;
  m.cruise_time = p.phases().cruise;
  m.decel_time = p.phases().decel;
  m.brake_time = p.phases().brake;
  return m;
}

// A shaped profile's peaks, exact stretch by stretch; its phases from the base's and the shaper's length.
ProfileMetrics shaped_metrics(const ShapedProfile& s) {
  ProfileMetrics m;
  const ProfileMetrics base = compute_metrics(s.base());
  const ShapedPeaks peaks = shaped_peaks(s);
  m.peak_velocity = peaks.velocity;
  m.peak_acceleration = peaks.acceleration;
  m.peak_deceleration = peaks.deceleration;
  m.peak_jerk = peaks.jerk;
  if (std::isinf(base.peak_jerk)) m.peak_jerk = base.peak_jerk;
  const double added = s.impulses().duration();
  const double overlap = std::min(added, base.cruise_time);
  m.cruise_time = base.cruise_time - overlap;
  m.accel_time = base.accel_time + overlap + 0.5 * (added - overlap);
  m.decel_time = s.duration() - m.accel_time - m.cruise_time;
  return m;
}

}  // namespace

ProfileMetrics compute_metrics(const Profile& profile) {
  ProfileMetrics m = profile.bezier()   ? bezier_metrics(*profile.bezier())
                     : profile.shaped() ? shaped_metrics(*profile.shaped())
                                        : piecewise_metrics(*profile.piecewise());
  m.travel_time = profile.duration();
  m.distance = profile.distance();
  return m;
}

}  // namespace takt
