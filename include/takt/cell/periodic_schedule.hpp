#pragma once

#include <cstddef>
#include <vector>

namespace takt {

/// Times within this of each other are the same (the rounding of sums of leg times) [s]: a rule broken
/// by less moves no event, a wait shorter is none.
inline constexpr double kScheduleTolerance = 1e-9;

/// One rule of a periodic schedule between two of its events (docs/method.md §21): the event `to`,
/// `shift` periods after the one described, comes at least `lag` after the event `from`:
///   t(to) + shift·P ≥ t(from) + lag.
/// An upper bound (t(to) ≤ t(from) + d) is the rule from `to` to `from` with lag −d and the shift
/// negated.
struct Precedence {
  std::size_t from = 0;
  std::size_t to = 0;
  double lag = 0.0;  ///< [s]
  int shift = 0;     ///< periods
};

/// The earliest schedule of the least period that keeps every rule.
struct PeriodicSchedule {
  bool feasible = false;
  double period = 0.0;        ///< [s]
  std::vector<double> times;  ///< each event's earliest time in one period, event 0 at 0 [s]
  /// When infeasible: the rules (indices into the given ones) of a cycle that no period keeps.
  std::vector<std::size_t> conflict;
};

/// The least period P ≥ least_period at which the rules have a solution, and the earliest times
/// then. The rules are difference constraints whose weights fall linearly in P, so the periods that
/// work form an interval; its lower end is found exactly by raising P to the ratio (Σ lag / Σ shift)
/// of each cycle that breaks the rules in turn (a cycle whose shifts sum to zero or less, broken at
/// a period the others need, is a conflict no period resolves).
[[nodiscard]] PeriodicSchedule solve_periodic_schedule(std::size_t events,
                                                       const std::vector<Precedence>& rules,
                                                       double least_period);

}  // namespace takt
