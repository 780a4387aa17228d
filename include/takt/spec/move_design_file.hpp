#pragma once

#include <filesystem>
#include <string_view>

#include "takt/design/move_design.hpp"

namespace takt {

/// A move design file (docs/move-spec.md): kind = "move", [start], [target], [wafer], the moving
/// axes' drive limits [axis.X.limits] and [optimizer]. InputError "SOURCE: FIELD …" otherwise.
[[nodiscard]] MoveDesignSpec parse_move_design_spec(std::string_view toml_text, std::string_view source);
[[nodiscard]] MoveDesignSpec load_move_design_spec(const std::filesystem::path& path);

}  // namespace takt
