#include "takt/export/hermite_segment.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <tuple>

#include "takt/math/interval_roots.hpp"
#include "takt/math/polynomial.hpp"

namespace takt {

HermiteSegment hermite_segment(KnotInterpolation interpolation, const State& from, const State& to,
                               double duration) {
  if (!(duration > 0.0)) throw std::invalid_argument("hermite_segment: duration must be > 0");
  const double h = duration;
  const double d = to.position - from.position;
  HermiteSegment s{.duration = h};
  s.c[0] = from.position;
  s.c[1] = from.velocity;
  if (interpolation == KnotInterpolation::kCubicHermite) {
    s.c[2] = (3.0 * d - h * (2.0 * from.velocity + to.velocity)) / (h * h);
    s.c[3] = (-2.0 * d + h * (from.velocity + to.velocity)) / (h * h * h);
    return s;
  }
  // The quintic matching position, velocity and acceleration at both ends.
  const double h2 = h * h;
  s.c[2] = 0.5 * from.acceleration;
  s.c[3] = (20.0 * d - h * (8.0 * to.velocity + 12.0 * from.velocity) -
            h2 * (3.0 * from.acceleration - to.acceleration)) /
           (2.0 * h2 * h);
  s.c[4] = (-30.0 * d + h * (14.0 * to.velocity + 16.0 * from.velocity) +
            h2 * (3.0 * from.acceleration - 2.0 * to.acceleration)) /
           (2.0 * h2 * h2);
  s.c[5] = (12.0 * d - 6.0 * h * (to.velocity + from.velocity) + h2 * (to.acceleration - from.acceleration)) /
           (2.0 * h2 * h2 * h);
  return s;
}

namespace {

// The least and greatest value of p over [0, h]: at the ends or where p′ vanishes.
std::pair<double, double> range_of(const Polynomial& p, double h) {
  double lo = std::min(p(0.0), p(h));
  double hi = std::max(p(0.0), p(h));
  for (const double x : interval_roots(p.derivative(), 0.0, h)) {
    lo = std::min(lo, p(x));
    hi = std::max(hi, p(x));
  }
  return {lo, hi};
}

}  // namespace

SegmentExtremes segment_extremes(const HermiteSegment& segment) {
  // A cubic's c4 = c5 = 0: its polynomials keep their true degrees.
  const std::size_t terms = segment.c[4] == 0.0 && segment.c[5] == 0.0 ? 4 : 6;
  const Polynomial position(std::span<const double>(segment.c.data(), terms));
  const Polynomial velocity = position.derivative();
  const Polynomial acceleration = velocity.derivative();
  const Polynomial jerk = acceleration.derivative();
  const double h = segment.duration;
  SegmentExtremes e;
  std::tie(e.min_velocity, e.max_velocity) = range_of(velocity, h);
  std::tie(e.min_acceleration, e.max_acceleration) = range_of(acceleration, h);
  const auto [jerk_lo, jerk_hi] = range_of(jerk, h);
  e.max_abs_jerk = std::max(std::abs(jerk_lo), std::abs(jerk_hi));
  return e;
}

}  // namespace takt
