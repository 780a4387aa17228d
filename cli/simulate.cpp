#include "simulate.hpp"

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "takt/cell/motor_check.hpp"
#include "takt/error.hpp"
#include "takt/io/atomic_file.hpp"
#include "takt/io/csv_table.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/report/cell_json.hpp"
#include "takt/report/result_json.hpp"
#include "takt/sim/arm_simulation.hpp"
#include "takt/sim/simulation.hpp"
#include "takt/spec/cell_file.hpp"
#include "takt/spec/move_file.hpp"
#include "takt/spec/path_file.hpp"
#include "takt/spec/profile_file.hpp"
#include "takt/spec/robot_file.hpp"

namespace takt::cli {

CLI::App* add_simulate(CLI::App& app, SimulateOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Run a profile on the simulated robot (servo loop, arm modes, laser sensor, wafer) and print JSON: "
      "travel_time, settling_time, move_and_settle (null when not settled in the window), residual_peak, "
      "max_tracking_error, wafer_slip, peak_wafer_acceleration, repeats");
  cmd->add_option("spec", options.spec, "Profile spec (TOML); with --cell a move or path file")->required();
  cmd->add_option("--cell", options.cell,
                  "Cell file (docs/cell-spec.md): run a move or path file on the cell's three servo axes and "
                  "arm; prints travel_time, settling_time, move_and_settle, residual_peak and residual (per "
                  "direction), max_tracking_error (per axis), min_slip_margin, slip_ok");
  cmd->add_option("--robot", options.robot,
                  "Robot file (TOML, docs/robot-model.md); default: the built-in robot");
  cmd->add_option("--out", options.out,
                  "Folder for timeseries.csv (t,command,encoder,tracking_error,tip,wafer_slip)");
  return cmd;
}

namespace {

Path motion_of(const std::string& spec) {
  const std::string text = read_text_file(spec);
  if (is_move_text(text)) return Path(make_move(parse_move_spec(text, spec), spec));
  if (is_path_text(text)) return make_path(parse_path_spec(text, spec), spec);
  throw InputError(spec + ": kind must be \"move\" or \"path\" with --cell");
}

int run_on_cell(const SimulateOptions& options) {
  const Cell cell = load_cell(options.cell);
  const Path path = motion_of(options.spec);
  // The motion within the arm's reach (named at its first instant outside), and its motors' figures.
  const std::optional<MotorCheck> motors = [&] {
    try {
      return check_motors(path, cell);
    } catch (const InputError& e) {
      throw InputError(options.spec + ": " + e.what());
    }
  }();
  double r_lo = path.start()[Axis::kR], r_hi = r_lo;
  for (const double r : path.segment_targets(Axis::kR)) {
    r_lo = std::min(r_lo, r);
    r_hi = std::max(r_hi, r);
  }
  const ArmDynamics arm(cell.arm, cell.arm.rate, FrequencyModel::kPerStep, r_lo, r_hi, cell.kinematics);
  const ArmRun run = simulate_arm(path, arm, path.duration(), !options.out.empty());
  if (!options.out.empty()) {
    std::string csv = "t,r,theta,z,r_actual,theta_actual,z_actual,radial,tangential,vertical,deflection\n";
    for (const ArmSample& s : run.timeseries) {
      append_csv_row(csv, {s.t, s.command[Axis::kR], s.command[Axis::kTheta], s.command[Axis::kZ],
                           s.actual[Axis::kR], s.actual[Axis::kTheta], s.actual[Axis::kZ], s.deflection[0],
                           s.deflection[1], s.deflection[2], s.deflection_magnitude});
    }
    create_output_folder(options.out, "--out");
    write_file_atomically(std::filesystem::path(options.out) / "timeseries.csv", csv, "--out");
  }
  nlohmann::ordered_json out = arm_run_json(run, path);
  if (motors) add_motors_json(out, motors);  // a polar cell's figures stay as they were
  std::cout << out.dump(2) << '\n';
  return 0;
}

}  // namespace

int run_simulate(const SimulateOptions& options) {
  if (!options.cell.empty()) return run_on_cell(options);
  const Profile profile = rest_to_rest(load_profile_spec(options.spec), options.spec, "takt simulate");
  const RobotModel robot = options.robot.empty() ? default_robot() : load_robot_spec(options.robot);
  const SimulationResult r = simulate(profile, robot, !options.out.empty());
  const nlohmann::ordered_json out = simulation_json(r);
  if (!options.out.empty()) {
    std::string csv = "t,command,encoder,tracking_error,tip,wafer_slip\n";
    for (const SimulationSample& s : r.timeseries) {
      append_csv_row(csv, {s.t, s.command, s.encoder, s.tracking_error, s.tip, s.wafer_slip});
    }
    create_output_folder(options.out, "--out");
    write_file_atomically(std::filesystem::path(options.out) / "timeseries.csv", csv, "--out");
  }
  std::cout << out.dump(2) << '\n';
  return 0;
}

}  // namespace takt::cli
