#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <string>
#include <string_view>

#include "takt/cell/swap_design.hpp"
#include "takt/coordinated/path.hpp"
#include "takt/export/blade_csv.hpp"

namespace takt {

/// Does this TOML text say `kind = "path"` at its root (docs/cell-spec.md)?
[[nodiscard]] bool is_path_text(std::string_view toml_text);

/// The path spec a parsed path file holds; InputError "SOURCE: FIELD …" naming the key at fault.
[[nodiscard]] PathSpec read_path_spec(const toml::table& table, std::string_view source);
[[nodiscard]] PathSpec parse_path_spec(std::string_view toml_text, std::string_view source);
/// The checked path of a spec; InputError prefixed with `source`.
[[nodiscard]] Path make_path(const PathSpec& spec, std::string_view source);
/// Reads, parses and checks a path file.
[[nodiscard]] Path load_path(const std::filesystem::path& path);

/// A path file for a spec whose segments are all time-optimal or trapezoid profiles without a
/// shaper, with their limits (what a transfer design writes): it reads back as the same path, numbers
/// round-tripping exactly.
[[nodiscard]] std::string format_path_spec(const PathSpec& spec, std::string_view comment = {});
/// A dual-blade robot's path file (docs/cell-spec.md, "takt swap"): the axes r_A, r_B, theta and z,
/// blade A's r and blade B's, θ and z shared, and a [carried] table of when each blade carries a wafer.
[[nodiscard]] std::string format_blade_path_spec(const BladePaths& paths, const BladeSpans& carried,
                                                 std::string_view comment = {});

/// A dual-blade robot's path file read back: each blade's path (its r; θ and z shared) and when it
/// carries a wafer.
struct BladePathSpec {
  BladePaths paths;
  BladeSpans carried;
};

/// Does this path file give each blade its own r ([start] r_A and r_B: docs/cell-spec.md)?
[[nodiscard]] bool is_blade_path_text(std::string_view toml_text);
/// A dual-blade path file's paths, checked (InputError "SOURCE: FIELD …" naming the key at fault).
/// Without a [carried] table each blade carries a wafer throughout; with one, a blade it does not
/// name carries none.
[[nodiscard]] BladePathSpec parse_blade_path_spec(std::string_view toml_text, std::string_view source);

}  // namespace takt
