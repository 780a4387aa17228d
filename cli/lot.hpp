#pragma once

#include <CLI/CLI.hpp>

#include "cycle.hpp"

namespace takt::cli {

struct LotOptions {
  CycleOptions run;
  int wafers = 25;
};

/// `takt lot CELL.toml --route A,B,C,A --wafers 25 [--sequence S] --out DIR`: one lot from an empty
/// tool until its last wafer is back.
CLI::App* add_lot(CLI::App& app, LotOptions& options);
int run_lot(const LotOptions& options);

}  // namespace takt::cli
