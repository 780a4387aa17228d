#include "takt/coordinated/move_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "takt/coordinated/wafer_extremes.hpp"
#include "takt/metrics/profile_metrics.hpp"

namespace takt {
namespace {

// An axis over its segments: from the first start to the last end, its distance the summed strokes,
// its peaks the largest of any segment (a deceleration against a segment's own direction of travel).
AxisMetrics axis_metrics(std::span<const AxisMotion> segments) {
  AxisMetrics out;
  if (segments.empty()) return out;
  out.start_time = segments.front().start_time;
  for (const AxisMotion& m : segments) {
    const ProfileMetrics p = compute_metrics(m.profile);
    const double s = std::abs(m.scale);
    out.travel_time = segments.size() == 1 ? p.travel_time : m.start_time + p.travel_time - out.start_time;
    out.distance += s * p.distance;
    out.peak_velocity = std::max(out.peak_velocity, s * p.peak_velocity);
    out.peak_acceleration = std::max(out.peak_acceleration, s * p.peak_acceleration);
    out.peak_deceleration = std::max(out.peak_deceleration, s * p.peak_deceleration);
    out.peak_jerk = std::max(out.peak_jerk, s * p.peak_jerk);
  }
  return out;
}

template <class Motion>
MoveMetrics metrics_of(const Motion& move) {
  MoveMetrics m;
  m.travel_time = move.duration();
  for (const Axis a : kAllAxes) m.axes[a] = axis_metrics(move.segments(a));
  const WaferExtremes e = wafer_extremes(move);
  m.peak_wafer_acceleration = e.peak_acceleration;
  m.peak_wafer_acceleration_time = e.peak_time;
  m.slip_limit = move.wafer().slip_limit();
  if (std::isfinite(e.min_margin)) m.min_slip_margin = e.min_margin;
  m.slip_ok = !m.min_slip_margin || *m.min_slip_margin >= move.wafer().safety_factor;
  return m;
}

}  // namespace

MoveMetrics compute_move_metrics(const Move& move) {
  return metrics_of(move);
}

MoveMetrics compute_move_metrics(const Path& path) {
  return metrics_of(path);
}

}  // namespace takt
