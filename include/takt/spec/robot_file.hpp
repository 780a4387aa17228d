#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "takt/sim/robot_model.hpp"

namespace takt {

/// A robot file (format in docs/robot-model.md). Throws InputError naming the file and the key.
[[nodiscard]] RobotModel parse_robot_spec(std::string_view toml_text, std::string_view source);
[[nodiscard]] RobotModel load_robot_spec(const std::filesystem::path& path);

class TomlReader;
/// Reads the robot keys of one TOML table (a robot file's root, or a table inside another file).
[[nodiscard]] RobotModel read_robot(TomlReader& table);

/// Reads a robot's rate, [servo], [sensor] and [settling] (what a cell's [robot] shares with a robot file).
void read_servo_and_settling(TomlReader& table, RobotModel& robot);

/// The robot file that reads back as `robot` (numbers round-trip exactly); with a `prefix` such as
/// "robot." its tables nest under that table of a larger file.
[[nodiscard]] std::string format_robot_spec(const RobotModel& robot, std::string_view prefix = {});

}  // namespace takt
