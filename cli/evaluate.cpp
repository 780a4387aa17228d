#include "evaluate.hpp"

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "takt/io/profile_spec.hpp"
#include "takt/metrics/profile_metrics.hpp"

namespace takt::cli {
namespace {

// JSON has no infinity: an unbounded figure (a trapezoid's jerk) is null.
nlohmann::ordered_json figure(double value) {
  if (std::isfinite(value)) return value;
  return nullptr;
}

}  // namespace

CLI::App* add_evaluate(CLI::App& app, EvaluateOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "evaluate",
      "Print a profile's exact figures as JSON: kind, travel_time [s], distance, peak_velocity, "
      "peak_acceleration, peak_deceleration (magnitude), peak_jerk (max |j|, null when unbounded), "
      "accel_time, cruise_time, decel_time [s]");
  cmd->add_option("spec", options.spec, "Profile spec (TOML), see docs/profile-spec.md")->required();
  return cmd;
}

int run_evaluate(const EvaluateOptions& options) {
  const Profile profile = load_profile_spec(options.spec);
  const ProfileMetrics m = compute_metrics(profile);
  nlohmann::ordered_json out;
  out["kind"] = std::string(to_string(profile.kind()));
  out["travel_time"] = m.travel_time;
  out["distance"] = m.distance;
  out["peak_velocity"] = m.peak_velocity;
  out["peak_acceleration"] = m.peak_acceleration;
  out["peak_deceleration"] = m.peak_deceleration;
  out["peak_jerk"] = figure(m.peak_jerk);
  out["accel_time"] = m.accel_time;
  out["cruise_time"] = m.cruise_time;
  out["decel_time"] = m.decel_time;
  std::cout << out.dump(2) << '\n';
  return 0;
}

}  // namespace takt::cli
