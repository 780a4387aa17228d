#include "cycle.hpp"

#include <filesystem>
#include <iostream>

#include "takt/cell/cycle.hpp"
#include "takt/export/move_csv.hpp"
#include "takt/io/atomic_file.hpp"
#include "takt/report/cell_json.hpp"
#include "takt/spec/cell_file.hpp"

namespace takt::cli {

CLI::App* add_cycle(CLI::App& app, CycleOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "cycle",
      "Wafers per hour of a single-blade robot serving a route: the steady state with a wafer at every "
      "station, in the pull schedule (docs/cell-spec.md), each leg designed as `takt transfer` does. Writes "
      "DIR/cycle.json (legs, robot_cycle_time, exchange, bottleneck, cycle_time, wafers_per_hour) and "
      "DIR/cycle.csv (one robot cycle, the move CSV's columns at the cell's rate)");
  cmd->add_option("cell", options.cell, "Cell file (TOML), see docs/cell-spec.md")->required();
  cmd->add_option("--route", options.route,
                  "Stations in the order a wafer visits them, e.g. foup,aligner,foup")
      ->required()
      ->delimiter(',');
  cmd->add_option("--out", options.out, "Output folder")->required();
  options.search.add_to(*cmd);
  return cmd;
}

int run_cycle(const CycleOptions& options) {
  const Cell cell = load_cell(options.cell);
  const CycleResult cycle = [&] {
    try {
      return design_cycle(cell, options.route, options.search.optimizer,
                          [](const std::string& leg) { std::cerr << "cycle: " << leg << "\n"; });
    } catch (const InputError& e) {
      const std::string what = e.what();
      if (what.starts_with("--")) throw;
      throw InputError(options.cell + ": " + what);
    }
  }();
  const nlohmann::ordered_json summary = cycle_json(cycle, options.search.optimizer);
  const std::filesystem::path dir(options.out);
  create_output_folder(dir, "--out");
  // The large file first.
  (void)write_move_csv(Path(cycle.trajectory), cell.arm.rate, dir / "cycle.csv", cell.linkage());
  write_file_atomically(dir / "cycle.json", summary.dump(2) + "\n", "--out");
  std::cerr << "cycle: robot " << summary["robot_cycle_time"] << " s a cycle (sequential "
            << (cycle.sequential_robot_cycle_time ? summary["sequential_robot_cycle_time"].dump() + " s"
                                                  : "not settled within the window")
            << "), bottleneck " << summary["bottleneck"] << ", " << summary["wafers_per_hour"]
            << " wafers per hour; wrote " << dir.string() << "/\n";
  return 0;
}

}  // namespace takt::cli
