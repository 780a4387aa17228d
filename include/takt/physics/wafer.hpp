#pragma once

namespace takt {

/// The safety factor on the slip thresholds when a file gives none: the paper's (§2.1.2).
inline constexpr double kDefaultSafetyFactor = 1.2;

/// The wafer on the end effector: what decides its slip thresholds (Eq 6, Eq 12–13) and what the
/// simulation carries. Used alike by the slip limits, the robot model and the study.
struct Wafer {
  double friction_coefficient = 0.21;  ///< static Coulomb μs (the paper's, measured by tilting)
  double mass = 0.128;                 ///< a 300 mm wafer [kg]
  double tilt_accel_deg = 0.0;         ///< end-effector droop θ1 before accelerating [deg]
  double tilt_decel_deg = 0.0;         ///< droop θ2 after decelerating [deg]
  double drag = 0.0;                   ///< drag force F_D along the travel [N]
};

/// The paper's wafer on its drooping end effector (Table 8).
inline constexpr Wafer kPaperWafer{.tilt_accel_deg = 0.03711, .tilt_decel_deg = 0.07433};

}  // namespace takt
