#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "takt/export/knot_table.hpp"

namespace takt {

/// A knot table as a PVT or PVAT file (docs/export.md): a header `t,position,velocity[,acceleration]`
/// for one lane named "position", `t,r,r_velocity[,r_acceleration],theta,…` for named lanes, then one
/// row per knot, numbers that read back exactly.
struct KnotFile {
  std::vector<std::string> lane_names;
  KnotTable table;  ///< positions and velocities (and accelerations for a PVAT file) as written
};

/// The header's columns for lanes of these names.
[[nodiscard]] std::vector<std::string> knot_columns(std::span<const std::string> lane_names,
                                                    KnotInterpolation interpolation);

/// The file's text; every state multiplied by `scale` (counts per unit, or 1).
[[nodiscard]] std::string format_knot_csv(const KnotFile& file, std::span<const double> scale);

/// Reads a PVT or PVAT file (the interpolation follows from the header). Throws InputError
/// "NAME:LINE: reason" on a header of another kind, a short or long row, a number that is not finite.
[[nodiscard]] KnotFile parse_knot_csv(std::string_view text, std::string_view name);

/// Is this header line (without its newline) a knot file's?
[[nodiscard]] bool is_knot_header(std::string_view header);

}  // namespace takt
