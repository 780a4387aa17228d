#pragma once

#include "takt/profile/bezier_ramp.hpp"

namespace takt {

/// Exact extremes of acceleration and jerk over one Bezier ramp, with the parameter u where each
/// occurs. Found from the real roots in [0, 1] of the derivative's numerator plus the ends, not by
/// sampling: a = v′/t′ peaks where v″t′ − v′t″ = 0, j = (v″t′ − v′t″)/t′³ where
/// (v″t′ − v′t″)′·t′ − 3·(v″t′ − v′t″)·t″ = 0.
struct RampExtrema {
  double max_acceleration = 0.0;  ///< [unit/s²]
  double max_acceleration_u = 0.0;
  double min_acceleration = 0.0;  ///< [unit/s²]
  double min_acceleration_u = 0.0;
  double max_abs_jerk = 0.0;  ///< [unit/s³]
  double max_abs_jerk_u = 0.0;
};

[[nodiscard]] RampExtrema ramp_extrema(const BezierRamp& ramp);
/// Only the jerk part of ramp_extrema (the design loop's objective).
[[nodiscard]] double ramp_peak_jerk(const BezierRamp& ramp);

}  // namespace takt
