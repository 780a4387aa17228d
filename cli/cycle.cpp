#include "cycle.hpp"

#include <filesystem>
#include <iostream>

#include "takt/cell/cycle.hpp"
#include "takt/export/blade_csv.hpp"
#include "takt/export/move_csv.hpp"
#include "takt/io/atomic_file.hpp"
#include "takt/report/cell_json.hpp"
#include "takt/report/gantt_chart.hpp"
#include "takt/spec/cell_file.hpp"

namespace takt::cli {

void add_route_options(CLI::App& cmd, CycleOptions& options) {
  cmd.add_option("cell", options.cell, "Cell file (TOML), see docs/cell-spec.md")->required();
  cmd.add_option("--route", options.route,
                 "Steps in the order a wafer visits them, e.g. foup,aligner,etch,foup (a station's step is "
                 "its name unless its `step` says otherwise)")
      ->required()
      ->delimiter(',');
  cmd.add_option("--sequence", options.sequence,
                 "backward (the pull sequence, one blade), swap (a dual-blade robot's swap at each step, "
                 "carrying the next wafer from one to the next) or auto (the faster the robot has that "
                 "keeps every residency limit)")
      ->capture_default_str();
  cmd.add_option("--out", options.out, "Output folder")->required();
}

void write_gantt(const std::vector<GanttActivity>& gantt, double span, const std::string& title,
                 const std::filesystem::path& dir) {
  write_file_atomically(dir / "gantt.csv", gantt_csv(gantt), "--out");
  write_file_atomically(dir / "gantt.svg", gantt_svg(gantt, span, title), "--out");
}

std::string join_route(const std::vector<std::string>& route) {
  std::string out;
  for (const std::string& s : route) out += (out.empty() ? "" : " → ") + s;
  return out;
}

CLI::App* add_cycle(CLI::App& app, CycleOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "cycle",
      "Wafers per hour of the robot serving a route of steps: the steady state with a wafer at every "
      "chamber, parallel chambers served in turn (docs/cell-spec.md, \"Cycle\"), each leg designed as "
      "`takt transfer` does, the period scheduled to keep every process and residency limit. Writes "
      "DIR/cycle.json (legs, steps, bottleneck, period_time, cycle_time, wafers_per_hour, robot_waits, "
      "residency), DIR/cycle.csv (the period's legs back to back, the move CSV's columns at the cell's "
      "rate; the swap sequence's both blades' columns, as `takt swap`'s trajectory.csv), DIR/gantt.csv and "
      "DIR/gantt.svg (one steady period, per station and the robot)");
  add_route_options(*cmd, options);
  options.search.add_to(*cmd);
  return cmd;
}

int run_cycle(const CycleOptions& options) {
  const Cell cell = load_cell(options.cell);
  const Sequence sequence = choose(kSequenceNames, options.sequence, "--sequence");
  const CycleResult cycle = naming_cell_file(options.cell, [&] {
    return design_cycle(
        cell, options.route, options.search.optimizer,
        [](const std::string& leg) { std::cerr << "cycle: " << leg << "\n"; }, sequence);
  });
  const nlohmann::ordered_json summary = cycle_json(cycle, options.search.optimizer);
  const std::filesystem::path dir(options.out);
  create_output_folder(dir, "--out");
  // The large file first.
  if (cycle.blade_trajectory) {
    (void)write_blade_csv(Path(cycle.blade_trajectory->a), Path(cycle.blade_trajectory->b), cycle.carried,
                          cell.arm.rate, dir / "cycle.csv");
  } else {
    (void)write_move_csv(Path(cycle.trajectory), cell.arm.rate, dir / "cycle.csv", cell.linkage());
  }
  write_gantt(cycle.gantt, cycle.period_time, "one steady period: " + join_route(options.route), dir);
  write_file_atomically(dir / "cycle.json", summary.dump(2) + "\n", "--out");
  std::cerr << "cycle: the " << summary["sequence"].get<std::string>() << " sequence";
  for (const SequenceOption& o : cycle.options) {
    if (o.sequence != cycle.sequence)
      std::cerr << " (" << name_of(kSequenceNames, o.sequence)
                << (o.cycle_time ? ": " + format_number(*o.cycle_time) + " s a wafer)" : ": unavailable)");
  }
  std::cerr << ", robot " << summary["robot_cycle_time"] << " s a cycle (sequential "
            << (cycle.sequential_robot_cycle_time ? summary["sequential_robot_cycle_time"].dump() + " s"
                                                  : "not settled within the window")
            << "), bottleneck " << summary["bottleneck"] << ", " << summary["wafers_per_hour"]
            << " wafers per hour; wrote " << dir.string() << "/\n";
  return 0;
}

}  // namespace takt::cli
