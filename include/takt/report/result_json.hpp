#pragma once

#include <nlohmann/json.hpp>
#include <optional>

#include "takt/cell/swap_design.hpp"
#include "takt/coordinated/move.hpp"
#include "takt/coordinated/path.hpp"
#include "takt/design/design_run.hpp"
#include "takt/design/move_design.hpp"
#include "takt/profile/profile.hpp"
#include "takt/sim/simulation.hpp"

namespace takt {

/// A profile's exact figures with the keys of `takt evaluate` (an unbounded jerk is null).
nlohmann::ordered_json metrics_json(const Profile& profile);

/// A shaper as its `[shaper]` table's keys: kind, frequency, damping (and EI's tolerance), or a
/// general shaper's times and amplitudes.
nlohmann::ordered_json shaper_json(const InputShaper& shaper);

/// A coordinated move's exact figures with the keys of `takt evaluate` on a move file
/// (docs/move-spec.md): travel time, sync, every axis, the wafer's peak acceleration and slip margin.
nlohmann::ordered_json move_metrics_json(const Move& move);
/// A path's figures with the same keys (kind "path", sync "none": its segments are timed each on its
/// own), and per axis the number of its segments (docs/cell-spec.md).
nlohmann::ordered_json path_metrics_json(const Path& path);
/// A dual-blade path's figures (docs/cell-spec.md, "takt swap"): its duration, and per blade its
/// path's (as path_metrics_json, a wafer on it throughout) with, over the spans it carries one, its
/// wafer's least slip margin and peak acceleration.
nlohmann::ordered_json blade_path_metrics_json(const BladePaths& paths, const BladeSpans& carried);

/// A move design's summary.json (docs/move-spec.md): travel_time, sequential_time,
/// synchronized_time, saving_percent, min_slip_margin, evaluations, wall_time, seed and settings.
nlohmann::ordered_json move_design_summary_json(const MoveDesign& design, const OptimizerOptions& optimizer);

/// A simulation's figures with the keys of `takt simulate` (an unsettled time is null).
nlohmann::ordered_json simulation_json(const SimulationResult& result);

/// A design's summary.json (`takt design`): the knee's figures, the front, the optimizer's settings
/// and the limits, and for move-and-settle designs the best design and the robust range.
nlohmann::ordered_json design_summary_json(const DesignRun& run);

/// A number, or null where JSON has none (NaN, ±inf).
nlohmann::ordered_json json_number(double value);

/// The number, or null when there is none.
nlohmann::ordered_json optional_json(const std::optional<double>& value);

}  // namespace takt
