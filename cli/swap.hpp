#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "transfer.hpp"

namespace takt::cli {

struct SwapOptions {
  std::string cell;
  std::string station;
  std::string out;
  CellSearchOptions search;
};

/// `takt swap CELL.toml --station S --out DIR`: a dual-blade robot's fastest swap at a station.
CLI::App* add_swap(CLI::App& app, SwapOptions& options);
int run_swap(const SwapOptions& options);

}  // namespace takt::cli
