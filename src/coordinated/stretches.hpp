#pragma once

// What the exact searches over a move or a path share (wafer_extremes.cpp, motor_extremes.cpp):
// the stretches between all axes' breakpoints, and whether every axis is a cubic in one of them.

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "takt/coordinated/move.hpp"
#include "takt/profile/breakpoints.hpp"

namespace takt {

// Points per smooth stretch where a Bezier axis moves, before each local extreme is refined.
inline constexpr int kScanPoints = 64;
// Brent's method locates an extreme to √ε in t, which gives its value to rounding.
inline constexpr int kBrentBits = std::numeric_limits<double>::digits / 2;
inline constexpr std::uintmax_t kMaxBrentIterations = 100;

// Is the profile's position a cubic in t near t (a constant-jerk piece, a Bezier profile's rest or
// cruise), rather than inside a Bezier ramp, whose time is a polynomial of its own parameter?
inline bool cubic_near(const Profile& p, double t) {
  if (const ShapedProfile* s = p.shaped()) {
    for (int i = 0; i < s->impulses().count; ++i) {
      if (!cubic_near(s->base(), t - s->impulses().time[std::size_t(i)])) return false;
    }
    return true;
  }
  const BezierProfile* b = p.bezier();
  if (b == nullptr) return true;
  const bool in_accel = t > 0.0 && t < b->accel().time();
  const bool in_decel = t > b->accel().time() + b->cruise_time() && t < b->duration();
  return !in_accel && !in_decel;
}

template <class Motion>
bool cubic_stretch(const Motion& motion, double t) {
  for (const Axis a : kAllAxes) {
    for (const AxisMotion& m : motion.segments(a)) {
      if (!cubic_near(m.profile, t - m.start_time)) return false;
    }
  }
  return true;
}

// The times where some axis' formula changes, from 0 to the motion's end, ascending and distinct:
// between two neighbours every axis is smooth.
template <class Motion>
std::vector<double> stretch_breaks(const Motion& motion) {
  std::vector<double> breaks{0.0, motion.duration()};
  for (const Axis a : kAllAxes) {
    for (const AxisMotion& m : motion.segments(a)) add_breakpoints(m.profile, m.start_time, breaks);
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  return breaks;
}

// Calls cubic(a, b) for each stretch [a, b] of the motion where every axis is a cubic in t, and
// scanned(a, b) for each of the others (where a Bezier ramp moves), in time order.
template <class Motion, class Cubic, class Scanned>
void for_each_stretch(const Motion& motion, const Cubic& cubic, const Scanned& scanned) {
  const std::vector<double> breaks = stretch_breaks(motion);
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double a = std::max(0.0, breaks[i]);
    const double b = std::min(motion.duration(), breaks[i + 1]);
    if (!(b > a)) continue;
    if (cubic_stretch(motion, 0.5 * (a + b))) {
      cubic(a, b);
    } else {
      scanned(a, b);
    }
  }
}

}  // namespace takt
