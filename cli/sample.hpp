#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace takt::cli {

struct SampleOptions {
  std::string spec;
  double rate = 0.0;
  std::string out;
  std::string cell;  ///< with a move or path file: the motors' columns of this cell's arm
  bool sidecar = false;
};

/// `takt sample SPEC.toml --rate HZ --out FILE.csv`: the sampled trajectory for a controller.
CLI::App* add_sample(CLI::App& app, SampleOptions& options);
int run_sample(const SampleOptions& options);

}  // namespace takt::cli
