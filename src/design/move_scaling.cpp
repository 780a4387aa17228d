#include "takt/design/move_scaling.hpp"

#include <algorithm>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <cstdint>

#include "takt/coordinated/wafer_extremes.hpp"
#include "takt/error.hpp"

namespace takt {
namespace {

// Doublings allowed when bracketing the scale of a move with z moving (2^60: far past any move).
constexpr int kMaxDoublings = 60;
constexpr std::uintmax_t kMaxRootIterations = 100;
// The scale is wanted to this share; finer changes nothing a user can see.
constexpr int kScaleBits = 40;

// The least k at which the scaled move keeps z̈/k² ≥ −g/SF.
template <class Motion>
double lift_off_scale(const Motion& move) {
  const double down = std::max(0.0, -lowest_z_acceleration(move));
  return std::sqrt(down * move.wafer().safety_factor / move.wafer().gravity);
}

template <class Motion>
double margin_at_scale(const Motion& move, double k) {
  return wafer_extremes(move, move.wafer().gravity * k * k).min_margin;
}

template <class Motion>
double scale_of(const Motion& move, double floor) {
  const double sf = move.wafer().safety_factor;
  floor = std::max(floor, lift_off_scale(move));
  if (move.segments(Axis::kZ).empty()) {
    const double margin = wafer_extremes(move).min_margin;
    if (!std::isfinite(margin)) return floor;
    return std::max(floor, std::sqrt(sf / margin) * (1.0 + kSlipSlack));
  }
  const auto gap = [&](double k) { return margin_at_scale(move, k) - sf; };
  // Bracket from the estimate that ignores z's share of the normal force.
  const double level = wafer_extremes(move).min_margin;
  double start = std::isfinite(level) && level > 0.0 ? std::sqrt(sf / level) : 1.0;
  start = std::max(start, floor);
  double lo = start;
  double hi = start;
  if (gap(start) >= 0.0) {
    for (int i = 0; i < kMaxDoublings && lo > floor && gap(lo) >= 0.0; ++i) {
      hi = lo;
      lo = std::max(floor, lo / 2.0);
    }
    if (gap(lo) >= 0.0) return lo;
  } else {
    for (int i = 0; i < kMaxDoublings && gap(hi) < 0.0; ++i) {
      lo = hi;
      hi *= 2.0;
    }
    if (gap(hi) < 0.0) throw InputError("no slower run of the move keeps the wafer");
  }
  std::uintmax_t iterations = kMaxRootIterations;
  const auto [a, b] = boost::math::tools::toms748_solve(
      gap, lo, hi, boost::math::tools::eps_tolerance<double>(kScaleBits), iterations);
  (void)a;
  return b * (1.0 + kSlipSlack);
}

}  // namespace

double drive_scale(const MotionLimits& l, const MotionLimits& drive) {
  return std::max({l.velocity / drive.velocity, std::sqrt(l.acceleration / drive.acceleration),
                   std::sqrt(l.deceleration / drive.deceleration), std::cbrt(l.jerk / drive.jerk),
                   std::cbrt(l.decel_jerk / drive.decel_jerk)});
}

MotionLimits radial_slip_limits(const MotionLimits& drive, const SlipCondition& wafer) {
  MotionLimits l = drive;
  const double slip = wafer.slip_limit() / (1.0 + kSlipSlack);
  l.acceleration = std::min(l.acceleration, slip);
  l.deceleration = std::min(l.deceleration, slip);
  return l;
}

MotionLimits vertical_slip_limits(const MotionLimits& drive, const SlipCondition& wafer, bool upward) {
  MotionLimits l = drive;
  const double down = wafer.gravity / wafer.safety_factor / (1.0 + kSlipSlack);
  double& downward = upward ? l.deceleration : l.acceleration;
  downward = std::min(downward, down);
  return l;
}

double slip_scale(const Move& move, double floor) {
  return scale_of(move, floor);
}

double slip_scale(const Path& path, double floor) {
  return scale_of(path, floor);
}

}  // namespace takt
