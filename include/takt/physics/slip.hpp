#pragma once

namespace takt {

/// Standard gravity in mm/s², for moves measured in mm.
inline constexpr double kStandardGravityMm = 9806.65;

/// Acceleration limits that keep the wafer from sliding on the end effector [unit/s²].
struct SlipLimits {
  double acceleration = 0.0;  ///< while accelerating
  double deceleration = 0.0;  ///< while decelerating (a positive magnitude)
};

/// The paper's slip limit (Eq 6): a_max = μs·g / SF, the same both ways. `gravity` in the move's
/// unit per s². Throws InputError unless μs > 0, SF ≥ 1 and gravity > 0 are finite.
[[nodiscard]] SlipLimits friction_slip_limits(double friction_coefficient, double safety_factor,
                                              double gravity = kStandardGravityMm);

/// What decides the tilted-end-effector thresholds of Eq 12–13.
struct TiltSlipModel {
  double friction_coefficient = 0.0;    ///< Coulomb μ
  double tilt_accel_deg = 0.0;          ///< end-effector droop θ1 before accelerating [deg]
  double tilt_decel_deg = 0.0;          ///< droop θ2 after decelerating [deg]
  double wafer_mass = 0.0;              ///< [kg]
  double drag = 0.0;                    ///< drag force F_D along travel [N]
  double safety_factor = 1.0;           ///< divides both thresholds
  double gravity = kStandardGravityMm;  ///< in the move's unit per s²
  double unit_per_metre = 1000.0;       ///< converts F_D/m [m/s²] to the move's unit (mm: 1000)
};

/// Eq 12–13: the wafer slips once the acceleration passes
///   a_s1 = g·(sin θ1 + μ cos θ1)/(cos θ1 − μ sin θ1) + F_D/m   (accelerating),
///   a_s2 = g·(μ cos θ2 − sin θ2)/(cos θ2 + μ sin θ2) − F_D/m   (decelerating),
/// each divided by the safety factor. Throws InputError on out-of-range input or a threshold ≤ 0.
[[nodiscard]] SlipLimits tilt_slip_limits(const TiltSlipModel& model);

}  // namespace takt
