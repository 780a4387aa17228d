#pragma once

#include <array>
#include <filesystem>
#include <string_view>
#include <utility>
#include <vector>

#include "takt/coordinated/path.hpp"
#include "takt/export/trajectory_csv.hpp"

namespace takt {

/// The columns of a dual-blade robot's sampled motion, in order (docs/cell-spec.md, "takt swap").
inline constexpr std::string_view kBladeCsvHeader =
    "t,r_A,r_B,theta,z,r_A_velocity,r_B_velocity,theta_velocity,z_velocity,r_A_acceleration,"
    "r_B_acceleration,theta_acceleration,z_acceleration,wafer_A_acceleration,wafer_B_acceleration,"
    "slip_margin_A,slip_margin_B";
inline constexpr std::size_t kBladeCsvColumns = 17;

/// When each blade carries a wafer, as [from, until] spans (A's, then B's) [s].
using BladeSpans = std::array<std::vector<std::pair<double, double>>, 2>;

/// One row at time t from each blade's own path (its r; θ and z the same in both): a blade's
/// wafer columns are 0 and inf while it carries none (outside its spans).
[[nodiscard]] std::array<double, kBladeCsvColumns> blade_row(const Path& a, const Path& b,
                                                             const BladeSpans& carried, double t);

/// The rows at t = k/rate and at the last segment's end, written atomically (a −0 written 0).
/// Throws InputError naming --out on a failed write, or on more rows than a sampled move may have.
TrajectoryExport write_blade_csv(const Path& a, const Path& b, const BladeSpans& carried, double rate,
                                 const std::filesystem::path& path);

}  // namespace takt
