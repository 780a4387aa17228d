#include "evaluate.hpp"

#include <iostream>

#include "takt/io/toml_reader.hpp"
#include "takt/report/result_json.hpp"
#include "takt/spec/move_file.hpp"
#include "takt/spec/path_file.hpp"
#include "takt/spec/profile_file.hpp"

namespace takt::cli {

CLI::App* add_evaluate(CLI::App& app, EvaluateOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "evaluate",
      "Print a profile's exact figures as JSON: kind, travel_time [s], distance, peak_velocity, "
      "peak_acceleration, peak_deceleration (magnitude), peak_jerk (max |j|, null when unbounded), "
      "accel_time, cruise_time, decel_time [s]. A move file (kind = \"move\", docs/move-spec.md) gives its "
      "travel_time, sync, every axis' figures, peak_wafer_acceleration, min_slip_margin and slip_ok; a "
      "path file (kind = \"path\", docs/cell-spec.md) the same keys");
  cmd->add_option("spec", options.spec,
                  "Profile spec, move or path file (TOML), see docs/profile-spec.md, docs/move-spec.md and "
                  "docs/cell-spec.md")
      ->required();
  return cmd;
}

int run_evaluate(const EvaluateOptions& options) {
  const std::string text = read_text_file(options.spec);
  if (is_move_text(text)) {
    std::cout << move_metrics_json(make_move(parse_move_spec(text, options.spec), options.spec)).dump(2)
              << '\n';
  } else if (is_path_text(text)) {
    std::cout << path_metrics_json(make_path(parse_path_spec(text, options.spec), options.spec)).dump(2)
              << '\n';
  } else {
    std::cout << metrics_json(parse_profile_spec(text, options.spec)).dump(2) << '\n';
  }
  return 0;
}

}  // namespace takt::cli
