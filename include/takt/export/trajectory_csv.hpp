#pragma once

#include <filesystem>
#include <string>

#include "takt/profile/profile.hpp"

namespace takt {

/// What an export wrote: what a sidecar states and `takt check` verifies.
struct TrajectoryExport {
  long long samples = 0;        ///< data rows
  double travel_time = 0.0;     ///< the last row's t [s]
  double final_position = 0.0;  ///< the last row's position, as written
  std::string sha256;           ///< of the file's bytes
};

/// Writes `t,position,velocity,acceleration,jerk` rows at t = k/rate and a last row at exactly the
/// travel time (position = distance), atomically. Throws InputError on a bad rate or a failed write.
TrajectoryExport write_trajectory_csv(const Profile& profile, double rate, const std::filesystem::path& path);

}  // namespace takt
