#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>

#include "takt/cell/transfer_design.hpp"
#include "takt/export/blade_csv.hpp"

namespace takt {

/// Each blade's own path through a dual-blade motion: its r, and the θ and z both share (equal in
/// both). Blade B's path is blade A's with its own r.
struct BladePaths {
  PathSpec a;
  PathSpec b;
};

/// A swap at a station and the two legs it is made of (docs/cell-spec.md, "takt swap"): both blades
/// start at home radius, θ with blade B facing the station, B carrying a wafer and A empty, z at A's
/// entry height. `pick_in` takes A in (turning to face it, on back-to-back blades) and ends with A's
/// lift; `exchange` takes A out with the processed wafer and B in with its own (turning back), and
/// ends with B's lowering; B then retracts to the station's clearance.
struct SwapLeg {
  Station station;
  double theta_a = 0.0;  ///< θ with blade A facing the station
  double theta_b = 0.0;  ///< θ with blade B facing it
  TransferLeg pick_in;
  TransferLeg exchange;
};

/// What of a swap a lot's start-up and drain run (docs/method.md §24): both halves, only the pick
/// (nothing to place yet) or only the place (nothing left to pick).
enum class SwapHalf { kBoth, kPick, kPlace };

/// A verified swap.
struct SwapRun {
  BladePaths path;
  double swap_time = 0.0;       ///< start until B is back within the clearance [s]
  double pick_settling = 0.0;   ///< A's blade settling before its lift [s]
  double place_settling = 0.0;  ///< B's blade settling before its lowering [s]
  /// Each blade's wafer's least slip margin while it carries one (A, then B).
  std::array<double, 2> min_slip_margin{};
  std::array<double, 2> peak_wafer_acceleration{};  ///< [mm/s²]
  /// When each blade carries its wafer, [from, until] (A from its lift on, B until its lowering ends).
  std::array<std::pair<double, double>, 2> carried{};
  std::array<std::pair<double, double>, 2> strokes{};  ///< A's lift and B's lowering, [from, until]
  double a_enters = 0.0;  ///< when A's r first passes the station's clearance (a valve is open by then) [s]
  KeepOutCheck keep_out;
  /// Why an arm does not settle within the window (a sequential swap may not; a design never is).
  std::optional<std::string> not_settled;
};

/// A swap's carried spans as the blade CSV and path file take them.
[[nodiscard]] inline BladeSpans carried_spans(const SwapRun& run) {
  return {{{run.carried[0]}, {run.carried[1]}}};
}

struct SwapDesign {
  SwapLeg leg;
  SwapRun designed;
  SwapRun sequential;  ///< each segment alone at slip-safe limits, settling before each stroke
  long long evaluations = 0;
  double wall_time = 0.0;  ///< [s]
};

/// The swap at the station of that name (docs/method.md §22). Throws InputError naming `field` for a
/// cell without two blades or an unknown station, and as design_transfer() does.
[[nodiscard]] SwapLeg plan_swap(const Cell& cell, const std::string& station, std::string_view field);
[[nodiscard]] SwapDesign design_swap(const Cell& cell, const SwapLeg& leg, const OptimizerOptions& optimizer);

}  // namespace takt
