#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "takt/cell/swap_design.hpp"
#include "takt/cell/transfer_design.hpp"
#include "takt/choice.hpp"
#include "takt/export/blade_csv.hpp"

namespace takt {

/// How a robot serves a route (docs/cell-spec.md, "Cycle"): the pull (backward) sequence with one
/// blade; the swap of a dual-blade robot; the faster of those the robot has that keeps every
/// residency limit.
enum class Sequence { kBackward, kSwap, kAuto };
inline constexpr Choices<Sequence, 3> kSequenceNames{
    {{"backward", Sequence::kBackward}, {"swap", Sequence::kSwap}, {"auto", Sequence::kAuto}}};

/// One leg of a robot cycle, as designed.
struct CycleLeg {
  /// "loaded" (a pick at `from` to a place at `to`), "empty" (from a place to the next pick), and on
  /// a dual-blade robot's swap sequence "swap" (at `from` = `to`) and "carry" (from a swap to the
  /// next, ready to swap there); a lot's start-up and drain add its "empty" moves, nothing on board.
  std::string kind;
  /// The blade that runs it (a single-blade robot's is A): a swap's picking blade, a carry's carrying
  /// one.
  std::string blade = "A";
  TransferLeg leg;  ///< a swap's or a carry's: its stations, where it starts and where θ ends
  /// A swap's or a carry's figures as a transfer's: its time, the least margin of the wafers it
  /// carries, its keep-out; its path blade A's.
  TransferRun designed;
  TransferRun sequential;
  double start_time = 0.0;                           ///< within the cycle [s]
  std::optional<ScaledPolarReference> scaled_polar;  ///< on a frog-leg or SCARA arm
  std::optional<PathLowerBound> path_lower_bound;    ///< on a frog-leg or SCARA arm
  std::optional<BladePaths> blades;                  ///< a swap's or a carry's two paths
  BladeSpans carried;                                ///< a swap's or a carry's, from its start
  /// A swap's design, its blades in the order picker, placer (SwapRun's A and B).
  std::optional<SwapDesign> swap;
  std::size_t picker = 0;  ///< a swap's picking blade: 0 for A, 1 for B
  /// A swap's halves: a lot's start-up and drain run the pick or the place alone.
  SwapHalf half = SwapHalf::kBoth;
};

/// How long a station of the route stands without a wafer each cycle: its wafer picked, the empty
/// leg after that, the leg that brings the next wafer.
struct StationExchange {
  std::string station;
  double exchange = 0.0;      ///< [s]
  double process_time = 0.0;  ///< [s]
};

/// A step of the route and how much of the cell's time it asks for (docs/cell-spec.md, "Cycle").
struct StepLoad {
  std::string step;
  std::vector<std::string> stations;  ///< its parallel chambers
  double process_time = 0.0;          ///< [s]
  /// The robot's time that keeps a chamber from processing, its busiest chamber's: from its wafer's
  /// pick to the next wafer's place (from the blade's entry to its exit, and the valve's two strokes,
  /// at a valved chamber; in the swap sequence within the swap), a chamber's mean over its stays in
  /// the period; none at a step that only gives or only takes wafers [s].
  std::optional<double> robot_work;
  std::optional<double> workload;  ///< (process_time + robot_work) / chambers [s]
};

/// Where the robot waits in the steady period: before a leg, at the station it starts from.
struct RobotWait {
  std::size_t before_leg = 0;  ///< an index into the legs
  std::string at;
  double wait = 0.0;  ///< [s]
};

/// How long a processed wafer waits at a station before its pick, at the most, against its limit.
struct StationResidency {
  std::string station;
  double longest_wait = 0.0;  ///< [s]
  std::optional<double> limit;
};

/// One thing a resource does in the steady period (a row of gantt.csv): a station's `process` or
/// `wait`, the robot's legs (`loaded`, `empty`, …) and its `wait`. Activities that run past the
/// period's end are split there, the rest starting again at 0.
struct GanttActivity {
  std::string resource;  ///< a station's name or "robot"
  double start = 0.0;    ///< [s]
  double end = 0.0;      ///< [s]
  std::string activity;
  std::optional<int> wafer;  ///< counted from 1 by the order the wafers entered the route
};

/// A sequence `auto` weighed: its cycle time (and a lot's makespan), or why it serves none.
struct SequenceOption {
  Sequence sequence = Sequence::kBackward;
  std::optional<double> cycle_time;  ///< [s]
  std::string unavailable;           ///< why not, when it has no cycle time
  std::optional<double> makespan;    ///< `takt lot`'s [s]
};

/// The steady state of the robot serving a route (docs/cell-spec.md, "Cycle").
struct CycleResult {
  std::vector<std::string> route;
  Sequence sequence = Sequence::kBackward;
  int blades = 1;
  std::vector<CycleLeg> legs;     ///< one period's, in the order the robot runs them
  int wafers_per_period = 1;      ///< the least common multiple of the steps' chambers
  double period_time = 0.0;       ///< [s]
  double robot_cycle_time = 0.0;  ///< the robot's own time a wafer: its legs' over wafers_per_period [s]
  /// The same legs run sequentially; none when a leg's sequential transfer does not settle.
  std::optional<double> sequential_robot_cycle_time;
  std::vector<StationExchange> exchange;
  std::vector<StepLoad> steps;
  std::string bottleneck;  ///< a step, or "robot"
  std::vector<RobotWait> robot_waits;
  /// How much longer the residency limits make the period than it is without them [s].
  double residency_cost = 0.0;
  std::vector<StationResidency> residency;
  bool residency_ok = true;
  std::vector<GanttActivity> gantt;
  double cycle_time = 0.0;  ///< period_time / wafers_per_period [s]
  double wafers_per_hour = 0.0;
  PathSpec trajectory;  ///< one robot cycle as one path (blade A's, on a dual-blade robot's swap sequence)
  /// The swap sequence's: each blade's path through the cycle, and when it carries a wafer.
  std::optional<BladePaths> blade_trajectory;
  BladeSpans carried;
  /// `--sequence auto`: each sequence it weighed, its cycle time or why it is unavailable.
  std::vector<SequenceOption> options;
  long long evaluations = 0;
  double wall_time = 0.0;
};

/// Designs every distinct leg of the route's period and schedules the period: in the backward
/// sequence each round runs loaded S_{k−1}→S_k, …, S_0→S_1, each followed by the empty leg to the next
/// pick; in the swap sequence a swap at S_0, a carry to S_1, a swap there, …, a carry back to S_0;
/// parallel chambers served in turn. The route names steps. Throws InputError naming "--route" for an unknown
/// step, a route shorter than two, a step twice in a row or visited twice (the first may close the route),
/// and naming the station whose residency limit no schedule keeps; "--sequence" for a swap without two
/// blades, "--route" for a swap on a route that does not close. `auto` designs both sequences of a
/// dual-blade robot and keeps the faster that keeps every residency limit. Told each leg's name ("loaded foup
/// → aligner") before it is designed.
using CycleProgress = std::function<void(const std::string&)>;
[[nodiscard]] CycleResult design_cycle(const Cell& cell, const std::vector<std::string>& route,
                                       const OptimizerOptions& optimizer, const CycleProgress& progress = {},
                                       Sequence sequence = Sequence::kBackward);

/// 3600 / cycle_time.
inline constexpr double kSecondsPerHour = 3600.0;

}  // namespace takt
