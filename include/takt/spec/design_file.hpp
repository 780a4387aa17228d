#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "takt/design/design_spec.hpp"
#include "takt/sim/robot_model.hpp"

namespace takt {

/// One move of a design batch: its folder name and its spec.
struct NamedDesignSpec {
  std::string name;
  DesignSpec spec;
};

/// A design file: one spec, or a batch (a `[[move]]` array, each move a spec of its own with a
/// `name`; the file's other keys are defaults every move starts from).
struct DesignInput {
  bool batch = false;
  std::vector<NamedDesignSpec> moves;  ///< one unnamed move when not a batch
};

class TomlReader;

/// The optimizer settings every design file shares: population, generations, seed, threads (each
/// absent key keeps its value in `options`).
void read_optimizer_options(TomlReader& optimizer, OptimizerOptions& options);

/// The robot a design spec names: its robot file, or the built-in robot. Throws InputError
/// "SOURCE: robot: …" when the file cannot be read.
[[nodiscard]] RobotModel design_robot(const DesignSpec& spec, const std::string& source);

/// Throws InputError whose message starts with `source` and names the key at fault.
[[nodiscard]] DesignSpec parse_design_spec(std::string_view toml_text, std::string_view source);
[[nodiscard]] DesignSpec load_design_spec(const std::filesystem::path& path);
[[nodiscard]] DesignInput parse_design_input(std::string_view toml_text, std::string_view source);
[[nodiscard]] DesignInput load_design_input(const std::filesystem::path& path);

}  // namespace takt
