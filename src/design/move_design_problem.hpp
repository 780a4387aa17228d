#pragma once

#include <utility>
#include <vector>

#include "takt/design/move_design.hpp"

namespace takt {

/// The variables of a move design and what they make (docs/method.md §13): per moving axis five
/// shares of its drive limits (the shape of its time-optimal profile) and, with two or more moving
/// axes, a start offset as a share of the axes' summed travel times. Every candidate is then run
/// slower by the least factor that keeps it within the drive limits and the wafer slip-safe, so that
/// every candidate is feasible and its travel time is the one objective.
class MoveDesignProblem {
 public:
  explicit MoveDesignProblem(const MoveDesignSpec& spec);

  [[nodiscard]] std::size_t dimension() const;
  [[nodiscard]] std::pair<std::vector<double>, std::vector<double>> bounds() const;
  /// The feasible move x stands for (sync = none), already run at its scale.
  [[nodiscard]] MoveSpec candidate(const std::vector<double>& x) const;
  /// Its travel time [s].
  [[nodiscard]] double travel_time(const std::vector<double>& x) const;
  /// The variables of a move of time-optimal axes within the drive limits (a seed for the search).
  [[nodiscard]] std::vector<double> variables_of(const MoveSpec& move) const;

 private:
  /// A candidate before it is run slower: its limits and offsets, the scale that makes it feasible.
  struct Scaled {
    PerAxis<MotionLimits> limits;
    PerAxis<double> offsets;
    double scale = 1.0;
    double unscaled_time = 0.0;
  };
  [[nodiscard]] Scaled scaled(const std::vector<double>& x) const;

  MoveDesignSpec spec_;
  std::vector<Axis> moving_;
};

/// The time-optimal move of a spec's moving axes under per-axis limits, from per-axis offsets.
[[nodiscard]] MoveSpec time_optimal_move(const MoveDesignSpec& spec, const PerAxis<MotionLimits>& limits,
                                         const PerAxis<double>& offsets, Sync sync);

}  // namespace takt
