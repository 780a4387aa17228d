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

}  // namespace takt::cli
