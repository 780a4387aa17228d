#include "modal.hpp"

#include <iostream>
#include <nlohmann/json.hpp>

#include "takt/error.hpp"
#include "takt/io/csv_table.hpp"
#include "takt/sim/modal.hpp"

namespace takt::cli {

CLI::App* add_modal(CLI::App& app, ModalOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "modal", "Identify the dominant mode from impact tests: prints JSON with frequency [Hz] and damping");
  cmd->add_option("data", options.data, "CSV files with columns t,z, one impact each")->required();
  return cmd;
}

int run_modal(const ModalOptions& options) {
  std::vector<ImpactRecord> records;
  for (const std::string& path : options.data) {
    const CsvTable table = read_csv_table(path);
    if (table.columns != std::vector<std::string>{"t", "z"}) {
      throw InputError(path + ": the columns must be t,z");
    }
    ImpactRecord r;
    for (const auto& row : table.rows) {
      r.t.push_back(row[0]);
      r.z.push_back(row[1]);
    }
    records.push_back(std::move(r));
  }
  ModalEstimate e;
  try {
    e = identify_mode(records);
  } catch (const InputError& error) {
    throw InputError(options.data.front() + (options.data.size() > 1 ? " …: " : ": ") + error.what());
  }
  nlohmann::ordered_json out;
  out["frequency"] = e.frequency;
  out["damping"] = e.damping;
  out["impacts"] = records.size();
  std::cout << out.dump(2) << '\n';
  return 0;
}

}  // namespace takt::cli
