#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "takt/export/hermite_segment.hpp"

namespace takt {

/// One axis of a knot export as its sidecar states it, in the file's units (counts when
/// counts_per_unit is set): the exact motion's peaks and the interpolation's errors against it.
struct KnotLaneFigures {
  std::string name;  ///< "position" for a profile, "r", "theta", "z" for a move
  std::optional<double> counts_per_unit;
  double final_position = 0.0;
  double max_position_error = 0.0;
  double max_velocity_error = 0.0;
  double max_acceleration_error = 0.0;
  double peak_velocity = 0.0;
  double peak_acceleration = 0.0;
  double peak_deceleration = 0.0;   ///< a magnitude
  std::optional<double> peak_jerk;  ///< none where the acceleration steps
};

/// The sidecar of a knot export (`takt export`, FILE.json; docs/export.md): what a controller may
/// rely on and what `takt check` verifies a PVT or PVAT file against. For a profile the lane figures
/// are plain numbers; for a move, objects keyed by axis.
struct KnotManifest {
  static constexpr std::string_view kFormat = "takt-knots-1";
  std::string file;           ///< the exported file's name (no folder)
  std::string export_format;  ///< "pvt", "pvat", "galil", "pmac"
  std::string kind;           ///< the profile's kind, or "move"
  KnotInterpolation interpolation = KnotInterpolation::kCubicHermite;
  std::string unit;
  double time_base = 1.0;  ///< seconds per unit of the file's time
  long long knots = 0;
  double travel_time = 0.0;  ///< [s]
  double tolerance = 0.0;    ///< [unit]: on the position, for a move on the wafer centre [mm]
  double max_position_error = 0.0;
  std::optional<double> period;  ///< [s]
  std::vector<KnotLaneFigures> lanes;
  std::string sha256;       ///< of the file's bytes
  std::string spec_sha256;  ///< of the spec it was made from
};

[[nodiscard]] std::string format_knot_manifest(const KnotManifest& manifest);
/// Throws InputError naming `source` and the key on a missing or wrong key or another format.
[[nodiscard]] KnotManifest parse_knot_manifest(std::string_view json_text, std::string_view source);

}  // namespace takt
