#include "brake.hpp"

#include <algorithm>
#include <cmath>

namespace takt::detail {
namespace {

// Each brake phase ends this much past (or short of) the instant the limit is met, so that the state
// after it lies inside the limits, not on them to rounding.
constexpr double kBrakeMargin = 2.2e-14;  // [s]

// One direction of the brake, written for a bound above: the velocity and acceleration bounds passed
// as `high` and `low` and the jerk that brakes, signed (−jerk brakes from above).
struct Side {
  double v_high, v_low, a_high, a_low, jerk;
};

double velocity_after(double v, double a, double jerk, double t) {
  return v + t * (a + 0.5 * jerk * t);
}

// The acceleration is inside; the velocity is above v_high or will pass it: lower the acceleration
// at full jerk until the velocity is back at v_high without then undershooting v_low, holding at
// a_low when that is reached first.
std::array<JerkPhase, 2> velocity_brake(double v, double a, const Side& s) {
  std::array<JerkPhase, 2> phases{{{0.0, -s.jerk}, {0.0, 0.0}}};
  const double to_a_low = (a - s.a_low) / s.jerk;
  const double to_v_high = a / s.jerk + std::sqrt(a * a + 2 * s.jerk * (v - s.v_high)) / std::abs(s.jerk);
  const double to_v_low = a / s.jerk + std::sqrt(0.5 * a * a + s.jerk * (v - s.v_low)) / std::abs(s.jerk);
  const double to_velocity = std::min(to_v_high, to_v_low);
  if (to_a_low < to_velocity) {
    const double v_at_a_low = velocity_after(v, a, -s.jerk, to_a_low);
    const double hold_to_v_high = -(v_at_a_low - s.v_high) / s.a_low;
    const double hold_to_v_low = s.a_low / (2 * s.jerk) - (v_at_a_low - s.v_low) / s.a_low;
    phases[0].duration = std::max(to_a_low - kBrakeMargin, 0.0);
    phases[1].duration = std::max(std::min(hold_to_v_high, hold_to_v_low), 0.0);
  } else {
    phases[0].duration = std::max(to_velocity - kBrakeMargin, 0.0);
  }
  return phases;
}

// The acceleration is above a_high: bring it down at full jerk, braking the velocity instead when
// it would pass v_high on the way, or holding at a_high while the velocity is still below v_low.
std::array<JerkPhase, 2> acceleration_brake(double v, double a, const Side& s) {
  const double to_a_high = (a - s.a_high) / s.jerk;
  const double v_at_a_high = velocity_after(v, a, -s.jerk, to_a_high);
  const double v_at_a_zero = velocity_after(v, a, -s.jerk, a / s.jerk);
  const bool up = s.jerk > 0.0;
  if (up ? v_at_a_zero > s.v_high : v_at_a_zero < s.v_high) return velocity_brake(v, a, s);
  std::array<JerkPhase, 2> phases{{{to_a_high + kBrakeMargin, -s.jerk}, {0.0, 0.0}}};
  if (up ? v_at_a_high < s.v_low : v_at_a_high > s.v_low) {
    const double hold_to_v_low = -(v_at_a_high - s.v_low) / s.a_high;
    const double hold_to_v_high = -s.a_high / (2 * s.jerk) - (v_at_a_high - s.v_high) / s.a_high;
    phases[1].duration = std::max(std::min(hold_to_v_low, hold_to_v_high - kBrakeMargin), 0.0);
  }
  return phases;
}

// The velocity at which the acceleration reaches zero when it is driven there at full jerk.
double velocity_at_zero_acceleration(double v, double a, double jerk) {
  return v + a * a / (2 * jerk);
}

}  // namespace

std::array<JerkPhase, 2> brake_phases(double v, double a, const StateLimits& l) {
  const Side from_above{l.v_max, l.v_min, l.a_max, l.a_min, l.j_max};
  const Side from_below{l.v_min, l.v_max, l.a_min, l.a_max, -l.j_max};
  if (a > l.a_max) return acceleration_brake(v, a, from_above);
  if (a < l.a_min) return acceleration_brake(v, a, from_below);
  const double j = l.j_max;
  if ((v > l.v_max && velocity_at_zero_acceleration(v, a, -j) > l.v_min) ||
      (a > 0.0 && velocity_at_zero_acceleration(v, a, j) > l.v_max)) {
    return velocity_brake(v, a, from_above);
  }
  if ((v < l.v_min && velocity_at_zero_acceleration(v, a, j) < l.v_max) ||
      (a < 0.0 && velocity_at_zero_acceleration(v, a, -j) < l.v_min)) {
    return velocity_brake(v, a, from_below);
  }
  return {};
}

}  // namespace takt::detail
