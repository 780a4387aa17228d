#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "takt/coordinated/axis_brake.hpp"
#include "takt/coordinated/path_stop.hpp"

namespace takt {

/// A stop requested at one instant beside every axis braked alone (docs/move-spec.md, "takt stop").
struct StopReport {
  double at = 0.0;  ///< [s]
  StopFigures stop;
  double required_slip_margin = 0.0;  ///< the safety factor, or the motion's own margin at `at` when less
  double safety_factor = 0.0;
  double aggressiveness = 0.0;  ///< the share of the hardest admissible braking the stop follows
  double axis_brake_time = 0.0;
  double axis_brake_min_slip_margin = 0.0;
};

/// The stop of `path` requested at `at`, and the axes braked alone, each sampled at `rate` [Hz].
[[nodiscard]] StopReport stop_report(const Path& path, double at, const StopLimits& limits, double rate);
/// The same for a stop already found.
[[nodiscard]] StopReport stop_report(const Path& path, const PathStop& stop, const StopLimits& limits,
                                     double rate);

/// summary.json of `takt stop --at`: at, stop_time, path_length, min_slip_margin,
/// peak_wafer_acceleration, required_slip_margin, slip_ok, limits_ok, aggressiveness, axis_brake_time,
/// axis_brake_min_slip_margin, axis_brake_slip_ok.
[[nodiscard]] nlohmann::ordered_json stop_summary_json(const StopReport& r);

/// summary.json of `takt stop --every`: every, stops, the longest stop (longest_stop_time,
/// longest_stop_at), the stops' least margin, the per-axis brakes' least margin (and where), the
/// longest per-axis brake, and how many of those brakes go below the safety factor.
[[nodiscard]] nlohmann::ordered_json stop_sweep_json(const std::vector<StopReport>& reports, double every);

/// stops.csv's text: at,stop_time,min_slip_margin,axis_brake_time,axis_brake_min_slip_margin.
[[nodiscard]] std::string stops_csv(const std::vector<StopReport>& reports);

}  // namespace takt
