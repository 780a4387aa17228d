#include "simulate.hpp"

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "takt/error.hpp"
#include "takt/io/atomic_file.hpp"
#include "takt/io/csv_table.hpp"
#include "takt/report/result_json.hpp"
#include "takt/sim/simulation.hpp"
#include "takt/spec/profile_file.hpp"
#include "takt/spec/robot_file.hpp"

namespace takt::cli {

CLI::App* add_simulate(CLI::App& app, SimulateOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Run a profile on the simulated robot (servo loop, arm modes, laser sensor, wafer) and print JSON: "
      "travel_time, settling_time, move_and_settle (null when not settled in the window), residual_peak, "
      "max_tracking_error, wafer_slip, peak_wafer_acceleration, repeats");
  cmd->add_option("spec", options.spec, "Profile spec (TOML)")->required();
  cmd->add_option("--robot", options.robot,
                  "Robot file (TOML, docs/robot-model.md); default: the built-in robot");
  cmd->add_option("--out", options.out,
                  "Folder for timeseries.csv (t,command,encoder,tracking_error,tip,wafer_slip)");
  return cmd;
}

int run_simulate(const SimulateOptions& options) {
  const Profile profile = load_profile_spec(options.spec);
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
