#pragma once

namespace takt {

/// Signed kinematic bounds of one axis for motion from any state (the form an online trajectory
/// generator takes): the velocity and the acceleration each lie in [min, max], the jerk in
/// [−j_max, j_max]. Maxima are > 0, minima < 0; they need not be symmetric.
struct StateLimits {
  double v_max = 0.0;  ///< [unit/s], > 0
  double v_min = 0.0;  ///< [unit/s], < 0
  double a_max = 0.0;  ///< [unit/s²], > 0
  double a_min = 0.0;  ///< [unit/s²], < 0
  double j_max = 0.0;  ///< [unit/s³], > 0
};

/// Throws InputError naming the first bound that is not finite, has the wrong sign or lies outside
/// takt's valid ranges (docs/valid-ranges.md): "limits.v_min must be … (got 0.5)".
void validate(const StateLimits& limits);

}  // namespace takt
