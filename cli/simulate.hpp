#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace takt::cli {

struct SimulateOptions {
  std::string spec;
  std::string robot;  // empty: the built-in robot
  std::string out;    // empty: no time series
  std::string cell;   // a cell file: the move or path runs on its arm
};

/// `takt simulate SPEC.toml [--robot ROBOT.toml] [--out DIR]`: the profile on the simulated robot.
CLI::App* add_simulate(CLI::App& app, SimulateOptions& options);
int run_simulate(const SimulateOptions& options);

}  // namespace takt::cli
