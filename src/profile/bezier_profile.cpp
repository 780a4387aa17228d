#include "takt/profile/bezier_profile.hpp"

#include <cmath>

#include "takt/error.hpp"
#include "takt/profile/valid_ranges.hpp"

namespace takt {
namespace {

// Ramps that overrun the distance by less than this share are a rounding of a zero cruise.
constexpr double kCruiseRoundoff = 1e-12;

std::shared_ptr<const CompiledRamp> compiled(const BezierRamp& ramp) {
  std::optional<CompiledRamp> c = CompiledRamp::compile(ramp);
  return c ? std::make_shared<const CompiledRamp>(std::move(*c)) : nullptr;
}

double checked_distance(double distance) {
  require_in_range("distance", distance, kDistanceRange);
  return distance;
}

}  // namespace

BezierProfile::BezierProfile(double distance, double velocity, const RampShape& accel,
                             const std::optional<RampShape>& decel)
    : distance_(checked_distance(distance)),
      accel_(accel, velocity, "accel"),
      decel_(decel ? BezierRamp(*decel, velocity, "decel") : accel_),
      symmetric_(!decel) {
  const double ramps = accel_.distance() + decel_.distance();
  if (ramps > distance_ * (1.0 + kCruiseRoundoff)) {
    throw InputError("velocity and ramp times overrun the distance: the ramps alone cover " +
                     format_number(ramps) + " > distance " + format_number(distance_) +
                     " (need (accel.time + decel.time)·velocity/2 <= distance)");
  }
  cruise_time_ = std::max(0.0, (distance_ - ramps) / velocity);
  decel_start_ = accel_.time() + cruise_time_;
  duration_ = decel_start_ + decel_.time();
  require_in_range("travel time", duration_, kTravelTimeRange);
  accel_compiled_ = compiled(accel_);
  decel_compiled_ = symmetric_ ? accel_compiled_ : compiled(decel_);
}

}  // namespace takt
