#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace takt {

/// Most samples one export may hold (a 10-minute move at 100 kHz is 6·10⁷).
inline constexpr double kMaxSamples = 1e8;

/// The velocity and acceleration at one end of a motion that starts or ends moving.
struct EndRates1D {
  double velocity = 0.0;      ///< [unit/s]
  double acceleration = 0.0;  ///< [unit/s²]
};

/// The sidecar of an exported trajectory (`takt sample --sidecar`, `FILE.csv.json`): what a
/// controller may rely on, and what `takt check` verifies the CSV against.
struct TrajectoryManifest {
  static constexpr std::string_view kFormat = "takt-trajectory-1";
  std::string file;          ///< the CSV's file name (no folder)
  std::string kind;          ///< the profile's kind
  double rate = 0.0;         ///< [Hz]
  long long samples = 0;     ///< data rows
  double travel_time = 0.0;  ///< the last row's t [s]
  double distance = 0.0;     ///< [unit]
  double final_position = 0.0;
  std::string sha256;       ///< of the CSV's bytes
  std::string spec_sha256;  ///< of the profile spec it was sampled from
  // The profile's exact peaks: no row may exceed them.
  double peak_velocity = 0.0;
  double peak_acceleration = 0.0;
  double peak_deceleration = 0.0;
  std::optional<double> peak_jerk;  ///< none when the acceleration steps (a trapezoid)
  /// A profile with boundary states: its first row's and its last row's rates (`start`, `target`;
  /// both or neither). None for a move from rest to rest.
  std::optional<EndRates1D> start;
  std::optional<EndRates1D> target;
};

/// JSON text (keys as the members; `format` first; `start` and `target` only when present).
[[nodiscard]] std::string format_trajectory_manifest(const TrajectoryManifest& manifest);

/// Throws InputError naming `source` and the key on a missing or wrong key or another format.
[[nodiscard]] TrajectoryManifest parse_trajectory_manifest(std::string_view json_text,
                                                           std::string_view source);
[[nodiscard]] TrajectoryManifest load_trajectory_manifest(const std::filesystem::path& path);

/// The sidecar's path for a CSV: the CSV's path with ".json" appended.
[[nodiscard]] std::filesystem::path manifest_path(const std::filesystem::path& csv);

}  // namespace takt
