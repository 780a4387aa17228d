#include "takt/profile/bezier_profile.hpp"

#include <cmath>

#include "takt/error.hpp"

namespace takt {
namespace {

// Ramps that overrun the distance by less than this share are a rounding of a zero cruise.
constexpr double kCruiseRoundoff = 1e-12;

double checked_distance(double distance) {
  if (!std::isfinite(distance) || distance <= 0.0) {
    throw InputError("distance must be a finite number > 0 (got " + format_number(distance) + ")");
  }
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
}

State BezierProfile::cruise_state(double t) const {
  return {accel_.distance() + velocity() * (t - accel_.time()), velocity(), 0.0, 0.0};
}

State BezierProfile::decel_state(double u) const {
  // The decel ramp runs the ramp shape backwards from its end: σ = x1_dec − τ.
  const State s = decel_.state_at_parameter(u);
  return {distance_ - s.position, s.velocity, -s.acceleration, s.jerk};
}

State BezierProfile::at(double t) const {
  if (!(t > 0.0)) return {};
  if (!(t < duration_)) return {distance_, 0.0, 0.0, 0.0};
  if (t < accel_.time()) return accel_.state_at_parameter(accel_.parameter_at(t));
  if (t < decel_start_) return cruise_state(t);
  return decel_state(decel_.parameter_at(duration_ - t));
}

State BezierProfile::at(double t, Hint& hint) const {
  if (!(t > 0.0)) return {};
  if (!(t < duration_)) return {distance_, 0.0, 0.0, 0.0};
  if (t < accel_.time()) {
    double u;
    if (hint.accel_u >= 0.0) {
      // Predict from the last point with its slope du/dτ = 1/t′(u).
      u = accel_.parameter_at(t, hint.accel_u + (t - hint.accel_tau) / accel_.time_derivative(hint.accel_u));
    } else {
      u = accel_.parameter_at(t);
    }
    hint.accel_u = u;
    hint.accel_tau = t;
    return accel_.state_at_parameter(u);
  }
  if (t < decel_start_) return cruise_state(t);
  const double sigma = duration_ - t;
  double u;
  if (hint.decel_u >= 0.0) {
    u = decel_.parameter_at(sigma, hint.decel_u + (sigma - hint.decel_tau) / decel_.time_derivative(hint.decel_u));
  } else {
    u = decel_.parameter_at(sigma);
  }
  hint.decel_u = u;
  hint.decel_tau = sigma;
  return decel_state(u);
}

}  // namespace takt
