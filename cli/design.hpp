#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace takt::cli {

struct DesignOptions {
  std::string spec;
  std::string out;
};

/// `takt design SPEC.toml --out DIR`: NSGA-II over travel time and peak jerk under the slip limits.
CLI::App* add_design(CLI::App& app, DesignOptions& options);
int run_design(const DesignOptions& options);

}  // namespace takt::cli
