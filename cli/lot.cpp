#include "lot.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "takt/cell/lot.hpp"
#include "takt/io/atomic_file.hpp"
#include "takt/report/cell_json.hpp"
#include "takt/spec/cell_file.hpp"

namespace takt::cli {

CLI::App* add_lot(CLI::App& app, LotOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "lot",
      "Run one lot from an empty tool until its last wafer is back: a route of steps (docs/cell-spec.md, "
      "\"Lot\"), the sequence's legs, each distinct leg designed once, scheduled as early as the cycle's "
      "rules allow. Writes DIR/lot.json (makespan, first_wafer_out, steady_cycle_time, wafers_per_hour, "
      "wafers), DIR/gantt.csv and DIR/gantt.svg (the whole lot)");
  add_route_options(*cmd, options.run);
  cmd->add_option("--wafers", options.wafers, "Wafers in the lot")->capture_default_str();
  options.run.search.add_to(*cmd);
  return cmd;
}

int run_lot(const LotOptions& options) {
  const CycleOptions& o = options.run;
  const Cell cell = load_cell(o.cell);
  const Sequence sequence = choose(kSequenceNames, o.sequence, "--sequence");
  const LotResult lot = naming_cell_file(o.cell, [&] {
    return takt::run_lot(
        cell, o.route, options.wafers, o.search.optimizer,
        [](const std::string& leg) { std::cerr << "lot: " << leg << "\n"; }, sequence);
  });
  const nlohmann::ordered_json summary = lot_json(lot, o.search.optimizer);
  const std::filesystem::path dir(o.out);
  create_output_folder(dir, "--out");
  // The chart spans the robot's last leg too (a dual-blade robot's blade leaves the FOUP after the last
  // wafer is back).
  double span = lot.makespan;
  for (const GanttActivity& a : lot.gantt) span = std::max(span, a.end);
  write_gantt(lot.gantt, span, "a lot of " + std::to_string(lot.lot_size) + " wafers: " + join_route(o.route),
              dir);
  write_file_atomically(dir / "lot.json", summary.dump(2) + "\n", "--out");
  std::cerr << "lot: " << lot.lot_size << " wafers in " << summary["makespan"] << " s (first out after "
            << summary["first_wafer_out"] << " s), " << summary["wafers_per_hour"]
            << " wafers per hour (steady " << summary["steady_wafers_per_hour"] << "); wrote " << dir.string()
            << "/\n";
  return 0;
}

}  // namespace takt::cli
