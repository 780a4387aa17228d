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

// The two ramps of a move too short to cruise.
struct PeakRamps {
  double velocity = 0.0;  // the peak velocity v
  Ramp up, down;
};

PeakRamps ramps_to(double v, const MotionLimits& l) {
  return {v, fastest_ramp(v, l.acceleration, l.jerk), fastest_ramp(v, l.deceleration, l.decel_jerk)};
}

// A triangular ramp to v = w², from w and 1/√jerk: its jerk time is w/√jerk, no root taken.
Ramp triangular_ramp(double w, double inverse_root_jerk, double jerk) {
  const double jerk_time = w * inverse_root_jerk;
  return {jerk_time, 0.0, jerk * jerk_time};
}

// The ramps at the peak velocity v at which they alone cover the distance. With w = √v and each
// ramp either reaching its acceleration limit (trapezoidal) or not (triangular), the ramps cover
// d(w) = α₄w⁴ + α₃w³ + α₂w², all α ≥ 0: convex and increasing, so Newton from above converges
// monotonically.
PeakRamps peak_ramps(double distance, const MotionLimits& l) {
  const double inverse_root_jerk_a = 1.0 / std::sqrt(l.jerk);
  const double inverse_root_jerk_d = 1.0 / std::sqrt(l.decel_jerk);
  // Below both knees (the usual short move) both ramps are triangular: d = α₃w³ with
  // α₃ = 1/√j_a + 1/√j_d. Checked against √knee = a/√j, so that no further root is taken.
  const double w_triangular = std::cbrt(distance / (inverse_root_jerk_a + inverse_root_jerk_d));
  if (w_triangular <= std::min(l.acceleration * inverse_root_jerk_a, l.deceleration * inverse_root_jerk_d)) {
    return {w_triangular * w_triangular, triangular_ramp(w_triangular, inverse_root_jerk_a, l.jerk),
            triangular_ramp(w_triangular, inverse_root_jerk_d, l.decel_jerk)};
  }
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
    a3 += inverse_root_jerk_a;
  }
  if (trapezoidal_d) {
    a4 += 0.5 / l.deceleration;
    a2 += 0.5 * l.deceleration / l.decel_jerk;
  } else {
    a3 += inverse_root_jerk_d;
  }
  // Both ramps triangular (here only at a knee, to rounding): d = α₃w³; both trapezoidal: a quadratic
  // in v = w². Closed forms.
  if (a4 == 0.0) {
    const double w = std::cbrt(distance / a3);
    return ramps_to(std::clamp(w * w, lower, upper), l);
  }
  if (a3 == 0.0) {
    const double v = 2.0 * distance / (a2 + std::sqrt(a2 * a2 + 4.0 * a4 * distance));
    return ramps_to(std::clamp(v, lower, upper), l);
  }
  double w = std::sqrt(upper);
  for (int i = 0; i < kMaxNewtonIterations; ++i) {
    const double f = ((a4 * w + a3) * w + a2) * w * w - distance;
    const double df = ((4 * a4 * w + 3 * a3) * w + 2 * a2) * w;
    const double step = f / df;
    w -= step;
    if (std::abs(step) <= kRelativeStep * w) break;
  }
  return ramps_to(std::clamp(w * w, lower, upper), l);
}

using Piece = PiecewiseJerkProfile::Piece;

// The states a ramp from rest reaches when its first jerk phase and its hold end, each advanced
// from the one before (two short steps per ramp, independent of the other ramp).
std::array<State, 2> ramp_corners(const Ramp& r, double jerk) {
  State rise = advance({0.0, 0.0, 0.0, jerk}, r.jerk_time);
  rise.acceleration = r.peak;
  rise.jerk = 0.0;
  return {rise, advance(rise, r.hold_time)};
}

// The seven pieces with their entry states: the accel ramp's from the start, the decel ramp's
// mirrored from the end (each ramp is point-symmetric and covers v·T/2), the cruise's in closed
// form. No state waits on the whole chain before it, so building a profile is a few short chains.
std::array<Piece, 7> time_optimal_pieces(double distance, double v, double cruise, const Ramp& up,
                                         const Ramp& down, const MotionLimits& l) {
  const std::array<State, 2> rise = ramp_corners(up, l.jerk), fall = ramp_corners(down, l.decel_jerk);
  const double t1 = up.jerk_time, t2 = t1 + up.hold_time, t3 = up.time(), t4 = t3 + cruise;
  const double t5 = t4 + down.jerk_time, t6 = t5 + down.hold_time;
  const auto mirrored = [distance](const State& s, double jerk) {
    return State{distance - s.position, s.velocity, -s.acceleration, jerk};
  };
  return {{{0.0, up.jerk_time, {0.0, 0.0, 0.0, l.jerk}},
           {t1, up.hold_time, rise[0]},
           {t2, up.jerk_time, {rise[1].position, rise[1].velocity, up.peak, -l.jerk}},
           {t3, cruise, {0.5 * v * up.time(), v, 0.0, 0.0}},
           {t4, down.jerk_time, {distance - 0.5 * v * down.time(), v, 0.0, -l.decel_jerk}},
           {t5, down.hold_time, mirrored(fall[1], 0.0)},
           {t6, down.jerk_time, mirrored(fall[0], l.decel_jerk)}}};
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
    const PeakRamps peak = peak_ramps(distance, limits);
    v = peak.velocity;
    up = peak.up;
    down = peak.down;
  }
  const double cruise = std::max(0.0, (distance - 0.5 * v * (up.time() + down.time())) / v);
  return {
      distance, time_optimal_pieces(distance, v, cruise, up, down, limits), {up.time(), cruise, down.time()}};
}

}  // namespace takt
