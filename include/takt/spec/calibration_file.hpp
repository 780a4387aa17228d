#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "takt/calibration/calibration.hpp"

namespace takt {

/// A calibration file (`kind = "calibration"`, docs/calibration.md), its runs' profiles and logs
/// read: what `takt calibrate` fits.
struct CalibrationSpec {
  RobotModel robot;  ///< the starting model
  std::vector<RobotParameter> free;
  CalibrationOptions options;
  CalibrationData data;
};

/// The standard uncertainty of a measured settling time when a run does not state one [s].
inline constexpr double kDefaultSettlingTimeStd = 0.010;

/// Reads a calibration file; the files it names (robot, profiles, commands, logs, impacts) are read
/// relative to its folder. Throws InputError naming the file, the key and, for a log, the line.
[[nodiscard]] CalibrationSpec parse_calibration_spec(std::string_view toml_text, std::string_view source,
                                                     const std::filesystem::path& base);
[[nodiscard]] CalibrationSpec load_calibration_spec(const std::filesystem::path& path);

}  // namespace takt
