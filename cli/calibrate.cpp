#include "calibrate.hpp"

#include <filesystem>
#include <iostream>

#include "takt/error.hpp"
#include "takt/io/atomic_file.hpp"
#include "takt/report/calibration_json.hpp"
#include "takt/spec/calibration_file.hpp"
#include "takt/spec/robot_file.hpp"

namespace takt::cli {

CLI::App* add_calibrate(CLI::App& app, CalibrateOptions& options) {
  CLI::App* cmd = app.add_subcommand("calibrate",
                                     "Fit the robot model's free parameters to a machine's logs "
                                     "(docs/calibration.md): writes DIR/robot.toml, "
                                     "DIR/fit.json (values, std errors, 95 % intervals, noise, per-run "
                                     "residuals, identifiability) and, with "
                                     "gnuplot, DIR/fit_run_N.svg; prints fit.json");
  cmd->add_option("spec", options.spec, "Calibration file (TOML, kind = \"calibration\")")->required();
  cmd->add_option("--out", options.out, "Output folder")->required();
  return cmd;
}

int run_calibrate(const CalibrateOptions& options) {
  const CalibrationSpec spec = load_calibration_spec(options.spec);
  const CalibrationResult result = [&] {
    try {
      return calibrate(spec.robot, spec.free, spec.data, spec.options);
    } catch (const InputError& e) {
      throw InputError(options.spec + ": " + e.what());
    }
  }();
  const std::string robot =
      "# The robot fitted by takt calibrate to " + options.spec + "\n" + format_robot_spec(result.robot);
  const std::string fit = calibration_json(result).dump(2) + "\n";
  const std::filesystem::path dir(options.out);
  create_output_folder(dir, "--out");
  write_file_atomically(dir / "robot.toml", robot, "--out");
  write_file_atomically(dir / "fit.json", fit, "--out");
  if (gnuplot_runs()) {
    for (const ReportFigure& f : calibration_figures(spec.data, result)) render_figure(f, dir);
  } else {
    std::cerr << "note: gnuplot is not installed; fit.json and robot.toml are written without figures\n";
  }
  std::cout << fit;
  return 0;
}

}  // namespace takt::cli
