#include "takt/profile/scurve.hpp"

#include <array>
#include <cmath>
#include <string>

#include "takt/error.hpp"
#include "takt/profile/valid_ranges.hpp"

namespace takt {
namespace {

constexpr double kCruiseRoundoff = 1e-12;

void check(const SCurveRamp& ramp, const std::string& field) {
  require_in_range(field + ".time", ramp.time, kRampTimeRange);
  if (!(ramp.jerk_fraction > 0.0 && ramp.jerk_fraction <= 1.0)) {
    throw InputError(field + ".jerk_fraction must lie in (0, 1] (got " + format_number(ramp.jerk_fraction) +
                     ")");
  }
}

// Jerk phases of r·T/2 at each end, constant acceleration A in between: V = A·(T − r·T/2).
void append_ramp(const SCurveRamp& ramp, double velocity, double sign, std::array<JerkSegment, 7>& out,
                 int& n) {
  const double jerk_time = 0.5 * ramp.jerk_fraction * ramp.time;
  const double peak = velocity / (ramp.time - jerk_time);
  const double jerk = peak / jerk_time;
  out[size_t(n++)] = {jerk_time, 0.0, sign * jerk};
  out[size_t(n++)] = {ramp.time - 2 * jerk_time, sign * peak, 0.0};
  out[size_t(n++)] = {jerk_time, sign * peak, -sign * jerk};
}

}  // namespace

PiecewiseJerkProfile scurve_profile(double distance, double velocity, const SCurveRamp& accel,
                                    const std::optional<SCurveRamp>& decel) {
  require_in_range("distance", distance, kDistanceRange);
  require_in_range("velocity", velocity, kVelocityRange);
  check(accel, "accel");
  const SCurveRamp down = decel.value_or(accel);
  if (decel) check(down, "decel");
  // Each ramp is point-symmetric, so it covers V·T/2.
  const double ramps = 0.5 * velocity * (accel.time + down.time);
  if (ramps > distance * (1.0 + kCruiseRoundoff)) {
    throw InputError("velocity and ramp times overrun the distance: the ramps alone cover " +
                     format_number(ramps) + " > distance " + format_number(distance) +
                     " (need (accel.time + decel.time)·velocity/2 <= distance)");
  }
  const double cruise = std::max(0.0, (distance - ramps) / velocity);
  std::array<JerkSegment, 7> segments{};
  int n = 0;
  append_ramp(accel, velocity, 1.0, segments, n);
  segments[size_t(n++)] = {cruise, 0.0, 0.0};
  append_ramp(down, velocity, -1.0, segments, n);
  return {distance, std::span(segments.data(), size_t(n)), {accel.time, cruise, down.time}};
}

}  // namespace takt
