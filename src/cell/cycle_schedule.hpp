#pragma once

#include <array>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "takt/cell/cycle.hpp"
#include "takt/cell/lot.hpp"
#include "takt/error.hpp"

namespace takt {

class LegDesigns;
class SwapLegDesigns;

/// A route as the cycle serves it: each entry's step and its parallel chambers, in route order.
struct RouteSteps {
  std::vector<std::string> names;
  std::vector<std::vector<const Station*>> chambers;
  bool closes = false;  ///< the last entry is the first step again (the wafers return where they came from)
  const std::vector<Station>* stations = nullptr;  ///< the cell's, which the chambers point into

  /// "station[i]": the cell file's table of one of the chambers.
  [[nodiscard]] std::string field_of(const Station& s) const {
    return "station[" + std::to_string(&s - stations->data()) + "]";
  }

  /// The steps that hold wafers between a place and a pick: all but the last, or all of them on a
  /// route that does not close.
  [[nodiscard]] std::size_t steps() const { return closes ? names.size() - 1 : names.size(); }
};

/// What a planned leg is: a transfer of one blade (loaded or empty), or a dual-blade robot's swap,
/// carry, or (in a lot's start-up and drain) empty move.
enum class LegKind { kTransfer, kSwap, kCarry, kEmptyMove };

/// One leg of a period (or a lot), before it is designed.
struct PlannedLeg {
  const Station* from = nullptr;
  const Station* to = nullptr;
  bool loaded = true;  ///< a wafer is carried (always, on a swap or a carry)
  /// On a loaded leg: the round its wafer entered the route (rounds count from the period's first;
  /// in a lot, the wafer's index); a swap's is the wafer it places.
  int wafer_round = 0;
  LegKind kind = LegKind::kTransfer;
  /// A swap's picking blade (whose other blade places), a carry's carrying one, an empty move's that
  /// faces its `to`: 0 for A, 1 for B.
  std::size_t blade = 0;
  SwapHalf half = SwapHalf::kBoth;  ///< a swap's halves: a lot's start-up and drain run one alone
  std::optional<int> picked;        ///< a lot's swap: the wafer it picks, when one
};

/// The chamber of route entry i that round `round` serves: its chambers take their turns (the
/// last entry of a route that closes is the first's).
[[nodiscard]] const Station* chamber_of(const RouteSteps& route, std::size_t i, int round);

/// The round in which the wafer picked from route entry i in round `round` entered the route: as many
/// rounds before as it has stayed in the steps before i (each stay as many rounds as the step has
/// chambers).
[[nodiscard]] int entered_round(const RouteSteps& route, std::size_t i, int round);

/// The backward (pull) sequence over `rounds` rounds (docs/cell-spec.md, "Cycle"): each round empties
/// the route from its end, loaded S_{k−1}→S_k, the empty leg to S_{k−2}, …, loaded S_0→S_1, the
/// empty leg to the next round's S_{k−1}; a step's chambers take their turns round by round.
[[nodiscard]] std::vector<PlannedLeg> backward_period(const RouteSteps& route, int rounds);

/// One lot of the backward sequence from an empty tool until its last wafer is back: the rounds
/// as in a period, each loaded leg only while it has a wafer to carry, the robot running empty from
/// each place to the next pick, and lifting the first wafer first.
[[nodiscard]] std::vector<PlannedLeg> backward_lot(const RouteSteps& route, int wafers);

/// The swap sequence of a dual-blade robot over `rounds` rounds (docs/cell-spec.md, "Cycle"): each
/// round swaps at S_0, carries to S_1, swaps there, …, swaps at S_{k−1} and carries back to S_0; the
/// blades take turns picking, A first. The route closes.
[[nodiscard]] std::vector<PlannedLeg> swap_period(const RouteSteps& route, int rounds);

/// The rounds of the swap sequence's period: every step's chambers have taken their turns and each
/// blade picks where it picked before (two rounds when a round has an odd number of swaps).
[[nodiscard]] int swap_rounds(const RouteSteps& route);

/// One lot of the swap sequence from an empty tool until its last wafer is back (docs/method.md §24):
/// the rounds as in a period, each swap halved where it has nothing to pick or to place and left out
/// where it has neither, carries only with a wafer, and an empty move from a place to the next pick.
[[nodiscard]] std::vector<PlannedLeg> swap_lot(const RouteSteps& route, int wafers);

/// Schedules the designed legs of one period: the closed form (exchange, steps, bottleneck), then
/// the earliest periodic schedule that keeps every process and residency rule (period_time,
/// cycle_time, robot_waits, residency_cost, residency, gantt). `out.legs` holds the designed legs,
/// `out.wafers_per_period` the rounds. Throws InputError naming "--route" and the station whose
/// residency limit no schedule keeps.
void schedule_period(const RouteSteps& route, const std::vector<PlannedLeg>& planned, double rate,
                     CycleResult& out);

/// Schedules a lot's designed legs (`out.legs`) as early as every rule allows, the same rules as a
/// period's without its repetition: makespan, first_wafer_out, the wafers' runs, residency, gantt.
void schedule_lot(const RouteSteps& route, const std::vector<PlannedLeg>& planned, double rate,
                  LotResult& out);

/// The sequence asked for, `auto` on a single-blade robot its backward sequence: InputError naming
/// "--sequence" for a swap without two blades.
[[nodiscard]] Sequence sequence_of(const Cell& cell, Sequence requested);

/// The steady cycle of the route on the robot's designs (design_cycle's work; the designs may serve
/// more runs after it): the backward sequence's, and the swap sequence's (InputError naming "--route"
/// for a route that does not close).
[[nodiscard]] CycleResult steady_cycle(const Cell& cell, const RouteSteps& route, LegDesigns& designs);
[[nodiscard]] CycleResult steady_swap_cycle(const Cell& cell, const RouteSteps& route,
                                            SwapLegDesigns& designs);

/// One sequence's run (`auto` weighs both), or why it has none: a residency limit no schedule of it
/// keeps, a route it does not serve.
template <class Run, class Design>
[[nodiscard]] std::variant<Run, std::string> weighed(Design&& design) {
  try {
    return design();
  } catch (const InputError& e) {
    return std::string(e.what());
  }
}

/// `auto`'s choice among both sequences' runs (backward, then swap): the run whose `figure` is the
/// least, each weighed into `options` (`describe` fills what a run gives; why not, where it has none).
/// Throws InputError naming both reasons when neither runs.
template <class Run, class Figure, class Describe>
[[nodiscard]] Run least_of(std::array<std::variant<Run, std::string>, 2>& found, Figure&& figure,
                           Describe&& describe, std::vector<SequenceOption>& options) {
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < found.size(); ++i) {
    SequenceOption option{i == 0 ? Sequence::kBackward : Sequence::kSwap, {}, {}};
    if (const auto* run = std::get_if<Run>(&found[i])) {
      describe(*run, option);
      if (!best || figure(*run) < figure(std::get<Run>(found[*best]))) best = i;
    } else {
      option.unavailable = std::get<std::string>(found[i]);
    }
    options.push_back(std::move(option));
  }
  if (!best)
    throw InputError(std::get<std::string>(found[0]) + " (backward); " + std::get<std::string>(found[1]) +
                     " (swap)");
  return std::get<Run>(std::move(found[*best]));
}

}  // namespace takt
