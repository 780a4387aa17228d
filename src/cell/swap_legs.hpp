#pragma once

#include <array>
#include <optional>
#include <utility>
#include <vector>

#include "cycle_schedule.hpp"
#include "takt/cell/carry_design.hpp"
#include "takt/cell/cycle.hpp"

namespace takt {

/// Each distinct swap and carry of a dual-blade robot's swap sequence, designed once the first time
/// it is asked for (docs/method.md §23): a swap per station and picking blade (one design serves
/// identical chambers when θ stands still within it), a carry per pair of stations, carrying blade
/// and turn. Later runs are the same designs, turned to where θ starts.
class SwapLegDesigns {
 public:
  SwapLegDesigns(const Cell& cell, const OptimizerOptions& o, const CycleProgress& progress);

  /// The swap at station s with blade `picker` picking, θ at `theta` (with the placing blade facing
  /// the station; the station's own angle when none); a lot's half swap when `half` says so.
  [[nodiscard]] CycleLeg swap(const Station& s, std::size_t picker, std::optional<double> theta,
                              SwapHalf half = SwapHalf::kBoth);
  /// The carry (or a lot's empty move) from `from` to `to` between the legs that leave and need `ends`.
  [[nodiscard]] CycleLeg move(const Station& from, const Station& to, const MoveEnds& ends);
  /// What the planned swap needs of the move before it: its placing blade facing its station, z at
  /// the height it starts from.
  void need(const PlannedLeg& swap, MoveEnds& ends) const;
  [[nodiscard]] long long evaluations() const { return evaluations_; }

 private:
  const Cell& cell_;
  std::array<Cell, kBlades> by_picker_;  ///< the cell with its blades in the order picker, placer
  const OptimizerOptions& optimizer_;
  const CycleProgress& progress_;
  std::vector<CycleLeg> swaps_;
  std::vector<std::pair<CarryLeg, CycleLeg>> carries_;
  long long evaluations_ = 0;
};

/// The planned swaps and moves as designed, each starting where the one before it left θ and z, back
/// to back (start_time the sum of the legs before). A move is always between two swaps (in a period,
/// the last leads to the first).
[[nodiscard]] std::vector<CycleLeg> swap_legs_in_order(const std::vector<PlannedLeg>& planned,
                                                       SwapLegDesigns& designs);

}  // namespace takt
