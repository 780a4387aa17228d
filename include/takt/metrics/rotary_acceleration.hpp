#pragma once

#include "takt/profile/bezier_ramp.hpp"

namespace takt {

/// The largest √(α² + ω⁴) over a ramp of a rotation (α the angular acceleration, ω the angular
/// velocity): the wafer at radius r sees r·α tangentially and r·ω² centripetally, so r times this
/// is its peak acceleration [rad/s², i.e. per unit radius].
///
/// d(α² + ω⁴)/du = (2v′/t′³)·(v″t′ − v′t″ + 2v³t′³): the extremes lie at the ends, where v′ = 0, and
/// where the second factor vanishes. Its sign is scanned at 512 points and every change refined by
/// bisection to rounding.
[[nodiscard]] double ramp_peak_rotary_acceleration(const BezierRamp& ramp);

class Profile;
/// The largest √(α² + ω⁴) over a whole move: exact for a Bezier profile (per ramp) and for a
/// constant-jerk one (time-optimal, S-curve, trapezoid, or one of them shaped: per piece, where
/// α = 0 or ω³ = −j/2); for a shaped Bezier profile the largest over samples at `rate` [Hz].
[[nodiscard]] double profile_peak_rotary_acceleration(const Profile& profile, double rate);

}  // namespace takt
