#pragma once

namespace takt {

/// Kinematic state of a 1-DoF move at one instant.
struct State {
  double position = 0.0;      ///< [unit] from the start of the move
  double velocity = 0.0;      ///< [unit/s]
  double acceleration = 0.0;  ///< [unit/s²]
  double jerk = 0.0;          ///< [unit/s³]
};

}  // namespace takt
