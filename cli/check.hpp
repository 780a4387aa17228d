#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace takt::cli {

struct CheckOptions {
  std::string csv;
  std::string sidecar;
  bool no_sidecar = false;
  std::optional<double> velocity, acceleration, deceleration, jerk;
};

/// `takt check FILE [--sidecar FILE.json] [--velocity V …]`: verifies an exported trajectory (a sampled
/// CSV of `takt sample`) or knot table (a pvt/pvat file of `takt export`).
CLI::App* add_check(CLI::App& app, CheckOptions& options);
int run_check(const CheckOptions& options);

}  // namespace takt::cli
