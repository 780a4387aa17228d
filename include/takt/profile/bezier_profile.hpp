#pragma once

#include <memory>
#include <optional>

#include "takt/profile/bezier_ramp.hpp"
#include "takt/profile/compiled_ramp.hpp"
#include "takt/profile/state.hpp"

namespace takt {

/// Rest-to-rest move of the paper: Bezier accel ramp, cruise at x2, Bezier decel ramp (docs/method.md §1).
///
/// The decel ramp is an accel-shaped ramp run backwards in time; it has its own degree, time and
/// ratios (asymmetric) or mirrors the accel ramp (symmetric). The cruise time closes the distance:
/// T = (x1_acc + x1_dec)/2 + S/x2.
///
/// Evaluation at a time uses each ramp's compiled form (docs/method.md §16), within the certified
/// bounds of docs/valid-ranges.md of the exact ramp; exact_at() solves for the curve parameter and
/// stays the reference. A ramp that does not compile is evaluated exactly.
class BezierProfile {
 public:
  /// Where the last in-order evaluation landed on each ramp, compiled or exact.
  struct Hint {
    CompiledRamp::Cursor accel_piece;
    CompiledRamp::Cursor decel_piece;
    detail::RampCursor accel;
    detail::RampCursor decel;
  };

  /// Throws InputError when the ramps are invalid or do not fit in the distance.
  BezierProfile(double distance, double velocity, const RampShape& accel,
                const std::optional<RampShape>& decel = std::nullopt);

  [[nodiscard]] double duration() const { return duration_; }          ///< travel time T [s]
  [[nodiscard]] double distance() const { return distance_; }          ///< S [unit]
  [[nodiscard]] double velocity() const { return accel_.velocity(); }  ///< cruise velocity x2 [unit/s]
  [[nodiscard]] double cruise_time() const { return cruise_time_; }    ///< [s]
  [[nodiscard]] bool symmetric() const { return symmetric_; }
  [[nodiscard]] const BezierRamp& accel() const { return accel_; }
  [[nodiscard]] const BezierRamp& decel() const { return decel_; }

  /// State at time t [s]; before the start and after the end the move is at rest.
  [[nodiscard]] State at(double t) const {
    if (!(t > 0.0)) return {};
    if (!(t < duration_)) return {distance_, 0.0, 0.0, 0.0};
    // Inside the move, 0 < t < T: each ramp's time is in (0, its length].
    if (t < accel_.time()) return accel_compiled_ ? accel_compiled_->at_inside(t) : accel_.state_at_time(t);
    if (t < decel_start_) return {accel_.distance() + velocity() * (t - accel_.time()), velocity(), 0.0, 0.0};
    const double tau = duration_ - t;
    const State s = decel_compiled_ ? decel_compiled_->at_inside(tau) : decel_.state_at_time(tau);
    return {distance_ - s.position, s.velocity, -s.acceleration, s.jerk};
  }
  /// Same; the hint keeps each ramp's piece (or, evaluated exactly, its table cell) between calls in
  /// order.
  [[nodiscard]] State at(double t, Hint& hint) const {
    if (!(t > 0.0)) return {};
    if (!(t < duration_)) return {distance_, 0.0, 0.0, 0.0};
    if (t < accel_.time()) {
      return accel_compiled_ ? accel_compiled_->at_inside(t, hint.accel_piece)
                             : accel_.state_at_time(t, hint.accel);
    }
    if (t < decel_start_) return {accel_.distance() + velocity() * (t - accel_.time()), velocity(), 0.0, 0.0};
    const double tau = duration_ - t;
    const State s = decel_compiled_ ? decel_compiled_->at_inside(tau, hint.decel_piece)
                                    : decel_.state_at_time(tau, hint.decel);
    return {distance_ - s.position, s.velocity, -s.acceleration, s.jerk};
  }
  /// The compiled form of each ramp, or nullptr where a ramp is evaluated exactly.
  [[nodiscard]] const CompiledRamp* compiled_accel() const { return accel_compiled_.get(); }
  [[nodiscard]] const CompiledRamp* compiled_decel() const { return decel_compiled_.get(); }

  /// State at time t [s] from the exact ramps (the curve parameter solved at each call).
  [[nodiscard]] State exact_at(double t) const {
    if (!(t > 0.0)) return {};
    if (!(t < duration_)) return {distance_, 0.0, 0.0, 0.0};
    if (t < accel_.time()) return accel_.state_at_time(t);
    if (t < decel_start_) return {accel_.distance() + velocity() * (t - accel_.time()), velocity(), 0.0, 0.0};
    // The decel ramp runs the ramp shape backwards from its end: σ = x1_dec − τ.
    const State s = decel_.state_at_time(duration_ - t);
    return {distance_ - s.position, s.velocity, -s.acceleration, s.jerk};
  }

 private:
  double distance_;
  BezierRamp accel_;
  BezierRamp decel_;
  bool symmetric_;
  double cruise_time_ = 0.0;
  double decel_start_ = 0.0;
  double duration_ = 0.0;
  // Shared, immutable: copies of a profile stay cheap; the decel's is the accel's when symmetric.
  std::shared_ptr<const CompiledRamp> accel_compiled_;
  std::shared_ptr<const CompiledRamp> decel_compiled_;
};

}  // namespace takt
