#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace takt::cli {

struct SampleOptions {
  std::string spec;
  double rate = 0.0;
  std::string out;
  bool sidecar = false;
};

/// `takt sample SPEC.toml --rate HZ --out FILE.csv`: the sampled trajectory for a controller.
CLI::App* add_sample(CLI::App& app, SampleOptions& options);
int run_sample(const SampleOptions& options);

struct CheckOptions {
  std::string csv;
  std::string sidecar;
  bool no_sidecar = false;
  std::optional<double> velocity, acceleration, deceleration, jerk;
};

/// `takt check FILE.csv [--sidecar FILE.csv.json] [--velocity V …]`: verifies an exported trajectory.
CLI::App* add_check(CLI::App& app, CheckOptions& options);
int run_check(const CheckOptions& options);

}  // namespace takt::cli
