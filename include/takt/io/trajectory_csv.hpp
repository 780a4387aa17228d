#pragma once

#include <filesystem>

#include "takt/profile/profile.hpp"

namespace takt {

/// Writes `t,position,velocity,acceleration,jerk` rows at t = k/rate and a last row at exactly the
/// travel time (position = distance), atomically. Throws InputError on a bad rate or a failed write.
void write_trajectory_csv(const Profile& profile, double rate, const std::filesystem::path& path);

}  // namespace takt
