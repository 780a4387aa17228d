#include "metrics_json.hpp"

#include <cmath>
#include <string>

#include "takt/metrics/profile_metrics.hpp"

namespace takt::cli {

nlohmann::ordered_json json_number(double value) {
  if (std::isfinite(value)) return value;
  return nullptr;
}

nlohmann::ordered_json metrics_json(const Profile& profile) {
  const ProfileMetrics m = compute_metrics(profile);
  nlohmann::ordered_json out;
  out["kind"] = std::string(to_string(profile.kind()));
  out["travel_time"] = m.travel_time;
  out["distance"] = m.distance;
  out["peak_velocity"] = m.peak_velocity;
  out["peak_acceleration"] = m.peak_acceleration;
  out["peak_deceleration"] = m.peak_deceleration;
  out["peak_jerk"] = json_number(m.peak_jerk);
  out["accel_time"] = m.accel_time;
  out["cruise_time"] = m.cruise_time;
  out["decel_time"] = m.decel_time;
  if (const ShapedProfile* s = profile.shaped()) {
    out["shaper"] = {{"kind", std::string(to_string(s->shaper().kind))},
                     {"frequency", s->shaper().frequency},
                     {"damping", s->shaper().damping},
                     {"added_time", s->impulses().duration()}};
  }
  return out;
}

nlohmann::ordered_json simulation_json(const SimulationResult& r) {
  nlohmann::ordered_json out;
  out["travel_time"] = r.travel_time;
  out["settling_time"] = r.settling_time ? json_number(*r.settling_time) : nullptr;
  out["settled"] = r.settling_time.has_value();
  out["move_and_settle"] = r.move_and_settle() ? json_number(*r.move_and_settle()) : nullptr;
  out["residual_peak"] = r.residual_peak;
  out["max_tracking_error"] = r.max_tracking_error;
  out["wafer_slip"] = r.wafer_slip;
  out["peak_wafer_acceleration"] = r.peak_wafer_acceleration;
  out["repeats"] = r.repeats;
  out["repeat_settling_times"] = nlohmann::ordered_json::array();
  for (const auto& s : r.repeat_settling_times)
    out["repeat_settling_times"].push_back(s ? json_number(*s) : nullptr);
  return out;
}

}  // namespace takt::cli
