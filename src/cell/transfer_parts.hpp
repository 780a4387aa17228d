#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "takt/cell/transfer_design.hpp"
#include "takt/sim/arm_simulation.hpp"
#include "transfer_schedule.hpp"

namespace takt {

// The pieces of a transfer's design that a swap's design shares (docs/method.md §14, §22).

/// The search's settling model: the arm at this rate with tabulated frequencies (its result is then
/// verified per step at the cell's rate). 1 kHz keeps a 20 Hz mode and a 5 ms motor lag exact to
/// well under a millisecond of settling.
inline constexpr double kSearchRate = 1000.0;
/// The least share of a drive limit a segment may use: slower segments never pay.
inline constexpr double kLeastShare = 0.05;
/// A segment's limits as shares of its drive's: velocity, acceleration, deceleration and both jerks.
inline constexpr std::size_t kLimitShares = 5;

/// The drive's limits times the shares x[0 … 4].
[[nodiscard]] MotionLimits shares_of(const MotionLimits& drive, const double* x);
/// The final stroke's slip-safe limits (lifting or lowering the wafer).
[[nodiscard]] MotionLimits stroke_limits(const Cell& cell, const TransferLeg& leg);
/// θ alone at radius r with the wafer: the fastest slip-safe time-optimal turn, itself a design.
[[nodiscard]] MotionLimits turn_limits(const Cell& cell, const TransferLeg& leg, double r,
                                       const OptimizerOptions& o, long long& evaluations);
/// The sequential transfer's segments: each alone, time-optimal at its slip-safe limits when loaded
/// (at the drive limits when empty).
[[nodiscard]] TransferShape sequential_shape(const Cell& cell, const TransferLeg& leg,
                                             const OptimizerOptions& o, long long& evaluations);
/// The settling after the end of a travel on an arm: noise-free, or none within the window.
[[nodiscard]] ArmRun settle(const PathSpec& travel, const ArmDynamics& arm, bool keep);
/// How long the search simulates after a travel before bounding the rest by the modes' decay [s].
[[nodiscard]] double servo_tail(const ServoModel& s);
/// The search's rate: kSearchRate, raised for stiff modes, never above the cell's own [Hz].
[[nodiscard]] double search_rate(const Cell& cell);
/// The arm at the cell's rate, its frequencies per step over the leg's radii.
[[nodiscard]] ArmDynamics exact_arm(const Cell& cell, const TransferLeg& leg);
/// The settling a search scores: the run's, or, when it rings past the window, the window and more
/// the more it rings.
[[nodiscard]] double scored_settling(const ArmRun& run, const Cell& cell);

/// Seeds in the notches where an extension's last ramp leaves a radially driven mode at rest (the
/// transfer's and the swap's searches): that ramp lasting n = 1 … kNotchPeriods periods of each such
/// mode at the station, with the turn (and height) delays at both ends of their windows.
inline constexpr int kNotchPeriods = 4;
inline constexpr std::array<double, 2> kNotchSeedDelays = {0.0, 1.0};
/// The ramps' durations, mode by mode, n rising [s].
[[nodiscard]] std::vector<double> notch_ramps(const Cell& cell, double radius);
/// The decel_jerk share at which a ramp at `deceleration_share` of the drive's deceleration lasts
/// `ramp` (within [kLeastShare, 1]).
[[nodiscard]] double notch_jerk_share(const MotionLimits& drive, double deceleration_share, double ramp);

/// Does the angle `at` (+ 2πn) lie between a and b (a blade's direction sweeping from a to b)?
[[nodiscard]] bool angle_sweeps(double a, double b, double at);

}  // namespace takt
