#pragma once

#include "takt/design/bezier_design.hpp"
#include "takt/profile/bezier_profile.hpp"
#include "takt/profile/profile.hpp"

namespace takt::test {

/// The paper's 680 mm linear move under its Eq 6 limit (1709 mm/s²), tc = 0.42 s, v_max = 800 mm/s.
inline constexpr DesignLimits kPaperLinearLimits{.distance = 680.0,
                                                 .velocity = 800.0,
                                                 .motor_time_constant = 0.42,
                                                 .acceleration = 1709.0,
                                                 .deceleration = 1709.0};

/// The paper's Table 9 profile: a quintic acceleration ramp and a cubic deceleration ramp over 680 mm.
inline Profile table9() {
  return Profile(
      BezierProfile(680.0, 748.9721, {5, 0.4554, {0.16, 0.24, 0.44}}, RampShape{3, 0.7890, {0.3972}}));
}

/// The paper's friction coefficient between wafer and blade.
inline constexpr double kPaperFriction = 0.21;

}  // namespace takt::test
