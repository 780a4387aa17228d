#pragma once

#include "takt/profile/profile.hpp"

namespace takt {

/// Exact figures of a move (the keys of `takt evaluate`).
struct ProfileMetrics {
  double travel_time = 0.0;        ///< [s]
  double distance = 0.0;           ///< [unit]
  double peak_velocity = 0.0;      ///< max |v| [unit/s]
  double peak_acceleration = 0.0;  ///< max acceleration [unit/s²]
  double peak_deceleration = 0.0;  ///< max deceleration, a positive magnitude [unit/s²]
  double peak_jerk = 0.0;          ///< max |jerk| [unit/s³]; +inf when the acceleration steps
  double accel_time = 0.0;         ///< [s]
  double cruise_time = 0.0;        ///< [s]
  double decel_time = 0.0;         ///< [s]
  double brake_time = 0.0;         ///< [s], a start outside the limits braked back inside them first
};

[[nodiscard]] ProfileMetrics compute_metrics(const Profile& profile);

}  // namespace takt
