#pragma once

#include <optional>
#include <vector>

namespace takt {

/// How the axis follows the command (MATH.md §5: a P position loop on the motor encoder).
struct ServoModel {
  enum class Kind { kIdeal, kProportional } kind = Kind::kProportional;
  double position_gain = 60.0;         ///< Kp [1/s]
  double motor_time_constant = 0.005;  ///< velocity-loop / motor lag τm [s]
  double velocity_feedforward = 0.0;   ///< share of the command velocity fed forward, 0..1
};

/// One vertical mode of the end effector's tip: z″ + 2ζω z′ + ω² z = −ω²·g·a(t).
struct ArmMode {
  double frequency = 12.1;  ///< f = ω/2π [Hz]
  double damping = 0.02;    ///< ζ
  double gain = 0.0041;     ///< static tip deflection per unit axis acceleration [mm per unit/s²]
};

/// When the residual vibration counts as settled, and how it is observed.
struct SettlingSpec {
  double band = 0.05;   ///< settled while |z| ≤ band [mm]
  double window = 0.5;  ///< observed after the end of the move [s]
  int repeats = 10;     ///< noisy repeats averaged
  unsigned seed = 1;    ///< sensor noise seed
};

/// The wafer on the end effector for the stick-slip simulation (issue 3's slip model, no safety factor).
struct WaferModel {
  double friction_coefficient = 0.21;
  double mass = 0.128;  ///< [kg]
  double tilt_accel_deg = 0.0;
  double tilt_decel_deg = 0.0;
  double drag = 0.0;  ///< [N]
};

/// A robot axis, its arm and its sensor, simulated at one rate.
struct RobotModel {
  double rate = 10000.0;  ///< servo and simulation rate [Hz]
  ServoModel servo;
  std::vector<ArmMode> modes = {ArmMode{}};
  double sensor_noise = 0.002;  ///< laser sensor noise, rms [mm]
  SettlingSpec settling;
  std::optional<WaferModel> wafer;

  /// Throws InputError naming the first field out of range.
  void validate() const;
};

/// The built-in model of the paper's robot (examples/robot.toml; docs/robot-model.md says how its
/// unknowns were chosen).
[[nodiscard]] RobotModel default_robot();

}  // namespace takt
