#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "transfer.hpp"

namespace takt::cli {

struct CycleOptions {
  std::string cell;
  std::vector<std::string> route;
  std::string out;
  CellSearchOptions search;
};

/// `takt cycle CELL.toml --route A,B,C,A --out DIR`: a single-blade robot's cycle and wafers per hour.
CLI::App* add_cycle(CLI::App& app, CycleOptions& options);
int run_cycle(const CycleOptions& options);

}  // namespace takt::cli
