#pragma once

#include <string>
#include <vector>

#include "takt/cell/cycle.hpp"

namespace takt {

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

/// One leg of a period of the backward sequence, before it is designed.
struct PlannedLeg {
  const Station* from = nullptr;
  const Station* to = nullptr;
  bool loaded = true;
  /// On a loaded leg: the round its wafer entered the route (rounds count from the period's first).
  int wafer_round = 0;
};

/// The backward (pull) sequence over `rounds` rounds (docs/cell-spec.md, "Cycle"): each round empties
/// the route from its end, loaded S_{k−1}→S_k, the empty leg to S_{k−2}, …, loaded S_0→S_1, the
/// empty leg to the next round's S_{k−1}; a step's chambers take their turns round by round.
[[nodiscard]] std::vector<PlannedLeg> backward_period(const RouteSteps& route, int rounds);

/// Schedules the designed legs of one period: the closed form (exchange, steps, bottleneck), then
/// the earliest periodic schedule that keeps every process and residency rule (period_time,
/// cycle_time, robot_waits, residency_cost, residency, gantt). `out.legs` holds the designed legs,
/// `out.wafers_per_period` the rounds. Throws InputError naming "--route" and the station whose
/// residency limit no schedule keeps.
void schedule_period(const RouteSteps& route, const std::vector<PlannedLeg>& planned, double rate,
                     CycleResult& out);

}  // namespace takt
