#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include "takt/cell/swap_design.hpp"

namespace takt {

/// The move between two swaps of a dual-blade cycle (docs/cell-spec.md, "Cycle"; docs/method.md
/// §23): the carrying blade holds the wafer it has just picked, at home radius; the other blade,
/// empty after its place, retracts from the station to home radius; θ turns until the carrying blade
/// faces the next station and z moves to the height at which the empty blade enters it.
struct CarryLeg {
  Station from;
  Station to;
  std::size_t carrier = 0;    ///< the blade holding the wafer: 0 for A, 1 for B
  double empty_radius = 0.0;  ///< where the empty blade starts: the station's clearance, or its radius
  PolarPoint start;           ///< r: home radius (the carrier's), θ and z as the swap before leaves them
  PolarPoint target;          ///< r: home radius, θ (turned the shorter way) and z the next swap's start
};

/// A carry as run: each blade's path, its time to the arm settled, the carried wafer's least margin.
struct CarryRun {
  BladePaths path;
  double carry_time = 0.0;     ///< start until both blades have settled at the next station [s]
  double travel_time = 0.0;    ///< start until every axis is at its target [s]
  double settling_time = 0.0;  ///< the later blade's settling after the travel [s]
  double min_slip_margin = 0.0;
  double peak_wafer_acceleration = 0.0;  ///< [mm/s²]
  KeepOutCheck keep_out;
  std::optional<std::string> not_settled;  ///< why the arm does not settle within the window
};

struct CarryDesign {
  CarryLeg leg;
  /// θ and z together once the empty blade is clear, at their drive limits run as much slower as the
  /// wafer needs (docs/method.md §23); the sequential carry where it is faster.
  CarryRun designed;
  CarryRun sequential;  ///< the empty blade home, then θ alone, then z alone, each slip-safe
};

/// The carry from station `from`, where blade `carrier` has just picked, to station `to`, where it
/// places next: θ starting at `theta_start` (a value of from.theta − the other blade's angle + 2πn)
/// and turning the shorter way, or the way the cell's θ range allows. Throws InputError naming `field`
/// as plan_leg() does.
[[nodiscard]] CarryLeg plan_carry(const Cell& cell, const Station& from, const Station& to,
                                  std::size_t carrier, double theta_start, std::string_view field);

/// Designs the carry: no search, so the same carry whatever the seed. Throws InputError naming
/// "robot.settling.window" when neither run settles.
[[nodiscard]] CarryDesign design_carry(const Cell& cell, const CarryLeg& leg);

}  // namespace takt
