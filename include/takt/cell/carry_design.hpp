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
/// A lot's start-up and drain add empty moves (docs/method.md §24): nothing on board, from a place to
/// the next pick.
struct CarryLeg {
  Station from;
  Station to;
  /// The blade holding the wafer (0 for A, 1 for B), which faces `to` at the end; on an empty move
  /// the blade that faces it.
  std::size_t carrier = 0;
  bool loaded = true;          ///< false on an empty move
  std::size_t retracting = 1;  ///< the blade that starts out at `from` (the other is at home radius)
  double empty_radius = 0.0;   ///< where it starts: the station's clearance, its radius, or home radius
  PolarPoint start;            ///< r: home radius (the carrier's), θ and z as the swap before leaves them
  PolarPoint target;           ///< r: home radius, θ (turned the shorter way) and z the next swap's start
};

/// What the legs around a lot's carry or empty move leave and need: where θ and z start and which
/// blade is out at `from` at what radius; which blade faces `to` at the end and at what height; and
/// whether that blade carries a wafer.
struct MoveEnds {
  double theta_start = 0.0;
  double z_start = 0.0;
  std::size_t retracting = 1;
  double retract_from = 0.0;
  std::size_t facing = 0;
  double z_target = 0.0;
  bool loaded = true;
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

/// The move from `from` to `to` between the legs that leave and need `ends`: θ turning the shorter way
/// (or the way the cell's θ range allows) until ends.facing faces `to`. Throws InputError naming
/// `field` as plan_leg() does.
[[nodiscard]] CarryLeg plan_move(const Cell& cell, const Station& from, const Station& to,
                                 const MoveEnds& ends, std::string_view field);

/// Designs the carry: no search, so the same carry whatever the seed. Throws InputError naming
/// "robot.settling.window" when neither run settles.
[[nodiscard]] CarryDesign design_carry(const Cell& cell, const CarryLeg& leg);

}  // namespace takt
