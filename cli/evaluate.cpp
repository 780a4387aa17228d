#include "evaluate.hpp"

#include <iostream>

#include "takt/error.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/report/cell_json.hpp"
#include "takt/report/result_json.hpp"
#include "takt/spec/cell_file.hpp"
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
      "path file (kind = \"path\", docs/cell-spec.md) the same keys. With --cell a frog-leg or scara cell, "
      "also what the motion asks of its motors: motors (\"1\", \"2\": peak_velocity, peak_acceleration, "
      "peak_jerk, limit_ratio), motor_limits_ok and min_fold [rad]");
  cmd->add_option("spec", options.spec,
                  "Profile spec, move or path file (TOML), see docs/profile-spec.md, docs/move-spec.md and "
                  "docs/cell-spec.md")
      ->required();
  cmd->add_option("--cell", options.cell,
                  "Cell file (docs/cell-spec.md): a move or path file's motion held against its arm's motors "
                  "(null keys for a polar cell)");
  return cmd;
}

namespace {

// The figures of a move or path, with what it asks of the cell's motors.
template <class Motion>
nlohmann::ordered_json with_motors(nlohmann::ordered_json figures, const Motion& motion, const Cell& cell,
                                   const std::string& source) {
  try {
    add_motors_json(figures, check_motors(motion, cell));
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
  return figures;
}

int run_on_cell(const EvaluateOptions& options, const std::string& text) {
  const Cell cell = load_cell(options.cell);
  nlohmann::ordered_json out;
  if (is_move_text(text)) {
    const Move move = make_move(parse_move_spec(text, options.spec), options.spec);
    out = with_motors(move_metrics_json(move), move, cell, options.spec);
  } else if (is_path_text(text)) {
    const Path path = make_path(parse_path_spec(text, options.spec), options.spec);
    out = with_motors(path_metrics_json(path), path, cell, options.spec);
  } else {
    throw InputError(options.spec + ": kind must be \"move\" or \"path\" with --cell");
  }
  std::cout << out.dump(2) << '\n';
  return 0;
}

}  // namespace

int run_evaluate(const EvaluateOptions& options) {
  const std::string text = read_text_file(options.spec);
  if (is_blade_path_text(text)) {
    if (!options.cell.empty())
      throw InputError(
          "--cell: a dual-blade path's motors are not modelled (its robot is polar: docs/cell-spec.md)");
    const BladePathSpec spec = parse_blade_path_spec(text, options.spec);
    std::cout << blade_path_metrics_json(spec.paths, spec.carried).dump(2) << '\n';
    return 0;
  }
  if (!options.cell.empty()) return run_on_cell(options, text);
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
