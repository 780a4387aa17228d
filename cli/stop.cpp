#include "stop.hpp"

#include <filesystem>
#include <iostream>

#include "takt/error.hpp"
#include "takt/export/move_csv.hpp"
#include "takt/io/atomic_file.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/report/figure.hpp"
#include "takt/report/stop_json.hpp"
#include "takt/spec/cell_file.hpp"
#include "takt/spec/stop_motion.hpp"

namespace takt::cli {

CLI::App* add_stop(CLI::App& app, StopOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "stop",
      "Stop a motion on its own path within its limits and slip margin (docs/move-spec.md, \"takt "
      "stop\"): the fastest controlled stop that keeps the wafer on the planned curve, beside every axis "
      "braked alone at its limits; DIR/summary.json and DIR/trajectory.csv for --at, DIR/stops.csv and "
      "DIR/stops.svg for --every");
  cmd->add_option("spec", options.spec, "Move or path file (TOML)")->required();
  auto* at = cmd->add_option("--at", options.at, "The instant the stop is requested [s]");
  auto* every = cmd->add_option("--every", options.every, "A stop requested at every multiple of DT [s]")
                    ->check(CLI::PositiveNumber);
  at->excludes(every);
  cmd->add_option("--out", options.out, "Output folder")->required();
  cmd->add_option("--cell", options.cell,
                  "Cell file: its drive limits (required for a path, or a move with an axis without limits)");
  cmd->add_option("--rate", options.rate, "Rows per second of trajectory.csv, and the checks' [Hz]")
      ->check(CLI::PositiveNumber);
  return cmd;
}

namespace {

void write_sweep_figure(const std::vector<StopReport>& reports, const std::filesystem::path& dir) {
  ReportFigure f;
  f.id = "stops";
  f.title = "Stops requested along the motion";
  f.columns = {"at", "time", "margin"};
  FigureSeries path{"stop on the path", FigureSeries::Style::kLines, {}};
  FigureSeries axes{"axes braked alone", FigureSeries::Style::kDashed, {}};
  for (const StopReport& r : reports) {
    path.points.push_back({r.at, r.stop.stop_time, std::min(r.stop.min_slip_margin, 1e3)});
    axes.points.push_back({r.at, r.axis_brake_time, std::min(r.axis_brake_min_slip_margin, 1e3)});
  }
  f.series = {path, axes};
  f.panels = {{0, 1, "requested at [s]", "stop time [s]", false, {}, {}},
              {0, 2, "requested at [s]", "least slip margin", false, {reports.front().safety_factor}, {}}};
  const std::filesystem::path work = dir / ".stops-figure";
  std::filesystem::create_directories(work);
  render_figure(f, work);
  std::filesystem::rename(work / "stops.svg", dir / "stops.svg");
  std::filesystem::remove_all(work);
}

}  // namespace

int run_stop(const StopOptions& options) {
  if (!options.at && !options.every) throw InputError("--at or --every is required");
  std::optional<Cell> cell;
  if (!options.cell.empty()) cell = load_cell(options.cell);
  const StoppableMotion motion = stoppable_motion(read_text_file(options.spec), options.spec, cell);
  const std::filesystem::path dir(options.out);
  if (options.at) {
    const PathStop stop = fastest_stop(motion.path, *options.at, motion.limits, options.rate);
    const StopReport report = stop_report(motion.path, stop, motion.limits, options.rate);
    create_output_folder(dir, "--out");
    write_stop_csv(stop, options.rate, dir / "trajectory.csv");
    const std::string summary = stop_summary_json(report).dump(2) + "\n";
    write_file_atomically(dir / "summary.json", summary, "--out");
    std::cout << summary;
    return 0;
  }
  std::vector<StopReport> reports;
  for (long long k = 0;; ++k) {
    const double at = double(k) * *options.every;
    if (at > motion.path.duration()) break;
    reports.push_back(stop_report(motion.path, at, motion.limits, options.rate));
  }
  create_output_folder(dir, "--out");
  write_file_atomically(dir / "stops.csv", stops_csv(reports), "--out");
  try {
    require_gnuplot();
    write_sweep_figure(reports, dir);
  } catch (const InputError&) {
    std::cerr << "note: gnuplot is not installed; stops.csv and summary.json are written without stops.svg\n";
  }
  const std::string summary = stop_sweep_json(reports, *options.every).dump(2) + "\n";
  write_file_atomically(dir / "summary.json", summary, "--out");
  std::cout << summary;
  return 0;
}

}  // namespace takt::cli
