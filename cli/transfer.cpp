#include "transfer.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <thread>

#include "takt/cell/transfer_design.hpp"
#include "takt/export/move_csv.hpp"
#include "takt/io/atomic_file.hpp"
#include "takt/report/cell_json.hpp"
#include "takt/spec/cell_file.hpp"
#include "takt/spec/path_file.hpp"

namespace takt::cli {

void CellSearchOptions::add_to(CLI::App& cmd) {
  optimizer = default_transfer_optimizer();
  optimizer.threads = std::clamp(int(std::thread::hardware_concurrency()), 1, OptimizerOptions::kMaxThreads);
  cmd.add_option("--seed", optimizer.seed,
                 "Seed of the search (the result depends on it, never on --threads)")
      ->capture_default_str();
  const CLI::Validator multiple_of_four(
      [](std::string& value) {
        return std::stoll(value) % 4 == 0 ? std::string() : std::string("must be a multiple of 4");
      },
      "MULTIPLE OF 4");
  cmd.add_option("--population", optimizer.population,
                 "Members of each of the search's populations (8, 12, …)")
      ->capture_default_str()
      ->check(CLI::Range(8, 100000))
      ->check(multiple_of_four);
  cmd.add_option("--generations", optimizer.generations, "Generations of each population")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  cmd.add_option("--threads", optimizer.threads, "Threads for the search (default: the machine's cores)")
      ->check(CLI::Range(1, OptimizerOptions::kMaxThreads));
}

CLI::App* add_transfer(CLI::App& app, TransferOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "transfer",
      "Design the fastest wafer transfer between two stations of a cell (docs/cell-spec.md): retract, "
      "turn, change height and extend overlapped within the keep-out rules, the wafer slip-safe, placed once "
      "the arm has settled. Writes DIR/summary.json, DIR/trajectory.csv (the move CSV's columns at the "
      "cell's rate) and DIR/transfer.toml (a path file)");
  cmd->add_option("cell", options.cell, "Cell file (TOML), see docs/cell-spec.md")->required();
  cmd->add_option("--from", options.from, "Station the wafer is picked at")->required();
  cmd->add_option("--to", options.to, "Station the wafer is placed at")->required();
  cmd->add_option("--out", options.out, "Output folder")->required();
  options.search.add_to(*cmd);
  return cmd;
}

int run_transfer(const TransferOptions& options) {
  const Cell cell = load_cell(options.cell);
  const TransferLeg leg = plan_leg(cell, cell.station(options.from, "--from"),
                                   cell.station(options.to, "--to"), true, std::nullopt, "--to");
  std::cerr << "transfer: " << leg.from.name << " → " << leg.to.name << ", searching "
            << options.search.optimizer.population << " × " << options.search.optimizer.generations << " on "
            << options.search.optimizer.threads << " threads\n";
  const TransferDesign design =
      naming_cell_file(options.cell, [&] { return design_transfer(cell, leg, options.search.optimizer); });
  const nlohmann::ordered_json summary = transfer_summary_json(design, options.search.optimizer);
  const Path path(design.designed.path);
  const std::filesystem::path dir(options.out);
  const std::string path_file =
      format_path_spec(design.designed.path, "the transfer " + leg.from.name + " → " + leg.to.name +
                                                 " designed for " + options.cell);
  // The large file first: should it fail, nothing else has been written.
  create_output_folder(dir, "--out");
  (void)write_move_csv(path, cell.arm.rate, dir / "trajectory.csv", cell.linkage());
  write_file_atomically(dir / "transfer.toml", path_file, "--out");
  write_file_atomically(dir / "summary.json", summary.dump(2) + "\n", "--out");
  const bool reference = design.sequential.settled_time().has_value();
  std::cerr << "transfer: " << summary["transfer_time"] << " s, sequential "
            << (reference ? summary["sequential_time"].dump() + " s" : "not settled within the window")
            << " (saving " << summary["saving_percent"] << " %" << (reference ? "" : " of its travel")
            << "), min slip margin " << summary["min_slip_margin"] << ", keep-out "
            << (design.designed.keep_out.ok ? "kept" : "BROKEN") << "; wrote " << dir.string() << "/\n";
  return 0;
}

}  // namespace takt::cli
