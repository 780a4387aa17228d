#pragma once

#include "takt/design/bezier_design.hpp"

namespace takt::test {

/// The paper's 680 mm linear move under its Eq 6 limit (1709 mm/s²), tc = 0.42 s, v_max = 800 mm/s.
inline constexpr DesignLimits kPaperLinearLimits{.distance = 680.0,
                                                 .velocity = 800.0,
                                                 .motor_time_constant = 0.42,
                                                 .acceleration = 1709.0,
                                                 .deceleration = 1709.0};

}  // namespace takt::test
