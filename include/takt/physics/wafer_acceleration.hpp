#pragma once

#include <cmath>
#include <limits>

namespace takt {

/// The horizontal acceleration of the wafer centre on a polar (R-θ) arm, in the rotating blade frame
/// (docs/method.md §13): radial a_r = r̈ − r·θ̇² (with the centripetal part) and tangential
/// a_θ = r·θ̈ + 2·ṙ·θ̇ (with the Coriolis part) [mm/s²].
struct WaferAcceleration {
  double radial = 0.0;
  double tangential = 0.0;
  /// √(a_r² + a_θ²): what friction must supply per unit mass.
  [[nodiscard]] double magnitude() const { return std::hypot(radial, tangential); }
};

/// The polar kinematics of one instant: radius r and its rates, the angle's rates.
struct PolarMotion {
  double r = 0.0;                   ///< [mm]
  double r_velocity = 0.0;          ///< ṙ [mm/s]
  double r_acceleration = 0.0;      ///< r̈ [mm/s²]
  double theta_velocity = 0.0;      ///< θ̇ [rad/s]
  double theta_acceleration = 0.0;  ///< θ̈ [rad/s²]
};

[[nodiscard]] inline WaferAcceleration wafer_acceleration(const PolarMotion& m) {
  return {m.r_acceleration - m.r * m.theta_velocity * m.theta_velocity,
          m.r * m.theta_acceleration + 2.0 * m.r_velocity * m.theta_velocity};
}

/// The safety factor friction keeps at one instant: μ·(g + z̈)/|a| (z positive up, so z̈ > 0 presses
/// the wafer on the blade). +∞ while the wafer does not accelerate horizontally; 0 once g + z̈ ≤ 0,
/// where the wafer lifts off.
[[nodiscard]] inline double slip_margin(double friction_coefficient, double gravity, double z_acceleration,
                                        double horizontal_acceleration) {
  const double normal = gravity + z_acceleration;
  if (!(normal > 0.0)) return 0.0;
  if (horizontal_acceleration == 0.0) return std::numeric_limits<double>::infinity();
  return friction_coefficient * normal / horizontal_acceleration;
}

}  // namespace takt
