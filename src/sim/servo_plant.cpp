#include "takt/sim/servo_plant.hpp"

#include <numbers>

namespace takt {

// A mode's state is its transmission's twist q (arm angle − motor angle, in the axis' units like x,
// which keeps the matrix exponential's scaling balanced): q″ + 2ζωq′ + ω²q = −v′, the tip z = g·ω²·q
// (docs/robot-model.md). The encoder so never depends on g.
ServoPlant servo_plant(const RobotModel& robot) {
  const int n = 2 + 2 * int(robot.modes.size());
  const double tau = robot.servo.motor_time_constant;
  // The velocity loop's lag τm is the rigid axis': its torque drives the motor and every arm
  // branch, 1 + Σμ motor inertias.
  double inertia = 1.0;
  for (const ArmMode& m : robot.modes) inertia += m.inertia_ratio;
  ServoPlant p{.a = Eigen::MatrixXd::Zero(n, n),
               .b = Eigen::VectorXd::Zero(n),
               .acceleration = Eigen::RowVectorXd::Zero(n),
               .acceleration_input = inertia / tau,
               .tip = Eigen::RowVectorXd::Zero(n)};
  p.acceleration(1) = -inertia / tau;
  // Each branch's spring and damper push back on the motor: μ·(ω²q + 2ζωq′).
  for (std::size_t i = 0; i < robot.modes.size(); ++i) {
    const ArmMode& m = robot.modes[i];
    const double w = 2.0 * std::numbers::pi * m.frequency;
    const int r = 2 + 2 * int(i);
    p.acceleration(r) = m.inertia_ratio * w * w;
    p.acceleration(r + 1) = m.inertia_ratio * 2.0 * m.damping * w;
    p.tip(r) = m.gain * w * w;
  }
  p.a(0, 1) = 1.0;
  p.a.row(1) = p.acceleration;
  p.b(1) = p.acceleration_input;
  for (std::size_t i = 0; i < robot.modes.size(); ++i) {
    const ArmMode& m = robot.modes[i];
    const double w = 2.0 * std::numbers::pi * m.frequency;
    const int r = 2 + 2 * int(i);
    p.a.row(r + 1) = -p.acceleration;
    p.a(r, r + 1) = 1.0;
    p.a(r + 1, r) -= w * w;
    p.a(r + 1, r + 1) -= 2.0 * m.damping * w;
    p.b(r + 1) = -p.acceleration_input;
  }
  return p;
}

}  // namespace takt
