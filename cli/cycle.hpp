#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "transfer.hpp"

namespace takt::cli {

struct CycleOptions {
  std::string cell;
  std::vector<std::string> route;
  std::string sequence = "backward";
  std::string out;
  CellSearchOptions search;
};

/// `takt cycle CELL.toml --route A,B,C,A [--sequence S] --out DIR`: the robot's steady cycle, its
/// schedule and wafers per hour.
CLI::App* add_cycle(CLI::App& app, CycleOptions& options);
int run_cycle(const CycleOptions& options);

}  // namespace takt::cli
