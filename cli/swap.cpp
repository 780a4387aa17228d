#include "swap.hpp"

#include <filesystem>
#include <iostream>

#include "takt/cell/swap_design.hpp"
#include "takt/export/blade_csv.hpp"
#include "takt/io/atomic_file.hpp"
#include "takt/report/cell_json.hpp"
#include "takt/spec/cell_file.hpp"
#include "takt/spec/path_file.hpp"

namespace takt::cli {

CLI::App* add_swap(CLI::App& app, SwapOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "swap",
      "Design a dual-blade robot's fastest swap at a station (docs/cell-spec.md, \"takt swap\"): blade A "
      "picks the processed wafer and blade B places its own, overlapped within the keep-out rules (one "
      "blade in the station at a time), both wafers slip-safe, each stroke on a settled blade. Writes "
      "DIR/summary.json, DIR/trajectory.csv (both blades' columns at the cell's rate) and DIR/swap.toml "
      "(a path file with the axes r_A, r_B, theta and z)");
  cmd->add_option("cell", options.cell, "Cell file (TOML) with two [[robot.blade]] tables")->required();
  cmd->add_option("--station", options.station, "Station to swap at")->required();
  cmd->add_option("--out", options.out, "Output folder")->required();
  options.search.add_to(*cmd);
  return cmd;
}

int run_swap(const SwapOptions& options) {
  const Cell cell = load_cell(options.cell);
  const SwapLeg leg = plan_swap(cell, options.station, "--station");
  std::cerr << "swap: at " << leg.station.name << ", searching " << options.search.optimizer.population
            << " × " << options.search.optimizer.generations << "\n";
  const SwapDesign d =
      naming_cell_file(options.cell, [&] { return design_swap(cell, leg, options.search.optimizer); });
  const nlohmann::ordered_json summary = swap_summary_json(cell, d, options.search.optimizer);
  const std::filesystem::path dir(options.out);
  create_output_folder(dir, "--out");
  const BladeSpans carried = carried_spans(d.designed);
  (void)write_blade_csv(Path(d.designed.path.a), Path(d.designed.path.b), carried, cell.arm.rate,
                        dir / "trajectory.csv");
  write_file_atomically(dir / "swap.toml",
                        format_blade_path_spec(d.designed.path, carried,
                                               "takt swap at " + leg.station.name + ", " + options.cell),
                        "--out");
  write_file_atomically(dir / "summary.json", summary.dump(2) + "\n", "--out");
  std::cerr << "swap: " << summary["swap_time"] << " s (sequential "
            << (summary["sequential_time"].is_null() ? std::string("not settled")
                                                     : summary["sequential_time"].dump() + " s")
            << "); wrote " << dir.string() << "/\n";
  return 0;
}

}  // namespace takt::cli
