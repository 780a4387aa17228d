#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <string_view>

#include "takt/coordinated/move.hpp"
#include "takt/coordinated/path.hpp"
#include "takt/coordinated/path_stop.hpp"
#include "takt/export/trajectory_csv.hpp"
#include "takt/kinematics/arm_kinematics.hpp"

namespace takt {

/// The columns of a sampled move, in order (docs/move-spec.md).
inline constexpr std::string_view kMoveCsvHeader =
    "t,r,theta,z,r_velocity,theta_velocity,z_velocity,r_acceleration,theta_acceleration,z_acceleration,"
    "wafer_x,wafer_y,wafer_acceleration,slip_margin";
inline constexpr std::size_t kMoveCsvColumns = 14;
/// The columns a frog-leg or SCARA arm's motors add after them (`takt sample --cell`).
inline constexpr std::string_view kMotorCsvHeader =
    "motor1,motor2,motor1_velocity,motor2_velocity,motor1_acceleration,motor2_acceleration,motor1_jerk,"
    "motor2_jerk";
inline constexpr std::size_t kMotorCsvColumns = 8;

/// What receives the rows of a sampled move, one at a time.
using MoveRowSink = std::function<void(const std::array<double, kMoveCsvColumns>&)>;

/// One row of the CSV at time t: the columns of kMoveCsvHeader (a −0 written 0).
[[nodiscard]] std::array<double, kMoveCsvColumns> move_row(const Move& move, double t);
[[nodiscard]] std::array<double, kMoveCsvColumns> move_row(const Path& path, double t);

/// Calls f(t, row) for t = k/rate (every k/rate < T) and once at exactly t = T with every axis at
/// its target; the row holds the CSV's columns. Throws InputError (naming `field`) on a bad rate or
/// more than kMaxSamples rows.
void for_each_move_row(const Move& move, double rate, std::string_view field, const MoveRowSink& f);
void for_each_move_row(const Path& path, double rate, std::string_view field, const MoveRowSink& f);

/// A stop's rows (a move's columns) at t = requested_at + k/rate from the request, and a last row at
/// rest: the first row is the motion's own state at the request. Atomic; InputError on a bad rate.
TrajectoryExport write_stop_csv(const PathStop& stop, double rate, const std::filesystem::path& path);
/// Those rows, one at a time.
void for_each_stop_row(const PathStop& stop, double rate, std::string_view field, const MoveRowSink& f);

/// The motors' columns at one instant (kMotorCsvHeader): their angles [rad] and rates, from the
/// hand's state through the kinematics.
[[nodiscard]] std::array<double, kMotorCsvColumns> motor_row(const Kinematics& kinematics,
                                                             const MoveState& s);

/// Writes the rows of for_each_move_row as CSV, atomically; `final_position` of the result is r at
/// the end. With `motors` (a frog-leg or SCARA arm, the motion within its reach), each row goes on
/// with the motors' columns. Throws InputError on a bad rate or a failed write.
TrajectoryExport write_move_csv(const Move& move, double rate, const std::filesystem::path& path,
                                const Kinematics* motors = nullptr);
/// The same for a path (docs/cell-spec.md): its columns are a move's.
TrajectoryExport write_move_csv(const Path& path, double rate, const std::filesystem::path& out,
                                const Kinematics* motors = nullptr);

}  // namespace takt
