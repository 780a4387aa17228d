#pragma once

#include "takt/cell/swap_design.hpp"

namespace takt {

/// A lot's half swap at the leg's station (docs/method.md §24), from a swap's start and to its end:
/// only blade A's pick (its travel in, settling, the lift, and back home with the wafer at slip-safe
/// limits; B stays home) or only blade B's place (in with its wafer at slip-safe limits from its
/// entry height, settling, the lowering, back to the station's clearance; A stays home). No search:
/// the same half swap whatever the seed, run on the exact arm and checked as a swap is. The pick
/// overlaps A's turn and extension where the keep-out rules allow, unless its sequential run is
/// faster. Throws InputError naming "robot.settling.window" when it does not settle, and
/// std::invalid_argument for SwapHalf::kBoth (design_swap's).
[[nodiscard]] SwapDesign design_half_swap(const Cell& cell, const SwapLeg& leg, SwapHalf half);

}  // namespace takt
