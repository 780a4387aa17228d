#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace takt::cli {

struct SweepOptions {
  std::string sweep;
  std::string out;
  int workers = 1;
};

/// `takt sweep SWEEP.toml --out DIR [--workers N]`: every case of a layout or recipe sweep, N at a
/// time, resumed where an earlier run stopped (docs/sweep-spec.md).
CLI::App* add_sweep(CLI::App& app, SweepOptions& options);
int run_sweep_command(const SweepOptions& options);

}  // namespace takt::cli
