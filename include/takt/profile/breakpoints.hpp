#pragma once

#include <vector>

#include "takt/profile/profile.hpp"

namespace takt {

/// Appends the times (shifted by `offset`) where some derivative of the profile's position may jump
/// or its formula changes: its ends, a constant-jerk profile's piece starts, a Bezier profile's ramp
/// ends, and for a shaped profile those of every delayed copy of its base.
void add_breakpoints(const Profile& profile, double offset, std::vector<double>& out);

/// The profile's breakpoints in [0, duration], ascending, with 0 and the duration, times closer
/// than 1e-12 of the duration merged: between two neighbours the profile is smooth.
[[nodiscard]] std::vector<double> breakpoints(const Profile& profile);

}  // namespace takt
