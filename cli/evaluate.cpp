#include "evaluate.hpp"

#include <iostream>

#include "takt/report/result_json.hpp"
#include "takt/spec/profile_file.hpp"

namespace takt::cli {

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
  std::cout << metrics_json(load_profile_spec(options.spec)).dump(2) << '\n';
  return 0;
}

}  // namespace takt::cli
