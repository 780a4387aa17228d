#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace takt::cli {

struct EvaluateOptions {
  std::string spec;
  std::string cell;  ///< with a move or path file: its motors' figures on this cell
};

/// `takt evaluate SPEC.toml`: the profile's exact figures as one JSON object on stdout.
CLI::App* add_evaluate(CLI::App& app, EvaluateOptions& options);
int run_evaluate(const EvaluateOptions& options);

}  // namespace takt::cli
