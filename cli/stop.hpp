#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace takt::cli {

struct StopOptions {
  std::string spec;
  std::optional<double> at;
  std::optional<double> every;
  std::string out;
  std::string cell;
  double rate = 10000.0;
};

/// `takt stop MOVE_OR_PATH --at T | --every DT --out DIR`: the fastest stop that stays on the path.
CLI::App* add_stop(CLI::App& app, StopOptions& options);
int run_stop(const StopOptions& options);

}  // namespace takt::cli
