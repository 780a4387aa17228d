#pragma once

#include <nlohmann/json.hpp>
#include <optional>

#include "takt/cell/cycle.hpp"
#include "takt/cell/lot.hpp"
#include "takt/cell/motor_check.hpp"
#include "takt/cell/swap_design.hpp"
#include "takt/cell/transfer_design.hpp"

namespace takt {

/// A transfer design's summary.json (docs/cell-spec.md): transfer_time, sequential_time,
/// saving_percent, travel_time, settling_time, min_slip_margin, peak_wafer_acceleration,
/// keep_out_ok, retract_radius, and what the run was.
/// What a motion asks of the cell's motors, as `takt evaluate --cell` adds it to the figures
/// (docs/cell-spec.md): `motors` ("1", "2": peak_velocity, peak_acceleration, peak_jerk,
/// limit_ratio), `motor_limits_ok` and `min_fold` [rad]; each null on a polar cell.
void add_motors_json(nlohmann::ordered_json& out, const std::optional<MotorCheck>& check);

nlohmann::ordered_json transfer_summary_json(const TransferDesign& design, const OptimizerOptions& optimizer);

/// One transfer's figures (a leg of a cycle, or either side of a design).
nlohmann::ordered_json transfer_run_json(const TransferRun& run);

/// What `takt simulate --cell` prints: a path's run on a cell's arm (docs/cell-spec.md).
nlohmann::ordered_json arm_run_json(const ArmRun& run, const Path& path);

/// A cycle's cycle.json (docs/cell-spec.md): legs (from, to, loaded, transfer_time, …),
/// robot_cycle_time, exchange (per station), bottleneck, cycle_time, wafers_per_hour.
nlohmann::ordered_json cycle_json(const CycleResult& cycle, const OptimizerOptions& optimizer);

/// A swap's summary.json (docs/cell-spec.md, "takt swap").
nlohmann::ordered_json swap_summary_json(const Cell& cell, const SwapDesign& swap,
                                         const OptimizerOptions& optimizer);

/// lot.json (docs/cell-spec.md, "Lot").
nlohmann::ordered_json lot_json(const LotResult& lot, const OptimizerOptions& optimizer);

}  // namespace takt
