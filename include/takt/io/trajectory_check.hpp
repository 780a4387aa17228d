#pragma once

#include <filesystem>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "takt/io/trajectory_manifest.hpp"

namespace takt {

/// Limits a machine imposes, checked on every row when given [unit/s, unit/s², unit/s³].
struct TrajectoryLimits {
  std::optional<double> velocity;
  std::optional<double> acceleration;
  std::optional<double> deceleration;  ///< a positive magnitude
  std::optional<double> jerk;
};

/// What a verified file holds.
struct TrajectoryCheck {
  long long samples = 0;
  double travel_time = 0.0;
  double final_position = 0.0;
  double peak_velocity = 0.0;
  double peak_acceleration = 0.0;
  double peak_deceleration = 0.0;
  double peak_jerk = 0.0;
  std::vector<std::string> checks;  ///< what was verified, in order
};

/// Verifies an exported trajectory (`t,position,velocity,acceleration,jerk`): every row five finite
/// numbers, time from 0 and strictly increasing, at rest at both ends, position never going back,
/// within `limits`; with a sidecar also its hash, sample count, grid t = k/rate, final position and
/// the profile's exact peaks. Streams the file. Throws InputError "FILE:LINE: reason" at the first
/// failure.
[[nodiscard]] TrajectoryCheck check_trajectory_csv(const std::filesystem::path& csv,
                                                   const std::optional<TrajectoryManifest>& manifest,
                                                   const TrajectoryLimits& limits = {});

/// The same checks on a stream (no hash: that needs the file), `name` in the messages.
[[nodiscard]] TrajectoryCheck check_trajectory(std::istream& in, const std::string& name,
                                               const std::optional<TrajectoryManifest>& manifest,
                                               const TrajectoryLimits& limits = {});

}  // namespace takt
