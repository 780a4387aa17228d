#pragma once

#include <string>
#include <vector>

#include "takt/cell/cycle.hpp"

namespace takt {

/// One wafer of a lot: when it left the route's first step and came back (its last place), and its
/// longest wait as a processed wafer [s].
struct LotWafer {
  int wafer = 0;  ///< counted from 1 in the order the wafers leave the FOUP
  double start = 0.0;
  double end = 0.0;
  double longest_wait = 0.0;
};

/// One lot through the route from an empty tool until its last wafer is back (docs/cell-spec.md,
/// "Lot").
struct LotResult {
  std::vector<std::string> route;
  Sequence sequence = Sequence::kBackward;
  int blades = 1;
  int lot_size = 0;
  std::vector<CycleLeg> legs;  ///< every leg the robot runs, in order, back to back
  double makespan = 0.0;       ///< [s]
  double first_wafer_out = 0.0;
  std::vector<LotWafer> wafers;
  std::vector<StationResidency> residency;
  bool residency_ok = true;
  std::vector<GanttActivity> gantt;  ///< the whole lot, from 0 to the makespan
  CycleResult steady;                ///< the steady cycle the lot runs between its start-up and drain
  double wafers_per_hour = 0.0;      ///< 3600 · lot_size / makespan
  long long evaluations = 0;
  double wall_time = 0.0;
};

/// Runs a lot of `wafers` wafers through the route in the sequence (docs/cell-spec.md, "Lot"): each
/// distinct leg designed once and reused, the lot scheduled as early as the rules of the cycle allow.
/// Throws InputError as design_cycle does, and naming "--wafers" for fewer than one.
[[nodiscard]] LotResult run_lot(const Cell& cell, const std::vector<std::string>& route, int wafers,
                                const OptimizerOptions& optimizer, const CycleProgress& progress = {},
                                Sequence sequence = Sequence::kBackward);

}  // namespace takt
