#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace takt::cli {

struct CalibrateOptions {
  std::string spec;
  std::string out;
};

/// `takt calibrate RUNS.toml --out DIR`: the robot model fitted to a machine's logs.
CLI::App* add_calibrate(CLI::App& app, CalibrateOptions& options);
int run_calibrate(const CalibrateOptions& options);

}  // namespace takt::cli
