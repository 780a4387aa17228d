#include "takt/profile/time_optimal.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "takt/error.hpp"
#include "takt/profile/valid_ranges.hpp"

namespace takt {
namespace {

constexpr int kMaxNewtonIterations = 60;
constexpr double kRelativeStep = 1e-15;

/// The fastest jerk-limited ramp from rest to velocity v: jerk phases of `jerk_time`, then a
/// constant-acceleration phase when v is large enough to reach the acceleration limit.
struct Ramp {
  double jerk_time = 0.0;
  double hold_time = 0.0;
  double peak = 0.0;  // peak acceleration [unit/s²]
  [[nodiscard]] double time() const { return 2 * jerk_time + hold_time; }
};

Ramp fastest_ramp(double v, double accel, double jerk) {
  if (v * jerk >= accel * accel) return {accel / jerk, v / accel - accel / jerk, accel};
  const double jerk_time = std::sqrt(v / jerk);
  return {jerk_time, 0.0, jerk * jerk_time};
}

// Distance of the two ramps to and from v; each ramp is point-symmetric, so it covers v·T/2.
double ramps_distance(double v, const MotionLimits& l) {
  return 0.5 * v *
         (fastest_ramp(v, l.acceleration, l.jerk).time() +
          fastest_ramp(v, l.deceleration, l.decel_jerk).time());
}

// The peak velocity v at which the ramps alone cover the distance. With w = √v and each ramp either
// reaching its acceleration limit (trapezoidal) or not (triangular), the ramps cover
// d(w) = α₄w⁴ + α₃w³ + α₂w², all α ≥ 0: convex and increasing, so Newton from above converges
// monotonically.
double peak_velocity(double distance, const MotionLimits& l) {
  const double knee_a = l.acceleration * l.acceleration / l.jerk;
  const double knee_d = l.deceleration * l.deceleration / l.decel_jerk;
  std::array<double, 3> candidates = {std::min(knee_a, knee_d), std::max(knee_a, knee_d), l.velocity};
  double lower = 0.0;
  double upper = l.velocity;
  for (const double c : candidates) {
    if (c > l.velocity) break;
    if (ramps_distance(c, l) >= distance) {
      upper = c;
      break;
    }
    lower = c;
  }
  const bool trapezoidal_a = knee_a <= lower;
  const bool trapezoidal_d = knee_d <= lower;
  double a4 = 0.0;
  double a3 = 0.0;
  double a2 = 0.0;
  if (trapezoidal_a) {
    a4 += 0.5 / l.acceleration;
    a2 += 0.5 * l.acceleration / l.jerk;
  } else {
    a3 += 1.0 / std::sqrt(l.jerk);
  }
  if (trapezoidal_d) {
    a4 += 0.5 / l.deceleration;
    a2 += 0.5 * l.deceleration / l.decel_jerk;
  } else {
    a3 += 1.0 / std::sqrt(l.decel_jerk);
  }
  // Both ramps triangular: d = α₃w³; both trapezoidal: a quadratic in v = w². Closed forms.
  if (a4 == 0.0) {
    const double w = std::cbrt(distance / a3);
    return std::clamp(w * w, lower, upper);
  }
  if (a3 == 0.0) {
    const double v = 2.0 * distance / (a2 + std::sqrt(a2 * a2 + 4.0 * a4 * distance));
    return std::clamp(v, lower, upper);
  }
  double w = std::sqrt(upper);
  for (int i = 0; i < kMaxNewtonIterations; ++i) {
    const double f = ((a4 * w + a3) * w + a2) * w * w - distance;
    const double df = ((4 * a4 * w + 3 * a3) * w + 2 * a2) * w;
    const double step = f / df;
    w -= step;
    if (std::abs(step) <= kRelativeStep * w) break;
  }
  return std::clamp(w * w, lower, upper);
}

}  // namespace

PiecewiseJerkProfile time_optimal_profile(double distance, const MotionLimits& limits) {
  require_in_range("distance", distance, kDistanceRange);
  validate(limits, true);
  // The ramps to the velocity limit, kept when they fit (the move cruises).
  Ramp up = fastest_ramp(limits.velocity, limits.acceleration, limits.jerk);
  Ramp down = fastest_ramp(limits.velocity, limits.deceleration, limits.decel_jerk);
  double v = limits.velocity;
  if (0.5 * v * (up.time() + down.time()) > distance) {
    v = peak_velocity(distance, limits);
    up = fastest_ramp(v, limits.acceleration, limits.jerk);
    down = fastest_ramp(v, limits.deceleration, limits.decel_jerk);
  }
  const double cruise = std::max(0.0, (distance - 0.5 * v * (up.time() + down.time())) / v);
  const std::array<JerkSegment, 7> segments = {{{up.jerk_time, 0.0, limits.jerk},
                                                {up.hold_time, up.peak, 0.0},
                                                {up.jerk_time, up.peak, -limits.jerk},
                                                {cruise, 0.0, 0.0},
                                                {down.jerk_time, 0.0, -limits.decel_jerk},
                                                {down.hold_time, -down.peak, 0.0},
                                                {down.jerk_time, -down.peak, limits.decel_jerk}}};
  return {distance, segments, {up.time(), cruise, down.time()}};
}

}  // namespace takt
