#pragma once

#include "takt/cell/cell.hpp"

namespace takt {

/// The polar robot a polar planner would take a frog-leg or SCARA cell for (docs/cell-spec.md,
/// "Kinematics"): r's and θ's limits are what the motors allow at home radius, at rest, with the
/// other axis still — each motor limit over that motor's share of the axis' motion (a column of the
/// inverse Jacobian), the lesser of the two motors ruling. At rest the Jacobian's time derivatives
/// vanish, so acceleration and jerk map as velocity does. A polar cell is its own equivalent.
[[nodiscard]] Cell polar_equivalent(const Cell& cell);

}  // namespace takt
