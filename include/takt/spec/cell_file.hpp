#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <string_view>

#include "takt/cell/cell.hpp"

namespace takt {

/// A cell file (kind = "cell", format in docs/cell-spec.md). Throws InputError "SOURCE: FIELD …"
/// naming the key at fault.
[[nodiscard]] Cell read_cell_spec(const toml::table& table, std::string_view source);
[[nodiscard]] Cell parse_cell_spec(std::string_view toml_text, std::string_view source);
[[nodiscard]] Cell load_cell(const std::filesystem::path& path);

}  // namespace takt
