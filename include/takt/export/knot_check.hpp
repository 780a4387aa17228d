#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "takt/export/knot_file.hpp"
#include "takt/export/knot_manifest.hpp"
#include "takt/io/trajectory_check.hpp"

namespace takt {

/// What the interpolation of one lane of a verified knot file does, as the controller runs it.
struct KnotLaneCheck {
  std::string name;
  double final_position = 0.0;
  double peak_velocity = 0.0;      ///< max |v| over every segment
  double peak_acceleration = 0.0;  ///< max a
  double peak_deceleration = 0.0;  ///< max −a, a magnitude
  double peak_jerk = 0.0;          ///< max |j|
};

struct KnotCheck {
  KnotInterpolation interpolation = KnotInterpolation::kCubicHermite;
  long long knots = 0;
  double travel_time = 0.0;
  std::vector<KnotLaneCheck> lanes;
  std::vector<std::string> checks;  ///< what was verified, in order
};

/// Verifies a PVT or PVAT file by interpolating it as the controller does (docs/export.md): rows of
/// finite numbers, time from 0 and increasing, at rest at both ends, within `limits` on every lane
/// over every segment (not only at the knots); with its sidecar also the SHA-256, the knot count,
/// the travel time, the final positions, the period grid, and the peaks within the exact motion's
/// plus the stated errors. Throws InputError "FILE[:LINE]: reason" at the first failure.
[[nodiscard]] KnotCheck check_knot_file(const std::filesystem::path& file,
                                        const std::optional<KnotManifest>& manifest,
                                        const TrajectoryLimits& limits = {});

}  // namespace takt
