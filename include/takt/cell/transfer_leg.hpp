#pragma once

#include <optional>
#include <string>
#include <vector>

#include "takt/cell/cell.hpp"
#include "takt/coordinated/path.hpp"

namespace takt {

/// One leg between two stations and what the cell's rules ask of it (docs/cell-spec.md): a loaded
/// leg starts extended at `from` with the wafer lifted and ends with it placed at `to`; an empty leg
/// starts with the blade lowered at `from` and ends with it lifted under the wafer at `to`.
struct TransferLeg {
  Station from;
  Station to;
  bool loaded = true;
  PolarPoint start;                ///< r = from.radius, θ (continuous), z: the blade's height at the start
  double theta_target = 0.0;       ///< to.theta turned the shorter way (or within the cell's θ range)
  double z_clear = 0.0;            ///< the blade's height while extending into `to`
  double z_final = 0.0;            ///< after the final stroke (lowered to place, lifted to pick)
  std::vector<Station> passed;     ///< the stations θ sweeps past on the way
  double deepest_clearance = 0.0;  ///< the least clearance of from, to and the stations passed [mm]

  /// Where the leg ends: extended at `to`, after the final stroke.
  [[nodiscard]] PolarPoint end() const;
  /// Does the leg end with a stroke (a station with stroke > 0)?
  [[nodiscard]] bool has_stroke() const { return z_final != z_clear; }
};

/// The leg from one station to another. θ starts at `theta_start` (a value of from.theta + 2πn; the
/// station's own angle, moved into the cell's θ range, when absent) and turns the shorter way round
/// (a tie turns positive), or the way that stays within the cell's θ range. Throws InputError naming
/// `field` when the stations are the same or the θ range leaves no way.
[[nodiscard]] TransferLeg plan_leg(const Cell& cell, const Station& from, const Station& to, bool loaded,
                                   std::optional<double> theta_start, std::string_view field);

/// When a leg's blade crosses its stations' clearances (a valve's timing, docs/cell-spec.md): it
/// has left `from` when r first comes within from.clearance, and enters `to` when r last leaves
/// to.clearance [s, from the path's start]; neither on a leg that stays at one station.
struct ClearanceCrossings {
  std::optional<double> leaves_from;
  std::optional<double> enters_to;
};
[[nodiscard]] ClearanceCrossings clearance_crossings(const Path& path, const TransferLeg& leg, double rate);

/// What the keep-out rules found on a path of the leg: the first rule broken, if any, and the least r.
struct KeepOutCheck {
  bool ok = true;
  std::string violation;  ///< the first rule broken, in words ("θ moves at r = 512 > clearance 450 of foup")
  double min_radius = 0.0;
};

/// Checks the leg's rules on a path, at the arm's rate and every segment boundary: θ and z rest at
/// their start values until r first reaches from.clearance and at their end values once r last
/// leaves to.clearance (until the final stroke); r ≤ a passed station's clearance where θ passes it;
/// r ≥ home_radius; the path starts and ends where the leg does.
[[nodiscard]] KeepOutCheck check_keep_out(const Path& path, const TransferLeg& leg, const Cell& cell);

}  // namespace takt
