#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace takt::cli {

struct SolveOptions {
  std::string cases;
  std::string out;
  int threads = 0;  ///< 0: one per core
};

/// `takt solve CASES.csv --out RESULTS.csv`: a batch of time-optimal motions from any state.
CLI::App* add_solve(CLI::App& app, SolveOptions& options);
int run_solve(const SolveOptions& options);

}  // namespace takt::cli
