#pragma once

#include <optional>
#include <vector>

#include "takt/choice.hpp"
#include "takt/physics/wafer.hpp"

namespace takt {

/// How the axis follows the command (docs/method.md §5: a P position loop on the motor encoder).
struct ServoModel {
  enum class Kind { kIdeal, kProportional } kind = Kind::kProportional;
  double position_gain = 60.0;         ///< Kp [1/s]
  double motor_time_constant = 0.005;  ///< velocity-loop / motor lag τm [s]
  double velocity_feedforward = 0.0;   ///< share of the command velocity fed forward, 0..1
};

/// The servo kinds' names in a robot file: the axis follows the command exactly, or through a P loop.
inline constexpr Choices<ServoModel::Kind, 2> kServoKinds{
    {{"ideal", ServoModel::Kind::kIdeal}, {"p", ServoModel::Kind::kProportional}}};

/// The largest inertia ratio of a mode's branch: a load 1000 times the motor's is past any servo's
/// tuning range.
inline constexpr double kMaxInertiaRatio = 1000.0;

/// One vertical mode of the end effector's tip: z″ + 2ζω z′ + ω² z = −ω²·g·a(t), a the axis (motor)
/// acceleration. With an inertia ratio μ > 0 the mode sits behind a compliant transmission: it is
/// driven by the motor torque and its reaction loads the motor, which the encoder then sees
/// (docs/robot-model.md, "A mode driven by motor torque"); f and ζ stay the mode's with the axis held.
struct ArmMode {
  double frequency = 12.1;     ///< f = ω/2π with the axis held [Hz]
  double damping = 0.02;       ///< ζ
  double gain = 0.0041;        ///< static tip deflection per unit axis acceleration [mm per unit/s²]
  double inertia_ratio = 0.0;  ///< μ = J_arm / J_motor of the mode's branch; 0: a stiff transmission
};

/// When the residual vibration counts as settled, and how it is observed.
struct SettlingSpec {
  double band = 0.05;   ///< settled while |z| ≤ band [mm]
  double window = 0.5;  ///< observed after the end of the move [s]
  int repeats = 10;     ///< noisy repeats averaged
  unsigned seed = 1;    ///< sensor noise seed
};

/// A robot axis, its arm and its sensor, simulated at one rate.
struct RobotModel {
  double rate = 10000.0;  ///< servo and simulation rate [Hz]
  ServoModel servo;
  std::vector<ArmMode> modes = {ArmMode{}};
  double sensor_noise = 0.002;  ///< laser sensor noise, rms [mm]
  SettlingSpec settling;
  std::optional<Wafer> wafer;  ///< the wafer carried, for the stick-slip simulation

  /// Throws InputError naming the first field out of range.
  void validate() const;
};

/// The built-in model of the paper's robot (examples/robot.toml; docs/robot-model.md says how its
/// unknowns were chosen).
[[nodiscard]] RobotModel default_robot();

}  // namespace takt
