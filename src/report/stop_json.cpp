#include "takt/report/stop_json.hpp"

#include <algorithm>

#include "takt/io/csv_table.hpp"
#include "takt/report/result_json.hpp"

namespace takt {

StopReport stop_report(const Path& path, double at, const StopLimits& limits, double rate) {
  return stop_report(path, fastest_stop(path, at, limits, rate), limits, rate);
}

StopReport stop_report(const Path& path, const PathStop& stop, const StopLimits& limits, double rate) {
  const double at = stop.requested_at();
  const AxisBrakes brakes = axis_brakes(path, at, limits);
  return {at,
          stop_figures(stop, limits),
          stop.kept_margin(),
          path.wafer().safety_factor,
          stop.aggressiveness(),
          brakes.duration,
          axis_brakes_min_slip_margin(brakes, rate)};
}

nlohmann::ordered_json stop_summary_json(const StopReport& r) {
  const double safety_factor = r.safety_factor;
  nlohmann::ordered_json j;
  j["at"] = r.at;
  j["stop_time"] = r.stop.stop_time;
  j["path_length"] = r.stop.path_length;
  j["min_slip_margin"] = json_number(r.stop.min_slip_margin);
  j["peak_wafer_acceleration"] = r.stop.peak_wafer_acceleration;
  j["safety_factor"] = safety_factor;
  j["required_slip_margin"] = json_number(r.required_slip_margin);
  j["slip_ok"] = r.stop.min_slip_margin >= safety_factor;
  j["limits_ok"] = r.stop.limits_ok;
  j["aggressiveness"] = r.aggressiveness;
  j["axis_brake_time"] = r.axis_brake_time;
  j["axis_brake_min_slip_margin"] = json_number(r.axis_brake_min_slip_margin);
  j["axis_brake_slip_ok"] = r.axis_brake_min_slip_margin >= safety_factor;
  return j;
}

nlohmann::ordered_json stop_sweep_json(const std::vector<StopReport>& reports, double every) {
  nlohmann::ordered_json j;
  const double safety_factor = reports.front().safety_factor;
  j["every"] = every;
  j["stops"] = reports.size();
  const auto by = [&](auto key) {
    return *std::min_element(reports.begin(), reports.end(),
                             [&](const StopReport& a, const StopReport& b) { return key(a) < key(b); });
  };
  const StopReport longest = by([](const StopReport& r) { return -r.stop.stop_time; });
  const StopReport least = by([](const StopReport& r) { return r.stop.min_slip_margin; });
  const StopReport axis_least = by([](const StopReport& r) { return r.axis_brake_min_slip_margin; });
  const StopReport axis_longest = by([](const StopReport& r) { return -r.axis_brake_time; });
  j["longest_stop_time"] = longest.stop.stop_time;
  j["longest_stop_at"] = longest.at;
  j["min_slip_margin"] = json_number(least.stop.min_slip_margin);
  j["min_slip_margin_at"] = least.at;
  j["safety_factor"] = safety_factor;
  j["slip_ok"] = least.stop.min_slip_margin >= safety_factor;
  j["limits_ok"] =
      std::all_of(reports.begin(), reports.end(), [](const StopReport& r) { return r.stop.limits_ok; });
  j["longest_axis_brake_time"] = axis_longest.axis_brake_time;
  j["axis_brake_min_slip_margin"] = json_number(axis_least.axis_brake_min_slip_margin);
  j["axis_brake_min_slip_margin_at"] = axis_least.at;
  j["axis_brakes_below_safety_factor"] =
      std::count_if(reports.begin(), reports.end(),
                    [&](const StopReport& r) { return r.axis_brake_min_slip_margin < safety_factor; });
  return j;
}

std::string stops_csv(const std::vector<StopReport>& reports) {
  std::string csv = "at,stop_time,min_slip_margin,axis_brake_time,axis_brake_min_slip_margin\n";
  for (const StopReport& r : reports) {
    append_csv_row(csv, {r.at, r.stop.stop_time, r.stop.min_slip_margin, r.axis_brake_time,
                         r.axis_brake_min_slip_margin});
  }
  return csv;
}

}  // namespace takt
