#pragma once

#include <filesystem>
#include <string_view>

#include "takt/sim/robot_model.hpp"

namespace takt {

/// A robot file (format in docs/robot-model.md). Throws InputError naming the file and the key.
[[nodiscard]] RobotModel parse_robot_spec(std::string_view toml_text, std::string_view source);
[[nodiscard]] RobotModel load_robot_spec(const std::filesystem::path& path);

}  // namespace takt
