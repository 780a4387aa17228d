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

/// The built-in cell: examples/cell.toml, compiled in (the study's transfers run on it by default).
[[nodiscard]] std::string_view default_cell_text();
[[nodiscard]] Cell default_cell();
/// The built-in frog-leg cell (examples/cell_frogleg.toml, compiled in): the built-in cell's
/// stations on a frog-leg arm, which the study's [cell.linkage] runs beside it.
[[nodiscard]] std::string_view default_linkage_cell_text();
[[nodiscard]] Cell default_linkage_cell();
/// The built-in cluster tool (examples/cluster.toml, compiled in): two stacked blades, parallel etch
/// chambers with a residency limit and slit valves, which the study's [cell.cluster] runs.
[[nodiscard]] std::string_view default_cluster_cell_text();
[[nodiscard]] Cell default_cluster_cell();

/// The cell file that reads back as `cell` (numbers round-trip exactly).
[[nodiscard]] std::string format_cell_spec(const Cell& cell, std::string_view comment = {});

}  // namespace takt
