#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "takt/profile/boundary_profile.hpp"
#include "takt/profile/motion_limits.hpp"
#include "takt/profile/profile.hpp"

namespace takt {

class TomlReader;

/// A profile as a table describes it, with the limits a limit-driven kind was made under.
struct SpecifiedProfile {
  Profile profile;
  std::optional<MotionLimits> limits;
};

/// Builds the profile a TOML profile spec describes (format in docs/profile-spec.md). Throws
/// InputError whose message starts with `source` and names the key at fault.
[[nodiscard]] Profile parse_profile_spec(std::string_view toml_text, std::string_view source);

/// The same, with the limits a limit-driven kind was made under (what slowing it needs).
[[nodiscard]] SpecifiedProfile parse_specified_profile(std::string_view toml_text, std::string_view source);

/// The profile spec (TOML) of a Bezier profile: what `takt evaluate` and `takt sample` read back
/// as the same profile (numbers written to round-trip exactly).
[[nodiscard]] std::string format_profile_spec(const BezierProfile& profile, std::string_view comment = {});

/// The profile spec of a time-optimal move under `limits` (what reads back as the same profile).
[[nodiscard]] std::string format_time_optimal_spec(double distance, const MotionLimits& limits,
                                                   std::string_view comment = {});

/// The `[shaper]` table of a profile spec (numbers round-trip exactly).
[[nodiscard]] std::string format_shaper_table(const InputShaper& shaper);

/// The profile spec of a designed profile: a Bezier profile, or a time-optimal or trapezoid profile
/// made under `limits` (required for those), and for a shaped one its base with the `[shaper]` table.
/// Throws std::logic_error on a kind a design does not make.
[[nodiscard]] std::string format_designed_spec(const Profile& profile,
                                               const std::optional<MotionLimits>& limits,
                                               std::string_view comment = {});

/// The profile of one axis of a move file (docs/move-spec.md): the keys of a profile spec, with
/// `offset` (read by the caller) in place of `distance`, which is given.
[[nodiscard]] SpecifiedProfile read_axis_profile(TomlReader& table, double distance);

/// The profile of one segment of a path file (docs/cell-spec.md): the keys of a profile spec, with
/// `target` and `start_time` (read by the caller) in place of `distance`, which is given; a first
/// segment that starts moving (the path's `[start]` rates, in the segment's direction) is
/// time-optimal from that state.
[[nodiscard]] SpecifiedProfile read_segment_profile(TomlReader& table, double distance,
                                                    const BoundaryRates& start = {});

/// A `[TABLE]` of limits as read_limits reads it: velocity, acceleration, deceleration and, with_jerk,
/// jerk and decel_jerk (numbers round-trip exactly). `table` is its dotted name ("limits", "axis.r.limits").
[[nodiscard]] std::string format_limits_table(std::string_view table, const MotionLimits& limits,
                                              bool with_jerk);

/// The `limits` table of a table read for `kind` (velocity, acceleration, optional deceleration, and
/// with_jerk: jerk, optional decel_jerk); InputError naming the key when it is missing or wrong.
[[nodiscard]] MotionLimits read_limits(TomlReader& owner, std::string_view kind, bool with_jerk);

/// The optional `duration_multiple` key [s] of a profile, axis or move table: the travel time rounded
/// up to a whole multiple of it (docs/profile-spec.md). InputError naming the key unless it is > 0.
[[nodiscard]] std::optional<double> read_duration_multiple(TomlReader& table);

/// Reads and parses a profile spec file.
[[nodiscard]] Profile load_profile_spec(const std::filesystem::path& path);

/// The profile, when it starts and ends at rest; else InputError "SOURCE: start: USE takes profiles
/// from rest to rest …" (what the simulation, learning control, spectrum, calibration and controller
/// export assume).
[[nodiscard]] Profile rest_to_rest(Profile profile, std::string_view source, std::string_view use);

}  // namespace takt
