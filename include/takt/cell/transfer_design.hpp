#pragma once

#include <optional>
#include <string>

#include "takt/cell/motor_check.hpp"
#include "takt/cell/path_lower_bound.hpp"
#include "takt/cell/transfer_leg.hpp"
#include "takt/coordinated/path.hpp"
#include "takt/design/nsga2_design.hpp"
#include "takt/sim/arm_simulation.hpp"

namespace takt {

/// The transfer design's optimizer settings when none are given: enough for its 23 variables to
/// settle within a few seconds a leg on two cores (docs/cell-spec.md).
inline constexpr int kTransferPopulation = 20;
inline constexpr int kTransferGenerations = 120;
[[nodiscard]] inline OptimizerOptions default_transfer_optimizer() {
  return {.population = kTransferPopulation, .generations = kTransferGenerations};
}

/// A transfer as the arm runs it, verified on the exact per-step model (docs/cell-spec.md).
struct TransferRun {
  PathSpec path;               ///< the motion to the placement (or the pick), the final stroke included
  double transfer_time = 0.0;  ///< start to wafer placed (or picked) [s]
  double travel_time = 0.0;    ///< start until r reaches to.radius [s]
  double settling_time = 0.0;  ///< from then until the tip's deflection stays within the band [s]
  double stroke_time = 0.0;    ///< the final stroke's duration [s]
  std::optional<double> min_slip_margin;  ///< none for an empty leg (no wafer carried while moving)
  double peak_wafer_acceleration = 0.0;   ///< [mm/s²], of the commanded motion
  KeepOutCheck keep_out;
  /// On a frog-leg or SCARA arm, the motors' peaks of the whole transfer against their limits; none
  /// on a polar one.
  std::optional<MotorCheck> motors;
  ArmRun arm;  ///< the verified run's figures (no time series: with_arm_timeseries gives it)
  /// Why the arm does not settle within the window after this run's travel; none when it does. Only
  /// a sequential reference may be unsettled (a design never is): its settling_time and transfer_time
  /// are then NaN, and its path lowers the blade after the whole window.
  std::optional<std::string> not_settled;

  /// transfer_time, or none when the run does not settle.
  [[nodiscard]] std::optional<double> settled_time() const {
    return not_settled ? std::nullopt : std::optional<double>(transfer_time);
  }
};

/// What a polar planner gives on a frog-leg or SCARA arm (docs/cell-spec.md, "Kinematics"): the
/// transfer designed for the cell's polar equivalent (polar_equivalent()), then run uniformly slower
/// by the least factor that keeps every motor limit, verified on the cell's own arm.
struct ScaledPolarReference {
  TransferRun run;      ///< unavailable when it does not settle (run.not_settled says why)
  double factor = 1.0;  ///< k ≥ 1: velocities /k, accelerations /k², jerks /k³
};

/// The fastest transfer of a leg, and the sequential one it is measured against.
struct TransferDesign {
  TransferLeg leg;
  TransferRun designed;
  /// Retract to the deepest clearance, turn, change height, extend, settle, stroke: the reference,
  /// which may not settle within the window (the design goes on without it).
  TransferRun sequential;
  /// On a frog-leg or SCARA arm; none on a polar one.
  std::optional<ScaledPolarReference> scaled_polar;
  /// The designed travel's own curve run time-optimally, jerk unbounded (docs/method.md §20): what
  /// the jerk limits and the curve's shape cost. On a frog-leg or SCARA arm; none on a polar one.
  std::optional<PathLowerBound> path_lower_bound;
  long long evaluations = 0;
  double wall_time = 0.0;  ///< [s]
};

/// Designs the leg's transfer (docs/method.md §14): the retract depth, each segment's limits and how
/// far the segments overlap, for the least time to placement on the arm model. On a frog-leg or
/// SCARA arm every candidate runs as much slower as its motors need (docs/method.md §19), and the
/// scaled polar reference is designed beside it. Throws InputError
/// when the cell leaves no slip-safe transfer, or when neither the design nor the sequential
/// transfer settles within the arm's window.
[[nodiscard]] TransferDesign design_transfer(const Cell& cell, const TransferLeg& leg,
                                             const OptimizerOptions& optimizer);

/// The run's travel (its path without the final stroke): what the arm settles from.
[[nodiscard]] PathSpec travel_of(const TransferRun& run, const TransferLeg& leg);

/// The verified arm run of a transfer again, with its time series (for figures: a design keeps none).
[[nodiscard]] ArmRun with_arm_timeseries(const Cell& cell, const TransferLeg& leg, const TransferRun& run);

/// The fastest sequential transfer of a leg alone (what a cycle's figures compare with); it may not
/// settle (TransferRun::not_settled).
[[nodiscard]] TransferRun sequential_transfer(const Cell& cell, const TransferLeg& leg,
                                              const OptimizerOptions& optimizer);

}  // namespace takt
