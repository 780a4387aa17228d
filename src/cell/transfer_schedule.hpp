#pragma once

#include <array>

#include "takt/cell/swap_design.hpp"
#include "takt/cell/transfer_leg.hpp"
#include "takt/coordinated/path.hpp"

namespace takt {

/// The travel segments of a transfer, before its final stroke: r retracts, θ turns, z changes
/// height, r extends (docs/method.md §14).
enum class TravelSegment { kRetract, kTurn, kHeight, kExtend };
inline constexpr std::size_t kTravelSegments = 4;
inline constexpr std::array<TravelSegment, kTravelSegments> kAllTravelSegments{
    TravelSegment::kRetract, TravelSegment::kTurn, TravelSegment::kHeight, TravelSegment::kExtend};

/// The axis a travel segment moves.
[[nodiscard]] Axis axis_of(TravelSegment s);

/// What a transfer's design chooses: how deep r retracts, each segment's time-optimal limits, and
/// how late θ and z start within their windows (0: as soon as r is clear of the start station;
/// 1: once r has retracted fully).
struct TransferShape {
  double retract_radius = 0.0;
  std::array<MotionLimits, kTravelSegments> limits{};
  double turn_delay = 0.0;
  double height_delay = 0.0;
};

/// The same shape run k times slower: its limits time-scaled, its delays (shares) kept.
[[nodiscard]] TransferShape slowed(const TransferShape& shape, double k);

/// The overlapped travel of a shape: θ and z start within their windows, each as late as its delay
/// says; r extends as early as the rules allow (θ and z done by the time r passes to.clearance, r
/// within every passed station's clearance where θ passes it). The path ends when r reaches to.radius.
[[nodiscard]] PathSpec overlapped_travel(const TransferLeg& leg, const SlipCondition& wafer,
                                         const TransferShape& shape);

/// The same segments one after another (the sequential transfer), r retracting to retract_radius.
[[nodiscard]] PathSpec sequential_travel(const TransferLeg& leg, const SlipCondition& wafer,
                                         const TransferShape& shape);

/// One segment of the sequential travel alone, from t = 0 and from where the segments before it
/// leave the arm (no segment when it does not move).
[[nodiscard]] PathSpec sequential_segment(const TransferLeg& leg, const SlipCondition& wafer,
                                          const TransferShape& shape, TravelSegment segment);

/// A dual-blade exchange at one station, the leg from the station to itself: blade A retracts from
/// it with its wafer to `home_radius` (shape.limits' retract), θ turns to blade B's direction, z moves
/// to B's height, and blade B extends with its wafer from home_radius (shape.limits' extend). θ and z
/// start once A is within the leg's deepest clearance, each as late as its delay says; B extends as
/// early as the rules allow: beyond the station's clearance only once A is within it and z is done,
/// beyond the deepest clearance only once θ is done.
[[nodiscard]] BladePaths exchange_travel(const TransferLeg& leg, const SlipCondition& wafer,
                                         const TransferShape& shape, double home_radius);

/// The same segments one after another: A's retract, the turn, the height change, B's extension.
[[nodiscard]] BladePaths sequential_exchange(const TransferLeg& leg, const SlipCondition& wafer,
                                             const TransferShape& shape, double home_radius);

/// The travel's end: the last segment's end [s].
[[nodiscard]] double travel_end(const PathSpec& travel);

/// The travel followed by the final stroke (z from z_clear to z_final) from `stroke_start`, under
/// `limits`; the travel alone when the leg has no stroke.
[[nodiscard]] PathSpec with_stroke(PathSpec travel, const TransferLeg& leg, double stroke_start,
                                   const MotionLimits& limits);

}  // namespace takt
