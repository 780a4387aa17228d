#include "takt/coordinated/move_metrics.hpp"

#include <cmath>

#include "takt/coordinated/wafer_extremes.hpp"
#include "takt/metrics/profile_metrics.hpp"

namespace takt {
namespace {

AxisMetrics axis_metrics(const AxisMotion& m) {
  const ProfileMetrics p = compute_metrics(m.profile);
  const double s = std::abs(m.scale);
  return {m.start_time,        p.travel_time,           s * p.distance,
          s * p.peak_velocity, s * p.peak_acceleration, s * p.peak_deceleration,
          s * p.peak_jerk};
}

}  // namespace

MoveMetrics compute_move_metrics(const Move& move) {
  MoveMetrics m;
  m.travel_time = move.duration();
  for (const Axis a : kAllAxes) {
    if (const AxisMotion* motion = move.axis(a)) m.axes[a] = axis_metrics(*motion);
  }
  const WaferExtremes e = wafer_extremes(move);
  m.peak_wafer_acceleration = e.peak_acceleration;
  m.peak_wafer_acceleration_time = e.peak_time;
  m.slip_limit = move.wafer().slip_limit();
  if (std::isfinite(e.min_margin)) m.min_slip_margin = e.min_margin;
  m.slip_ok = !m.min_slip_margin || *m.min_slip_margin >= move.wafer().safety_factor;
  return m;
}

}  // namespace takt
