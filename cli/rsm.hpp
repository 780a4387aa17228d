#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace takt::cli {

struct RsmOptions {
  std::string data;  // rsm fit
  std::string out;   // rsm quintic-jerk
  CLI::App* fit = nullptr;
  CLI::App* quintic_jerk = nullptr;
};

/// `takt rsm fit DATA.csv` and `takt rsm quintic-jerk --out DIR`: response surfaces (paper §2.2).
CLI::App* add_rsm(CLI::App& app, RsmOptions& options);
int run_rsm(const RsmOptions& options);

}  // namespace takt::cli
