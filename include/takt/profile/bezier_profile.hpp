#pragma once

#include <optional>

#include "takt/profile/bezier_ramp.hpp"
#include "takt/profile/state.hpp"

namespace takt {

/// Rest-to-rest move of the paper: Bezier accel ramp, cruise at x2, Bezier decel ramp (MATH.md §1).
///
/// The decel ramp is an accel-shaped ramp run backwards in time; it has its own degree, time and
/// ratios (asymmetric) or mirrors the accel ramp (symmetric). The cruise time closes the distance:
/// T = (x1_acc + x1_dec)/2 + S/x2.
class BezierProfile {
 public:
  /// Where the last evaluation landed on each ramp, for a warm start when sampling in order.
  struct Hint {
    double accel_u = -1.0;
    double decel_u = -1.0;
    double accel_tau = 0.0;
    double decel_tau = 0.0;
  };

  /// Throws InputError when the ramps are invalid or do not fit in the distance.
  BezierProfile(double distance, double velocity, const RampShape& accel,
                const std::optional<RampShape>& decel = std::nullopt);

  [[nodiscard]] double duration() const { return duration_; }    ///< travel time T [s]
  [[nodiscard]] double distance() const { return distance_; }    ///< S [unit]
  [[nodiscard]] double velocity() const { return accel_.velocity(); }  ///< cruise velocity x2 [unit/s]
  [[nodiscard]] double cruise_time() const { return cruise_time_; }    ///< [s]
  [[nodiscard]] bool symmetric() const { return symmetric_; }
  [[nodiscard]] const BezierRamp& accel() const { return accel_; }
  [[nodiscard]] const BezierRamp& decel() const { return decel_; }

  /// State at time t [s]; before the start and after the end the move is at rest.
  [[nodiscard]] State at(double t) const;
  /// Same, warm-started from (and updating) the last evaluation.
  [[nodiscard]] State at(double t, Hint& hint) const;

 private:
  [[nodiscard]] State cruise_state(double t) const;
  [[nodiscard]] State decel_state(double u) const;

  double distance_;
  BezierRamp accel_;
  BezierRamp decel_;
  bool symmetric_;
  double cruise_time_ = 0.0;
  double decel_start_ = 0.0;
  double duration_ = 0.0;
};

}  // namespace takt
