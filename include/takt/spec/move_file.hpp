#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <string>
#include <string_view>

#include "takt/coordinated/move.hpp"

namespace takt {

class TomlReader;

/// The [start] or [target] table of a move file: r (required), theta and z (0 when absent).
[[nodiscard]] PolarPoint read_polar_point(TomlReader& root, std::string_view key);
/// A [start] or [target] table with boundary states (docs/move-spec.md, "Boundary states"): r
/// (required), theta, z, and each axis' `r_velocity`, `r_acceleration`, … (0 when absent).
void read_end_state(TomlReader& root, std::string_view key, PolarPoint& point, EndRates& rates);
/// The same table written back: the point, then the rates that are not 0 (numbers round-trip).
[[nodiscard]] std::string format_end_table(std::string_view name, const PolarPoint& point,
                                           const EndRates& rates);
/// The optional [wafer] table: friction_coefficient and safety_factor (0.21 and 1.2 when absent).
[[nodiscard]] SlipCondition read_slip_condition(TomlReader& root);

/// Does this TOML text say `kind = "move"` at its root (docs/move-spec.md)? False for any other
/// kind and for text that does not parse (its reader reports that).
[[nodiscard]] bool is_move_text(std::string_view toml_text);

/// The move spec a parsed move file holds; InputError "SOURCE: FIELD …" naming the key at fault.
[[nodiscard]] MoveSpec read_move_spec(const toml::table& table, std::string_view source);
[[nodiscard]] MoveSpec parse_move_spec(std::string_view toml_text, std::string_view source);
/// Reads, parses and synchronizes a move file.
[[nodiscard]] Move load_move(const std::filesystem::path& path);
/// The synchronized move of a spec; InputError prefixed with `source`.
[[nodiscard]] Move make_move(const MoveSpec& spec, std::string_view source);

/// A move file for a spec whose moving axes are all time-optimal or trapezoid profiles without a
/// shaper (what a design writes): reads back as the same move, numbers round-tripping exactly.
[[nodiscard]] std::string format_move_spec(const MoveSpec& spec, std::string_view comment = {});

}  // namespace takt
