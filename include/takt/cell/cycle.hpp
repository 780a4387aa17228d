#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "takt/cell/transfer_design.hpp"

namespace takt {

/// One leg of a robot cycle, as designed.
struct CycleLeg {
  TransferLeg leg;
  TransferRun designed;
  TransferRun sequential;
  double start_time = 0.0;                           ///< within the cycle [s]
  std::optional<ScaledPolarReference> scaled_polar;  ///< on a frog-leg or SCARA arm
  std::optional<PathLowerBound> path_lower_bound;    ///< on a frog-leg or SCARA arm
};

/// How long a station of the route stands without a wafer each cycle: its wafer picked, the empty
/// leg after that, the leg that brings the next wafer.
struct StationExchange {
  std::string station;
  double exchange = 0.0;      ///< [s]
  double process_time = 0.0;  ///< [s]
};

/// The steady state of a single-blade robot serving a route in the pull schedule (docs/cell-spec.md).
struct CycleResult {
  std::vector<std::string> route;
  std::vector<CycleLeg> legs;  ///< in the order the robot runs them
  double robot_cycle_time = 0.0;
  /// The same legs run sequentially; none when a leg's sequential transfer does not settle.
  std::optional<double> sequential_robot_cycle_time;
  std::vector<StationExchange> exchange;
  std::string bottleneck;  ///< a station, or "robot"
  double cycle_time = 0.0;
  double wafers_per_hour = 0.0;
  PathSpec trajectory;  ///< one robot cycle as one path
  long long evaluations = 0;
  double wall_time = 0.0;
};

/// Designs every leg of the route's cycle (loaded S_{k−1}→S_k, …, S_0→S_1, each followed by the empty
/// leg to the next pick) and sums them up. Throws InputError naming "--route" for an unknown station,
/// a route shorter than two, a station twice in a row or visited twice (the first may close the route).
/// Told each leg's name ("loaded foup → aligner") before it is designed.
using CycleProgress = std::function<void(const std::string&)>;
[[nodiscard]] CycleResult design_cycle(const Cell& cell, const std::vector<std::string>& route,
                                       const OptimizerOptions& optimizer, const CycleProgress& progress = {});

/// 3600 / cycle_time.
inline constexpr double kSecondsPerHour = 3600.0;

}  // namespace takt
