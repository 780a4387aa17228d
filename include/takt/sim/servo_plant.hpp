#pragma once

#include <Eigen/Dense>

#include "takt/sim/robot_model.hpp"

namespace takt {

/// The P servo's axis and the arm's modes as one continuous LTI system driven by the velocity
/// command v_c (docs/robot-model.md): states (x, v, then per mode its transmission's twist q and
/// rate q′, which carry its reaction also where its tip gain is 0). Then
/// ẋ = A·x + B·v_c, the axis (motor) acceleration is v′ = acceleration·x + acceleration_input·v_c and
/// the tip z = tip·x. Both the simulator (held v_c) and the settling model (the loop closed) use it.
struct ServoPlant {
  Eigen::MatrixXd a;
  Eigen::VectorXd b;
  Eigen::RowVectorXd acceleration;  ///< v′ over the states
  double acceleration_input = 0.0;  ///< v′ per unit v_c
  Eigen::RowVectorXd tip;           ///< z over the states
};

/// The robot's P servo and modes (its servo kind is not looked at).
[[nodiscard]] ServoPlant servo_plant(const RobotModel& robot);

}  // namespace takt
